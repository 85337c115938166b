// The cascade structure (swerve fit --structure cascade): the law's regimes
// and signs, the rulebase saying it in every cell, track_limit fitted from the
// samples' lateral acceleration, and — on the real single-track model in
// closed loop — a swerve that brake-only cannot do.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "fuzzy/controller/cascade_law.hpp"
#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/learn/fit.hpp"
#include "generator/manoeuvre/case.hpp"
#include "generator/replay/closed_loop.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/util/error.hpp"
#include "grid_fixture.hpp"
#include "tests/training_set_fixture.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;

namespace {

using test::feature_index;

// Three cases of samples 0.05 s apart: two swerves whose lateral speed ramps
// at 0.5 and 0.9 mu g (friction 0.5) and one that brakes (brake_ratio < 1 at
// its start), whose 2 mu g lateral "acceleration" must not count.
fz::TrainingSet ramp_samples() {
  fz::TrainingSet s;
  const double g = VehicleParams{}.gravity_mps2, mu = 0.5, dt = 0.05;
  const double rate[3] = {0.5, 0.9, 2.0}, ratio[3] = {1.5, 2.0, 0.6};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < 20; ++k) {
      fz::Features f{};
      f[feature_index("brake_ratio")] = ratio[c];
      f[feature_index("friction")] = mu;
      f[feature_index("lateral_speed_mps")] = rate[c] * mu * g * dt * static_cast<double>(k < 10 ? k : 20 - k);
      test::add_sample(s, f, 0.0, 0.0, c, dt * static_cast<double>(k));
    }
  test::add_cases(s, 3);
  return s;
}

fz::FitOptions cascade_options() {
  fz::FitOptions o;
  o.structure = fz::FitStructure::cascade;
  o.inputs = fz::grid_fit_inputs(fz::FitStructure::cascade);
  o.tune_generations = 0;
  return o;
}

}  // namespace

TEST_CASE("cascade: brake while braking suffices, else clear the obstacle, stop in time, and mind the yaw",
          "[fuzzy][fit]") {
  const fz::CascadeLaw law;
  // Braking suffices: straight, full brake.
  CHECK(fz::cascade_command(law, 0.5, 2.0, 3.0, 0.0) == std::array<double, 2>{0.0, law.brake_stop});
  // The clearance asks for more than the stopping loop: it wins, with its gain.
  const auto clear = fz::cascade_command(law, 2.0, 0.5, 0.0, 0.0);
  CHECK(clear[0] == Approx(std::min(1.0, (1.0 + law.yaw_gain) * law.clear_gain * 0.5)));
  CHECK(clear[1] == 0.0);
  // Already clear (clear_ratio < 0): the stopping loop decides; far from the
  // target it saturates at track_limit, past it it steers back.
  CHECK(fz::cascade_command(law, 3.0, -3.0, 10.0, 0.0)[0] ==
        Approx(std::min(1.0, (1.0 + law.yaw_gain) * law.track_limit)));
  CHECK(fz::cascade_command(law, 3.0, -3.0, -1.0, 0.0)[0] < 0.0);
  // A stopping demand cannot undo a clearance still needed.
  CHECK(fz::cascade_command(law, 3.0, 0.4, -10.0, law.clear_gain * 0.4)[0] == Approx(law.clear_gain * 0.4));
  // The yaw loop: turning harder than asked steers back, and mirrors exactly.
  const auto spin = fz::cascade_command(law, 3.0, -3.0, 0.0, 0.3);
  CHECK(spin[0] == Approx(-0.3 * law.yaw_gain));
  CHECK(fz::cascade_command(law, 3.0, -3.0, 0.0, 2.0)[0] == -1.0);  // within the steer's range
  CHECK(fz::cascade_command(law, 3.0, -3.0, 0.0, -0.3)[0] == Approx(-spin[0]));
  CHECK(fz::cascade_command(law, 3.0, -3.0, -1.0, 0.2)[0] ==
        Approx(-fz::cascade_command(law, 3.0, -3.0, 1.0, -0.2)[0]));
}

TEST_CASE("cascade: track_limit is the median peak lateral acceleration of the swerves, and a law is read",
          "[fuzzy][fit]") {
  const fz::TrainingSet s = ramp_samples();
  // Swerves peak at 0.5 and 0.9 mu g; the median of two is the upper one; the braking case is left out.
  const double g = VehicleParams{}.gravity_mps2;
  CHECK(fz::fit_track_limit(s, g).value() == Approx(0.9));
  fz::TrainingSet held = s;
  std::fill(held.heldout.begin(), held.heldout.begin() + 20, std::uint8_t{1});  // case 0 held back
  CHECK(fz::fit_track_limit(held, g).value() == Approx(0.9));
  std::fill(held.heldout.begin(), held.heldout.begin() + 40, std::uint8_t{1});  // no swerve left: the default stays
  CHECK(!fz::fit_track_limit(held, g).has_value());
  fz::FitOptions o = cascade_options();
  const fz::FitResult braking_only = fz::fit_controller(held, o);
  CHECK(!braking_only.report.track_limit_fitted);
  CHECK(braking_only.report.cascade_law.track_limit == fz::CascadeLaw{}.track_limit);
  const fz::CascadeLaw given = fz::parse_cascade_law("1.2,0.9,0.6,1.5,3,1", "--cascade-law");
  CHECK(given.clear_gain == 1.2);
  CHECK(given.track_limit == 0.6);
  CHECK(given.yaw_gain == 3.0);
  CHECK_THROWS_AS(fz::parse_cascade_law("1.2,0.9,0.6,1.5,3", "--cascade-law"), InputError);
  CHECK_THROWS_AS(fz::parse_cascade_law("1.2,0.9,0.6,0,3,1", "--cascade-law"), InputError);
}

