// The tracking structure (swerve fit --structure tracking): the law's gains
// and brake fractions come back from samples of a known law, and the fitted
// rulebase says the law in every cell, with the right signs.
#include <catch2/catch.hpp>

#include <algorithm>

#include "fuzzy/fit.hpp"
#include "fuzzy/tracking_law.hpp"
#include "generator/util/error.hpp"
#include "tests/training_set_fixture.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;

namespace {

using test::feature_index;

const fz::TrackingLaw known{0.3, 0.2, 0.0, 0.9, 0.4, 0.6};

// Samples of `known` over every regime, as a training set of five cases.
fz::TrainingSet known_samples() {
  fz::TrainingSet s;
  std::size_t n = 0;
  for (double phase : {0.0, 1.0, 2.0})
    for (double ratio : {0.5, 2.0})
      for (double e = -3.0; e <= 3.0; e += 0.5)
        for (double v = -3.0; v <= 3.0; v += 0.75) {
          fz::Features f{};
          f[feature_index("phase")] = phase;
          f[feature_index("brake_ratio")] = phase > 0.0 ? fz::brake_ratio_cap : ratio;
          f[feature_index("lateral_error_m")] = e;
          f[feature_index("lateral_speed_mps")] = v;
          const auto cmd = fz::tracking_command(known, phase, f[feature_index("brake_ratio")], e, v);
          test::add_sample(s, f, cmd[0], cmd[1], n++ % 5, 0.0);
        }
  test::add_cases(s, 5);
  return s;
}

}  // namespace

TEST_CASE("tracking: the law's gains and brake fractions come back from its own samples", "[fuzzy][fit]") {
  const fz::TrainingSet s = known_samples();
  std::vector<double> x, y;
  const std::vector<std::size_t> in = fz::tracking_fit_inputs();
  REQUIRE(in.size() == 4);
  for (std::size_t i = 0; i < s.count(); ++i) {
    for (std::size_t j : in) x.push_back(s.features[i * fz::feature_count + j]);
    y.push_back(s.outputs[2 * i]);
    y.push_back(s.outputs[2 * i + 1]);
  }
  const fz::TrackingLaw law = fz::fit_tracking_law(x, y, false);
  CHECK(law.kp_per_m == Approx(known.kp_per_m));
  CHECK(law.kd_s_per_m == Approx(known.kd_s_per_m));
  CHECK(law.brake_stop == Approx(known.brake_stop));
  CHECK(law.brake_evade == Approx(known.brake_evade));
  CHECK(law.brake_past == Approx(known.brake_past));
  // No evasion sample: nothing to fit the gains on.
  CHECK_THROWS_AS(fz::fit_tracking_law(std::vector<double>{0.0, 0.5, 1.0, 0.0}, std::vector<double>{0.0, 1.0}, false),
                  InputError);
}

TEST_CASE("tracking: the fitted rulebase says the law in every cell", "[fuzzy][fit]") {
  fz::FitOptions o;
  o.structure = fz::FitStructure::tracking;
  o.inputs = fz::tracking_fit_inputs();
  o.terms = 5;
  o.range_quantile = 0.0;
  o.tune_generations = 0;
  const fz::FitResult fit = fz::fit_controller(known_samples(), o);
  CHECK(fit.report.structure == fz::FitStructure::tracking);
  CHECK(fit.report.law.kp_per_m == Approx(known.kp_per_m));
  CHECK(fit.engine.rule_count() == 3 * 2 * 5 * 5);
  REQUIRE(fit.engine.inputs().at(0).name == "phase");
  fz::Engine e = fit.engine;
  const auto eval = [&](double phase, double ratio, double err, double v) {
    const std::vector<double> in{phase, ratio, err, v};
    const auto out = e.process(in);
    return std::array<double, 2>{out[0], out[1]};
  };
  // Braking suffices: straight on, braking hard.
  const auto stop = eval(0.0, 0.5, 3.0, 0.0);
  CHECK(stop[0] == Approx(0.0).margin(1e-9));
  CHECK(stop[1] > 0.7);
  // Evading: towards the target, against the lateral speed; brake eased.
  const auto towards = eval(0.0, 2.0, 3.0, 0.0), away = eval(0.0, 2.0, -3.0, 0.0), damped = eval(0.0, 2.0, 0.0, 3.0);
  CHECK(towards[0] > 0.5);
  CHECK(away[0] < -0.5);
  CHECK(damped[0] < -0.3);
  CHECK(towards[1] < stop[1]);
  // At a cell centre the law's steer is met to within half an output term spacing.
  const double half_spacing = 0.5 * fit.layout.outputs[0].spacing();
  for (double err : {-3.0, -1.5, 0.0, 1.5, 3.0})
    CHECK(std::abs(eval(1.0, 3.0, err, 0.0)[0] - std::clamp(known.kp_per_m * err, fit.layout.outputs[0].lo,
                                                             fit.layout.outputs[0].hi)) <= half_spacing + 1e-9);
  // Other inputs are refused.
  o.inputs = fz::default_fit_inputs();
  CHECK_THROWS_AS(fz::fit_controller(known_samples(), o), InputError);
}

TEST_CASE("tracking: with heading the third gain comes back too, and a given law is read", "[fuzzy][fit]") {
  const fz::TrackingLaw law{0.25, 0.15, 1.5, 1.0, 0.0, 0.2};
  std::vector<double> x, y;
  for (double e = -3.0; e <= 3.0; e += 1.0)
    for (double v = -2.0; v <= 2.0; v += 1.0)
      for (double psi = -0.2; psi <= 0.2; psi += 0.1) {
        const double row[5] = {0.0, 2.0, e, v, psi};
        x.insert(x.end(), row, row + 5);
        const auto cmd = fz::tracking_command(law, 0.0, 2.0, e, v, psi);
        y.insert(y.end(), cmd.begin(), cmd.end());
      }
  const fz::TrackingLaw back = fz::fit_tracking_law(x, y, true);
  CHECK(back.kp_per_m == Approx(law.kp_per_m));
  CHECK(back.kd_s_per_m == Approx(law.kd_s_per_m));
  CHECK(back.kh_per_rad == Approx(law.kh_per_rad));
  CHECK(back.brake_evade == Approx(law.brake_evade));
  CHECK(fz::tracking_fit_inputs(true).size() == 5);
  const fz::TrackingLaw given = fz::parse_tracking_law("0.2,0.1,2,1,0,0", "--tracking-law");
  CHECK(given.kp_per_m == 0.2);
  CHECK(given.kh_per_rad == 2.0);
  CHECK(given.brake_stop == 1.0);
  CHECK_THROWS_AS(fz::parse_tracking_law("0.2,0.1,2,1,0", "--tracking-law"), InputError);
  CHECK_THROWS_AS(fz::parse_tracking_law("0.2,0.1,2,1,0,x", "--tracking-law"), InputError);
}
