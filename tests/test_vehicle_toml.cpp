// Vehicle parameter files: overrides apply, mistakes get one clear line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "generator/io/vehicle_toml.hpp"
#include "generator/util/error.hpp"

using namespace swerve;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("swerve_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& text) {
  const std::string path = write_temp("bad_vehicle.toml", text);
  try {
    load_vehicle_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("vehicle file overrides fields and keeps the rest", "[vehicle][toml]") {
  const std::string path = write_temp("vehicle.toml", R"(
[vehicle]
mass_kg = 1500
gravity_mps2 = 9.8
[tyres.snow]
B = 6
C = 2.0
D = 0.35
E = 1.0
[switches]
load_transfer = false
[actuators]
steer_max_deg = 20
brake_max_n = 1000
)");
  const VehicleConfig cfg = load_vehicle_file(path);
  CHECK(cfg.vehicle.mass_kg == 1500.0);
  CHECK(cfg.vehicle.gravity_mps2 == 9.8);
  CHECK(cfg.vehicle.yaw_inertia_kgm2 == 2452.0);
  CHECK(cfg.surfaces.snow.D == 0.35);
  CHECK(cfg.surfaces.dry.D == 1.0);
  CHECK_FALSE(cfg.switches.load_transfer);
  CHECK(cfg.switches.friction_ellipse);
  CHECK(cfg.actuators.steer_max_rad == Approx(20.0 * 3.14159265358979 / 180.0));
  CHECK(cfg.actuators.brake_max_n == 1000.0);
}

TEST_CASE("bad vehicle files: one line naming file, line, key and problem", "[vehicle][toml]") {
  using Catch::Matchers::Contains;
  CHECK_THAT(error_of("[vehicle]\nmas_kg = 1500\n"), Contains("bad_vehicle.toml:2: key 'vehicle.mas_kg': unknown key"));
  CHECK_THAT(error_of("[vehicle]\nmass_kg = -3\n"),
             Contains(":2: key 'vehicle.mass_kg': must be between 100 and 50000 (got -3)"));
  CHECK_THAT(error_of("[vehicle]\nmass_kg = \"heavy\"\n"),
             Contains("key 'vehicle.mass_kg': expected a number, got a string"));
  CHECK_THAT(error_of("[tyres.ice]\nB = 4\nC = 2\nD = 0.1\n"), Contains("key 'tyres.ice.E': missing"));
  CHECK_THAT(error_of("[switches]\nload_transfer = 1\n"),
             Contains("key 'switches.load_transfer': expected true or false"));
  CHECK_THAT(error_of("[wheels]\nx = 1\n"), Contains("key 'wheels': unknown key"));
  CHECK_THAT(error_of("[vehicle\nmass_kg = 1\n"), Contains("bad_vehicle.toml:1:"));
  const std::string msg = error_of("[vehicle]\nmass_kg = -3\n");
  CHECK(msg.find('\n') == std::string::npos);
  CHECK_THROWS_AS(load_vehicle_file("/nonexistent/vehicle.toml"), InputError);
}