TEST_CASE("cascade: the rulebase says the law at every cell centre", "[fuzzy][fit]") {
  const fz::FitResult fit = fz::fit_controller(ramp_samples(), cascade_options());
  REQUIRE(fit.report.structure == fz::FitStructure::cascade);
  CHECK(fit.report.track_limit_fitted);
  CHECK(fit.report.cascade_law.track_limit == Approx(0.9));
  const auto axes = fz::cascade_input_axes();
  std::size_t cells = 1;
  for (const auto& a : axes) cells *= a.n;
  CHECK(fit.engine.rule_count() == cells);
  REQUIRE(fit.engine.inputs().size() == 4);
  for (std::size_t j = 0; j < 4; ++j) CHECK(fit.engine.inputs()[j].name == fz::cascade_inputs[j]);
  fz::Engine e = fit.engine;
  const double half_spacing = 0.5 * fz::cascade_output_axes()[0].spacing();
  std::size_t checked = 0;
  for (std::size_t b = 0; b < axes[1].n; ++b)
    for (std::size_t c = 0; c < axes[2].n; ++c)
      for (std::size_t d = 0; d < axes[3].n; ++d) {
        const std::vector<double> in{3.0, axes[1].base(b), axes[2].base(c), axes[3].base(d)};
        const auto want = fz::cascade_command(fit.report.cascade_law, in[0], in[1], in[2], in[3]);
        const auto got = e.process(in);
        CHECK(std::fabs(got[0] - want[0]) <= half_spacing + 1e-9);
        ++checked;
      }
  CHECK(checked == cells / 2);
  CHECK(e.process(std::vector<double>{0.5, 1.0, 2.0, 0.0})[1] > 1.0);  // braking: beyond mu m g, the actuator decides
  // The yaw loop still answers a yaw beyond what the tyres hold (turn_ratio past 1, a spin
  // starting): taking a swerve back (demand -0.77) while yawing back at 1.4 it steers against
  // the yaw (the law: +0.49); at 0.9 with it (-0.51). An axis ending at 1 would say -0.31 for both.
  const double back = e.process(std::vector<double>{3.0, -1.0, -3.0, -1.4})[0];
  CHECK(back > 0.3);
  CHECK(e.process(std::vector<double>{3.0, -1.0, -3.0, -0.9})[0] < back - 0.5);
  // Only its own inputs, and fractions.
  fz::FitOptions o = cascade_options();
  o.inputs = fz::default_fit_inputs();
  CHECK_THROWS_AS(fz::fit_controller(ramp_samples(), o), InputError);
  o = cascade_options();
  o.fraction_outputs = false;
  CHECK_THROWS_AS(fz::fit_controller(ramp_samples(), o), InputError);
}

TEST_CASE("cascade: in closed loop on the single-track model it swerves past where braking cannot stop",
          "[fuzzy][fit]") {
  // 100 km/h on dry and 90 km/h on wet at 1.6 x the combined limit:
  // braking alone is not enough; the cascade rulebase must miss the obstacle,
  // stay on the road and come back to settle in its lane.
  const Grid grid = swerve::test::fixture_grid("cascade-test");
  const fz::FitResult fit = fz::fit_controller(ramp_samples(), cascade_options());
  for (const CaseSpec& c : grid.cases) {
    INFO(c.speed_mps * 3.6 << " km/h");
    const double horizon_s = estimate_horizon_s(c, grid.settings.vehicle);
    fz::FuzzyController controller(fit.engine, fz::bind_features(fit.engine, "cascade.fll"));
    // Braking alone collides here: the case needs the swerve.
    REQUIRE(run_brake_only(c, grid.settings, horizon_s).assessment.outcome != Outcome::success);
    const DriverRun run = run_closed_loop(c, grid.settings, horizon_s, controller, {});
    CHECK(run.assessment.outcome == Outcome::success);
    CHECK(run.metrics.min_clearance_m >= 0.2);
    double max_abs_y = 0.0;
    for (const Sample& p : run.trajectory.samples) max_abs_y = std::max(max_abs_y, std::fabs(p.y_m));
    CHECK(max_abs_y > 1.5);  // beside the obstacle, not behind it
  }
}
