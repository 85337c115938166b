#pragma once
// Shared by the sweep and dataset tests: a scratch directory, tiny grids
// whose cases solve in tens of milliseconds, and byte comparison of datasets.
#include <hdf5.h>
#include <unistd.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "generator/sweep/sweep.hpp"

namespace swerve::test {

namespace fs = std::filesystem;

struct ScratchDir {
  fs::path dir;
  explicit ScratchDir(const std::string& tag)
      : dir(fs::temp_directory_path() / ("swerve_test_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::permissions(dir, fs::perms::owner_all, ec);  // a test may have made it read-only
    fs::remove_all(dir, ec);
  }
  fs::path operator/(const std::string& name) const { return dir / name; }
  // `text` as the file `name` here, and its path.
  fs::path put(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
};

// A tiny optimiser budget: the point is the machinery, not the manoeuvres.
inline std::string tiny_settings() {
  return R"(
[optimiser]
population = 6
generations = 2
[solve]
horizon_s = 5
output_interval_s = 0.1
search_step_s = 0.01
polish_step_s = 0.01
step_s = 0.005
reference_candidates = 2
)";
}

// `n_speeds` x 2 surfaces x 2 gaps cases.
inline std::string tiny_grid(int n_speeds = 3) {
  return "name = \"tiny\"\n[cases]\nspeed_kmh = {start = 40, stop = " + std::to_string(40 + 10 * (n_speeds - 1)) +
         ", step = 10}\nsurface = [\"dry\", \"wet\"]\ngap_over_limit = [1.3, 2.0]\n" + tiny_settings();
}

inline fs::path write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Zeroes the stored chunks (values and checksums) of `dataset` in `bytes`, the content of file `p`.
inline void blank_chunks(std::string& bytes, const fs::path& p, const char* dataset) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t chunks = 0;
  H5Dget_num_chunks(d, space, &chunks);
  for (hsize_t i = 0; i < chunks; ++i) {
    hsize_t coords[1] = {0}, size = 0;
    unsigned mask = 0;
    haddr_t offset = HADDR_UNDEF;
    H5Dget_chunk_info(d, space, i, coords, &mask, &offset, &size);
    if (offset != HADDR_UNDEF && offset + size <= bytes.size()) bytes.replace(offset, size, size, '\0');
  }
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

// The file's bytes with the stored chunks of /timing zeroed: the part of a merged
// dataset that may differ between runs (created_utc is fixed by the tests).
inline std::string bytes_without_timing(const fs::path& p) {
  std::string bytes = slurp(p);
  blank_chunks(bytes, p, "timing");
  return bytes;
}

inline const char* fixed_time = "2000-01-01T00:00:00Z";

// A `swerve ARGS` run in `dir` through the shell, stdout and stderr kept.
struct CliRun {
  int exit_code;
  std::string out, err;
};
inline CliRun swerve_cli(const fs::path& dir, const std::string& args) {
  const std::string cmd = "cd '" + dir.string() + "' && '" SWERVE_BINARY "' " + args + " >out.txt 2>err.txt";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

}  // namespace swerve::test
