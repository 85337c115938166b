// The fuzz targets' entry points (fuzz/entry_points.hpp) on every input that
// once crashed, hung or broke an invariant (tests/fuzz_regressions/<target>/,
// one file per finding), on the shipped files the fuzzers are seeded with,
// and on deterministic damage to a real dataset: each must end in a clean
// InputError or be accepted, never anything else.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/entry_points.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/sweep/sweep.hpp"
#include "test_sweep_fixture.hpp"

namespace fs = std::filesystem;
using namespace swerve;
using swerve::test::ScratchDir;
using swerve::test::slurp;

namespace {

const fs::path source_dir = SWERVE_SOURCE_DIR;

std::vector<fs::path> files_in(const fs::path& dir, const std::string& ext = "") {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> regressions(const std::string& target) {
  return files_in(source_dir / "tests/fuzz_regressions" / target);
}

// A rejection must carry a message, as the CLI prints it.
void check_clean(const fuzz::Verdict& v, const fs::path& file) {
  INFO(file.string() << ": " << v.error);
  CHECK((v.accepted || !v.error.empty()));
}

// A shipped file the fuzzer is seeded with must be accepted.
template <class Input>
void check_accepted(const std::vector<fs::path>& files, Input input) {
  for (const fs::path& f : files) {
    const fuzz::Verdict v = input(slurp(f));
    INFO(f.string() << ": " << v.error);
    CHECK(v.accepted);
  }
}

}  // namespace

TEST_CASE("fuzz regressions: grid files", "[fuzz]") {
  for (const fs::path& f : regressions("grid")) check_clean(fuzz::grid_input(slurp(f)), f);
  check_accepted(files_in(source_dir / "grids", ".toml"), fuzz::grid_input);
  CHECK_FALSE(fuzz::grid_input("[cases]\nspeed_kmh = 300\ngap_m = 20\n").accepted);
}

TEST_CASE("fuzz regressions: vehicle files", "[fuzz]") {
  for (const fs::path& f : regressions("vehicle")) check_clean(fuzz::vehicle_input(slurp(f)), f);
  CHECK(fuzz::vehicle_input("").accepted);
  CHECK(fuzz::vehicle_input("[vehicle]\nmass_kg = 1500\n[tyres.dry]\nB = 10\nC = 1.9\nD = 1\nE = 0.97\n").accepted);
  const fuzz::Verdict bad = fuzz::vehicle_input("[vehicle]\nmass_kg = -1\n");
  CHECK_FALSE(bad.accepted);
  CHECK(bad.error.find("mass_kg") != std::string::npos);
}

TEST_CASE("fuzz regressions: simulate inputs CSV", "[fuzz]") {
  for (const fs::path& f : regressions("csv")) check_clean(fuzz::simulate_csv_input(slurp(f)), f);
  const std::vector<fs::path> examples = files_in(source_dir / "examples/validation", ".csv");
  REQUIRE_FALSE(examples.empty());
  check_accepted(examples, fuzz::simulate_csv_input);
  CHECK_FALSE(fuzz::simulate_csv_input("t_s,steer_rad,brake_n\n0,0,-1\n").accepted);
}

TEST_CASE("fuzz regressions: FLL rulebases", "[fuzz]") {
  for (const fs::path& f : regressions("fll")) check_clean(fuzz::fll_input(slurp(f)), f);
  check_accepted({source_dir / "examples/replay/hand_lane_change.fll"}, fuzz::fll_input);
  CHECK_FALSE(fuzz::fll_input("Engine: e\nInputVariable: x\n  range: 1 0\n").accepted);
}

TEST_CASE("fuzz regressions: damaged HDF5 files", "[fuzz]") {
  ScratchDir tmp("fuzz_h5");
  for (const fs::path& f : regressions("h5")) {
    const std::string bytes = slurp(f);
    check_clean(fuzz::h5_input({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, tmp.dir), f);
  }
  // A real dataset is accepted. Damage to its global heap (where its string
  // attributes live, no checksum; libhdf5 1.10.8 crashed or hung on it) is
  // refused by swerve's own check: each object's size set to 2^56 (and to 0,
  // which only the free space object must not be), one at a time. Truncations are errors from libhdf5. (Other
  // unchecksummed damage can still crash libhdf5 itself: fuzz/README.md lists what remains.)
  const Grid g = parse_grid(test::tiny_grid(1), "tiny.toml");
  SweepOptions o;
  o.threads = 1;
  o.created_utc = test::fixed_time;
  REQUIRE(run_sweep(g, tmp / "data.h5", o).complete);
  const std::string good = slurp(tmp / "data.h5");
  const auto feed = [&](const std::string& bytes) {
    return fuzz::h5_input({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, tmp / "scratch");
  };
  fs::create_directories(tmp / "scratch");
  CHECK(feed(good).accepted);
  const auto u64_at = [&](std::size_t at) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(good[at + static_cast<std::size_t>(i)]);
    return v;
  };
  std::size_t damaged_objects = 0;
  for (std::size_t p = good.find("GCOL"); p != std::string::npos; p = good.find("GCOL", p + 1)) {
    const std::size_t end = p + u64_at(p + 8);
    REQUIRE(end <= good.size());
    for (std::size_t q = p + 16; q + 16 <= end;) {
      const bool free_space = good[q] == 0 && good[q + 1] == 0;
      const std::uint64_t size = u64_at(q + 8);
      for (const std::uint64_t bad_size : {std::uint64_t{0}, std::uint64_t{1} << 56}) {
        std::string damaged = good;
        for (std::size_t i = 0; i < 8; ++i) damaged[q + 8 + i] = static_cast<char>((bad_size >> (8 * i)) & 0xff);
        const fuzz::Verdict v = feed(damaged);
        INFO("object at byte " << q << " given size " << bad_size << ": " << v.error);
        if (bad_size == 0 && !free_space) {  // an empty object is well-formed: the walk goes on from there
          CHECK((v.accepted || !v.error.empty()));
        } else {  // 2^56 bytes, or a free space that does not advance (the loader's endless loop)
          CHECK_FALSE(v.accepted);
          CHECK(v.error.find("global heap") != std::string::npos);
        }
      }
      ++damaged_objects;
      q += free_space ? size : 16 + (size + 7) / 8 * 8;
    }
  }
  CHECK(damaged_objects >= 10);  // the root's string attributes, at least
  for (std::size_t k = 0; k < 16; ++k)
    check_clean(feed(good.substr(0, good.size() * k / 16)), fs::path(fmt::format("data.h5 cut at {}/16", k)));
}
