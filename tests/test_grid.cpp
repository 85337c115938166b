// Grid files: axes, ranges, blocks, settings, and one exact message per kind of mistake.
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "generator/manoeuvre/case.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/util/error.hpp"
#include "test_sweep_fixture.hpp"

using namespace swerve;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_grid(text, "g.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("grid: lists, single values and ranges make the cartesian product, gap fastest", "[grid]") {
  const Grid g = parse_grid(R"(
name = "demo"
[cases]
speed_kmh = {start = 30, stop = 50, step = 10}
surface = ["wet", "ice"]
gap_m = [20, 35]
obstacle_speed_kmh = 10
[optimiser]
population = 12
stall_generations = 0
[objective]
kind = "thesis"
[actuators]
brake_max_n = 100
[solve]
horizon_s = 15
seed = 7
)",
                            "g.toml");
  REQUIRE(g.cases.size() == 2 * 3 * 2);
  CHECK(g.name == "demo");
  CHECK(g.blocks == 1);
  // Surface slowest, then speed, then gap.
  CHECK(g.cases[0].surface == Surface::wet);
  CHECK(g.cases[0].speed_mps == Approx(30 / 3.6));
  CHECK(g.cases[0].obstacle.gap_m == 20.0);
  CHECK(g.cases[1].obstacle.gap_m == 35.0);
  CHECK(g.cases[2].speed_mps == Approx(40 / 3.6));
  CHECK(g.cases[6].surface == Surface::ice);
  for (const CaseSpec& c : g.cases) {
    CHECK(c.obstacle.speed_mps == Approx(10 / 3.6));
    CHECK(c.obstacle.length_m == 4.5);  // defaults: a stopped car's size, centred
    CHECK(c.obstacle.width_m == 1.8);
    CHECK(c.obstacle.lateral_offset_m == 0.0);
  }
  CHECK(g.settings.de.population == 12);
  CHECK(g.settings.de.stall_generations == 0);
  CHECK(g.settings.de.generations == SolveSettings{}.de.generations);  // not given: swerve's default
  CHECK(g.settings.objective.kind == ObjectiveKind::thesis);
  CHECK(g.settings.vehicle.actuators.brake_max_n == 100.0);
  CHECK(g.settings.horizon_s == 15.0);
  CHECK(g.settings.seed == 7);
}

TEST_CASE("grid: a decimal range gives the literals' doubles and includes its stop", "[grid]") {
  const Grid g = parse_grid("[cases]\nspeed_kmh = 50\ngap_m = {start = 0.1, stop = 0.5, step = 0.1}\n", "g.toml");
  REQUIRE(g.cases.size() == 5);
  const double want[] = {0.1, 0.2, 0.3, 0.4, 0.5};
  for (std::size_t i = 0; i < 5; ++i) CHECK(g.cases[i].obstacle.gap_m == want[i]);  // exact, not approximate
}

TEST_CASE("grid: gap_over_limit follows the combined limit of each case, skip_below_limit drops the impossible",
          "[grid]") {
  const Grid g = parse_grid(R"(
[cases]
speed_kmh = [40, 80]
surface = ["dry", "snow"]
gap_over_limit = [0.8, 1.5]
skip_below_limit = true
)",
                            "g.toml");
  REQUIRE(g.cases.size() == 4);
  CHECK(g.skipped_below_limit == 4);
  for (const CaseSpec& c : g.cases) {
    const double limit = case_limits(c, g.settings.vehicle, g.settings.objective.clearance_margin_m).combined_gap_m;
    CHECK(c.obstacle.gap_m == Approx(1.5 * limit).epsilon(1e-12));
  }
  // The limit moves out on snow: the same factor is a longer gap.
  CHECK(g.cases[2].obstacle.gap_m > 2.0 * g.cases[0].obstacle.gap_m);
}

TEST_CASE("grid: gap_ttc_s is a time to collision at the closing speed", "[grid]") {
  const Grid g = parse_grid("[cases]\nspeed_kmh = [30, 66]\nobstacle_speed_kmh = 12\ngap_ttc_s = 1.5\n", "g.toml");
  REQUIRE(g.cases.size() == 2);
  CHECK(g.cases[0].obstacle.gap_m == Approx(1.5 * 18 / 3.6));
  CHECK(g.cases[1].obstacle.gap_m == Approx(1.5 * 54 / 3.6));
  CHECK(predicted_collision_time_s(g.cases[1]) == Approx(1.5));
  CHECK(error_of("[cases]\nspeed_kmh = 50\nobstacle_speed_kmh = 50\nobstacle_decel_mps2 = 2\ngap_ttc_s = 1\n") ==
        "g.toml:5: key 'cases.gap_ttc_s': 50 km/h against an obstacle at 50 km/h: no closing speed, so gap_ttc_s "
        "means nothing; give gap_m for this block");
}

