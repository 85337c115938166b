// The shipped learned rulebases in closed loop on the model each was trained
// on: examples/replay/learned.fll (docs/usage.md "DAgger") on the single-track model,
// examples/replay/learned_double_track.fll (DAgger on the double-track model,
// docs/studies/2026-12-18-double-track.md) on the double-track model. Each
// swerves where braking cannot stop the car, and brakes without swerving where
// braking suffices. Training scenarios of grids/learn.toml, where the rulebase
// succeeded when it was made; a refit that loses either behaviour fails here.
#include <catch2/catch.hpp>
#include <filesystem>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/io/fll.hpp"
#include "generator/replay/closed_loop.hpp"
#include "generator/sweep/grid.hpp"
#include "grid_fixture.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;

namespace {

struct Runs {
  DriverRun fuzzy, brake_only;
};

struct Shipped {
  const char* file;
  Model model;
};
constexpr Shipped shipped[] = {{"learned.fll", Model::single_track}, {"learned_double_track.fll", Model::double_track}};

Runs drive(const CaseSpec& c, SolveSettings settings, const Shipped& rules, const ClosedLoopSettings& loop = {}) {
  settings.model = rules.model;
  const std::filesystem::path file = std::filesystem::path(SWERVE_SOURCE_DIR) / "examples/replay" / rules.file;
  const fz::Engine engine = fz::read_fll_file(file.string());
  fz::FuzzyController controller(engine, fz::bind_features(engine, file.string()));
  const double horizon_s = estimate_horizon_s(c, settings.vehicle);
  return {run_closed_loop(c, settings, horizon_s, controller, loop), run_brake_only(c, settings, horizon_s)};
}

}  // namespace

TEST_CASE("the shipped learned rulebases swerve where braking fails and brake where braking suffices",
          "[fuzzy][replay]") {
  for (const Shipped& rules : shipped) {
    INFO(rules.file << " on the " << to_string(rules.model) << " model");
    const Grid swerves = swerve::test::fixture_grid("learned-swerves");
    for (const CaseSpec& c : swerves.cases) {
      INFO(c.speed_mps * 3.6 << " km/h on " << to_string(c.surface) << ", gap " << c.obstacle.gap_m << " m");
      const Runs r = drive(c, swerves.settings, rules);
      CHECK(r.brake_only.assessment.outcome != Outcome::success);
      CHECK(r.fuzzy.assessment.outcome == Outcome::success);
      CHECK(r.fuzzy.metrics.min_clearance_m >= 0.2);
      const VehicleConfig& v = swerves.settings.vehicle;
      const double mu_g = v.surfaces.tyre(c.surface, v.switches).D * v.vehicle.gravity_mps2;
      CHECK(r.fuzzy.metrics.peak_ay_mps2 > 0.5 * mu_g);  // a swerve, not a token steer
    }
    // 1.6x at 50 km/h: at 1.3x the double-track car's longer stop no longer makes it.
    const Grid brakes = swerve::test::fixture_grid("learned-brakes");
    for (const CaseSpec& c : brakes.cases) {
      INFO(c.speed_mps * 3.6 << " km/h on " << to_string(c.surface) << ", gap " << c.obstacle.gap_m << " m");
      const Runs r = drive(c, brakes.settings, rules);
      REQUIRE(r.brake_only.assessment.outcome == Outcome::success);
      CHECK(r.fuzzy.assessment.outcome == Outcome::success);
      CHECK(r.fuzzy.metrics.peak_ay_mps2 < 0.1);  // no swerve
    }
  }
}

TEST_CASE("the shipped learned rulebase brakes straight under sensor noise where braking suffices", "[fuzzy][replay]") {
  // Braking at the friction limit, a steer turns the front tyres' braking
  // force sideways and yaws the car the other way: a yaw loop there turns the
  // sensed yaw rate's noise into a growing yaw. (Only learned.fll:
  // learned_double_track.fll was fitted before the fit dropped that loop.)
  const Grid brakes = swerve::test::fixture_grid("learned-brakes-noisy");
  for (const std::uint64_t seed : {1, 2, 3}) {
    ClosedLoopSettings noisy;
    noisy.sensor_noise = 1.0;
    noisy.seed = seed;
    for (const CaseSpec& c : brakes.cases) {
      INFO(c.speed_mps * 3.6 << " km/h on " << to_string(c.surface) << ", gap " << c.obstacle.gap_m << " m, seed "
                             << seed);
      const Runs r = drive(c, brakes.settings, shipped[0], noisy);
      REQUIRE(r.brake_only.assessment.outcome == Outcome::success);
      CHECK(r.fuzzy.assessment.outcome == Outcome::success);
      CHECK(r.fuzzy.metrics.peak_ay_mps2 < 0.5);  // no swerve
    }
  }
}
