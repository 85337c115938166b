// libFuzzer target: the bytes as an HDF5 file given to inspect, fit, merge and
// generate --resume (fuzz/entry_points.hpp: h5_input). The file lives in a
// directory of this process's own under $SWERVE_FUZZ_SCRATCH or /dev/shm (a RAM
// disk: no disk writes per execution), removed at exit.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>

#include "fuzz/entry_points.hpp"

namespace {

struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    const char* env = std::getenv("SWERVE_FUZZ_SCRATCH");  // scripts/fuzz.sh's, removed after the run
    const std::filesystem::path base = env && *env                           ? std::filesystem::path(env)
                                       : std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                                             : std::filesystem::temp_directory_path();
    dir = base / ("swerve-fuzz-h5-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Scratch scratch;
  swerve::fuzz::h5_input(std::span<const std::uint8_t>(data, size), scratch.dir);
  return 0;
}