TEST_CASE("grid: [[cases]] blocks are concatenated in file order", "[grid]") {
  const Grid g = parse_grid(R"(
[[cases]]
speed_kmh = {start = 10, stop = 20, step = 5}
gap_m = 12
[[cases]]
speed_kmh = 50
obstacle_speed_kmh = 50
obstacle_decel_mps2 = [2, 6]
gap_m = [12, 40]
)",
                            "g.toml");
  REQUIRE(g.cases.size() == 3 + 4);
  CHECK(g.blocks == 2);
  CHECK(g.cases[2].speed_mps == Approx(20 / 3.6));
  CHECK(g.cases[3].obstacle.decel_mps2 == 2.0);
  CHECK(g.cases[3].obstacle.gap_m == 12.0);
  CHECK(g.cases[4].obstacle.gap_m == 40.0);
  CHECK(g.cases[5].obstacle.decel_mps2 == 6.0);
}

TEST_CASE("grid: every kind of mistake gets one line naming the file, the line and the key", "[grid]") {
  const std::string ok = "[cases]\nspeed_kmh = [50]\ngap_m = [30]\n";
  struct Bad {
    std::string text, message;
  };
  const std::vector<Bad> bad{
      {ok + "foo = 1\n", "g.toml:4: key 'cases.foo': unknown key"},
      {ok + "[optimizer]\npopulation = 20\n", "g.toml:4: key 'optimizer': unknown key"},
      {"[cases]\nspeed_kmh = \"fast\"\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': expected a number, a list of numbers or a range {start, stop, step}, got a "
       "string"},
      {"[cases]\nspeed_kmh = [50, \"x\"]\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': expected a number, got a string"},
      {ok + "[optimiser]\npopulation = 4.5\n",
       "g.toml:5: key 'optimiser.population': expected an integer, got a number"},
      {"[cases]\nspeed_kmh = []\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': empty list: an axis needs at least one value"},
      {"[cases]\nspeed_kmh = [50]\ngap_m = [-3]\n", "g.toml:3: key 'cases.gap_m': must be in (0, 10000] (got -3)"},
      {"[cases]\nspeed_kmh = [50, 900]\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': must be between 1 and 250 (got 900)"},
      {ok + "obstacle_decel_mps2 = 40\n",
       "g.toml:4: key 'cases.obstacle_decel_mps2': must be between 0 and 15 (got 40)"},
      {"[cases]\nspeed_kmh = {start = 80, stop = 30, step = 5}\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': the range gives no value: stop (30) is below start (80)"},
      {"[cases]\nspeed_kmh = {start = 30, stop = 80, step = 0}\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': range step must be > 0 (got 0)"},
      {"[cases]\nspeed_kmh = {start = 30, stop = 80}\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': a range needs start, stop and step ('step' is missing)"},
      {"[cases]\nspeed_kmh = {start = 200, stop = 300, step = 50}\ngap_m = [30]\n",
       "g.toml:2: key 'cases.speed_kmh': range value 300 is out of range: must be between 1 and 250"},
      {"[cases]\nspeed_kmh = [50]\nsurface = [\"dry\", \"gravel\"]\ngap_m = [30]\n",
       "g.toml:3: key 'cases.surface': unknown surface 'gravel' (expected dry, wet, snow or ice)"},
      {"[cases]\nspeed_kmh = [50]\n", "g.toml:1: key 'cases.gap_m': missing (give gap_m, gap_over_limit or gap_ttc_s)"},
      {ok + "gap_over_limit = 2\n",
       "g.toml:4: key 'cases.gap_over_limit': give one of gap_m, gap_over_limit and gap_ttc_s"},
      {"[cases]\nspeed_kmh = [50, 50]\ngap_m = 30\n", "g.toml:2: key 'cases.speed_kmh': value 50 appears twice"},
      {"[[cases]]\nspeed_kmh = [50]\ngap_m = 30\n[[cases]]\nspeed_kmh = [40, 50]\ngap_m = 30\n",
       "g.toml:6: key 'cases[1].gap_m': case 50 km/h on dry, gap 30 m is already in the grid (each case may appear "
       "once)"},
      {"[cases]\nspeed_kmh = [15]\nobstacle_speed_kmh = 20\ngap_m = 30\n",
       "g.toml:3: key 'cases.obstacle_speed_kmh': case 15 km/h on dry, gap 30 m, obstacle at 20 km/h: "
       "obstacle_speed_kmh: the obstacle (20 km/h) is not slower than the car (15 km/h) and does not brake, so the gap "
       "never closes; put such cases in a [[cases]] block of their own"},
      {"[cases]\nspeed_kmh = [50]\ngap_over_limit = [0.5]\nskip_below_limit = true\n",
       "g.toml:4: key 'cases.skip_below_limit': no case left: all 1 cases are below the combined limit"},
      {"[cases]\nspeed_kmh = {start = 1, stop = 250, step = 0.0001}\ngap_m = 30\n",
       "g.toml:2: key 'cases.speed_kmh': the range gives 2.49e+06 values, more than 100000"},
      {"[cases]\nspeed_kmh = {start = 10, stop = 250, step = 0.1}\ngap_m = {start = 1, stop = 100, step = 0.1}\n",
       "g.toml:2: key 'cases.speed_kmh': the grid has 2379391 cases, more than the limit of 1000000"},
      {ok + "[solve]\nmodel = \"tricycle\"\n",
       "g.toml:5: key 'solve.model': unknown value 'tricycle' (expected one of: single-track, double-track, point)"},
      {ok + "[solve]\nhorizon_s = 1000\n", "g.toml:5: key 'solve.horizon_s': must be in (0.5, 120] (got 1000)"},
      {ok + "[vehicle]\nmass_kg = -5\n", "g.toml:5: key 'vehicle.mass_kg': must be between 100 and 50000 (got -5)"},
      {ok + "[optimiser]\nweight_f_lo = 0.9\nweight_f_hi = 0.5\n",
       "g.toml:5: key 'optimiser.weight_f_lo': must not exceed weight_f_hi (got 0.9 > 0.5)"},
      {ok + "[optimiser]\npopulation = 50\nmax_evaluations = 10\n",
       "g.toml:6: key 'optimiser.max_evaluations': must be 0 (no budget) or at least the population 50 (got 10)"},
      {ok + "[objective]\nweight_time = 0\nweight_lateral = 0\nweight_position = 0\n",
       "g.toml:7: key 'objective.weight_position': weight_time, weight_lateral and weight_position must not all be 0"},
      {ok + "[solve]\nstep_s = 0.002\noutput_interval_s = 0.001\n",
       "g.toml:6: key 'solve.output_interval_s': must not be below step_s (0.002; got 0.001)"},
      {"speed_kmh = [50]\n", "g.toml:1: key 'cases': missing (a grid needs a [cases] table or [[cases]] blocks)"},
      {"[cases]\nspeed_kmh = [50\n", "g.toml:2:17: Error while parsing array: encountered end-of-file"},
  };
  for (const Bad& b : bad) {
    INFO(b.text);
    CHECK(error_of(b.text) == b.message);
  }
}

