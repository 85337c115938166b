// Every default is written once: `swerve solve` with no options, `swerve
// generate` on a grid without settings sections, and the library's own
// SolveSettings{} and VehicleConfig{} store the same settings. A default
// changed in one place and not the other (a CLI option's own initialiser, the
// TOML reader's) fails here.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "generator/io/dataset.hpp"
#include "generator/io/h5.hpp"
#include "generator/manoeuvre/solve.hpp"

using namespace swerve;
namespace fs = std::filesystem;

namespace {

DatasetRoot root_of(const fs::path& file) { return read_dataset_root(h5::File::open_read(file)); }

int run(const std::string& args) {
  return WEXITSTATUS(std::system((std::string(SWERVE_BINARY) + " " + args + " >/dev/null 2>&1").c_str()));
}

}  // namespace

TEST_CASE("defaults: the CLI, the grid reader and the library store the same settings", "[cli][settings]") {
  const fs::path dir = fs::temp_directory_path() / "swerve_defaults";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // 60 m at 90 km/h on dry: full braking suffices, so no search runs and the test is quick.
  {
    std::ofstream grid(dir / "one.toml");
    grid << "name = \"one\"\n[cases]\nspeed_kmh = 90\ngap_m = 60\n";
  }
  REQUIRE(run("solve --speed-kmh 90 --gap-m 60 -o " + (dir / "solve.h5").string()) == 0);
  REQUIRE(run("generate " + (dir / "one.toml").string() + " --quiet -o " + (dir / "generate.h5").string()) == 0);
  const DatasetRoot solved = root_of(dir / "solve.h5"), generated = root_of(dir / "generate.h5");
  CHECK(solved.settings_json == generated.settings_json);
  CHECK(solved.vehicle_json == generated.vehicle_json);
  CHECK(solved.settings_json == settings_json(SolveSettings{}));
  CHECK(generated.vehicle_json == vehicle_json(VehicleConfig{}));
  fs::remove_all(dir);
}