TEST_CASE("grid: a bad grid makes swerve generate exit 2 and write nothing", "[grid][cli]") {
  test::ScratchDir tmp("grid_cli");
  const auto grid = test::write_text(tmp / "bad.toml", "[cases]\nspeed_kmh = [50]\nsurface = \"gravel\"\ngap_m = 30\n");
  const auto out = tmp / "out.h5";
  const std::string cmd = "'" + std::string(SWERVE_BINARY) + "' generate '" + grid.string() + "' -o '" + out.string() +
                          "' >/dev/null 2>'" + (tmp / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(test::slurp(tmp / "err") == "swerve: error: " + grid.string() +
                                        ":3: key 'cases.surface': unknown surface 'gravel' (expected dry, wet, "
                                        "snow or ice)\n");
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK_FALSE(std::filesystem::exists(tmp / "out.h5.parts"));
}

TEST_CASE("grid: the shipped grids are valid and of their documented sizes", "[grid]") {
  const std::string dir = std::string(SWERVE_SOURCE_DIR) + "/grids/";
  const Grid smoke = read_grid_file(dir + "smoke.toml");
  CHECK(smoke.cases.size() <= 20);
  const Grid ncap = read_grid_file(dir + "ncap.toml");
  CHECK(ncap.cases.size() == 2 * 15 + 2 * 11 + 4);
  const Grid band = read_grid_file(dir + "band.toml");
  CHECK(band.cases.size() > 1000);
  for (const char* f : {"thesis.toml", "thesis_brake1000.toml", "thesis_horizon10.toml"}) {
    INFO(f);
    const Grid g = read_grid_file(dir + f);
    CHECK(g.settings.objective.kind == ObjectiveKind::thesis);
  }
}

TEST_CASE("grid: the training grids share no scenario with the held-out one", "[grid]") {
  const std::string dir = std::string(SWERVE_SOURCE_DIR) + "/grids/";
  const Grid heldout = read_grid_file(dir + "heldout.toml");
  CHECK(heldout.cases.size() == 62);
  const Grid tune = read_grid_file(dir + "train_tune.toml");
  CHECK(tune.cases.size() == 217);
  CHECK(read_grid_file(dir + "train.toml").cases.size() == 169);
  for (const char* f : {"train.toml", "train_swerve.toml", "train_tune.toml", "learn.toml", "learn_actuators.toml",
                        "learn_tight.toml", "learn_tight_actuators.toml", "band.toml"}) {
    INFO(f);
    for (const CaseSpec& t : read_grid_file(dir + f).cases)
      for (const CaseSpec& h : heldout.cases)
        CHECK_FALSE(t.speed_mps == h.speed_mps);  // heldout's speeds are off every 5 km/h step
  }
}
