// Closed-loop tuning (swerve fit --closed-loop-tune): a small deterministic
// run lowers the closed-loop cost on a few scenarios, never ends above its
// start, and gives the same rulebase whatever the thread count; filling the
// empty rule cells takes the nearest fitted rule's conclusions.
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/closed_loop_tune.hpp"
#include "fuzzy/learn/fit.hpp"
#include "fuzzy/learn/wang_mendel.hpp"
#include "generator/util/error.hpp"
#include "grid_fixture.hpp"
#include "tests/constant_controller.hpp"
#include "tests/training_set_fixture.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;

namespace {

using test::feature_index;

// Samples of a timid lane-change law on the physical features (steer a
// fraction towards the target, damped by the lateral speed; brake when braking
// alone suffices): a real fit through the real engine, which drives but not
// well, so tuning has something to improve.
fz::TrainingSet law_samples() {
  fz::TrainingSet s;
  const std::size_t br = feature_index("brake_ratio"), le = feature_index("lateral_error_m"),
                    vy = feature_index("lateral_speed_mps");
  std::size_t n = 0;
  for (double ratio = 0.0; ratio <= 3.0; ratio += 0.25)
    for (double e = -4.0; e <= 4.0; e += 0.5)
      for (double v = -3.0; v <= 3.0; v += 0.5) {
        fz::Features f{};
        f[br] = ratio;
        f[le] = e;
        f[vy] = v;
        const bool steer = ratio > 1.0;
        test::add_sample(s, f, steer ? std::clamp(0.08 * e - 0.1 * v, -0.4, 0.4) : 0.0, steer ? 0.0 : 1.0, n++ % 5,
                         0.0);
      }
  test::add_cases(s, 5);
  return s;
}

fz::FitResult law_fit() {
  fz::FitOptions o;
  o.structure = fz::FitStructure::wang_mendel;
  o.inputs = {feature_index("brake_ratio"), feature_index("lateral_error_m"), feature_index("lateral_speed_mps")};
  o.terms = 3;
  o.range_quantile = 0.0;
  o.tune_generations = 0;
  return fz::fit_controller(law_samples(), o);
}

Grid three_scenarios() { return swerve::test::fixture_grid("tune-test"); }

}  // namespace

TEST_CASE("closed-loop tuning lowers the closed-loop cost and is the same on 1 and 2 threads", "[fuzzy][fit]") {
  const fz::FitResult fit = law_fit();
  REQUIRE(fit.engine.outputs().at(0).name == "steer_fraction");
  const Grid grid = three_scenarios();
  fz::ClosedLoopTuneOptions o;
  o.generations = 4;
  o.population = 6;
  o.seed = 5;
  const auto run = [&](std::size_t threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return fz::tune_closed_loop(fit.layout, fit.rules, fit.genes, grid, o);
  };
  const fz::ClosedLoopTuneResult one = run(1), two = run(2);
  CHECK(one.start.scenarios == 3);
  CHECK(one.evaluations == 6 * 5);
  // The start is the fitted rulebase, scored as closed_loop_score scores it.
  const fz::ClosedLoopScore start = fz::closed_loop_score(fit.engine, grid, o.loop);
  CHECK(one.start.cost == start.cost);
  CHECK(one.start.successes == start.successes);
  CHECK(one.tuned.cost < one.start.cost);
  CHECK(one.tuned.cost == fz::closed_loop_score(one.engine, grid, o.loop).cost);
  CHECK(fz::to_fll(one.engine) == fz::to_fll(two.engine));
  CHECK(one.tuned.cost == two.tuned.cost);
  // Rules tuned too: a longer gene vector, still never above the start.
  o.consequents = true;
  o.generations = 2;
  const fz::ClosedLoopTuneResult rules = run(2);
  CHECK(rules.genes.size() > one.genes.size());  // the rules' conclusions are genes too
  CHECK(rules.start.cost == start.cost);
  // The cost it reports is the rulebase's it returns, and the tuning never ends above its start.
  CHECK(rules.tuned.cost == fz::closed_loop_score(rules.engine, grid, o.loop).cost);
  CHECK(rules.tuned.cost <= rules.start.cost);
}

using test::constant_controller;

TEST_CASE("the closed-loop cost ranks a partial swerve above braking straight into the obstacle", "[fuzzy][fit]") {
  // 100 km/h on dry at 1.3 x the combined limit: braking alone cannot stop in time.
  const Grid grid = swerve::test::fixture_grid("short");
  const CaseSpec& c = grid.cases.at(0);
  const double horizon_s = estimate_horizon_s(c, grid.settings.vehicle);
  const auto drive = [&](const fz::Engine& e) {
    fz::FuzzyController controller(e, fz::bind_features(e, "constant.fll"));
    return run_closed_loop(c, grid.settings, horizon_s, controller, {});
  };
  const fz::Engine brake = constant_controller(0.0, 1.0), swerve = constant_controller(0.15, 0.3);
  const DriverRun straight = drive(brake), partial = drive(swerve);
  REQUIRE(straight.assessment.outcome == Outcome::collision);
  REQUIRE(partial.assessment.outcome != Outcome::success);
  // Straight on, the car is as far from clearing it when it arrives as at the start.
  const double straight_short = fz::lateral_shortfall_fraction(straight.controls);
  const double partial_short = fz::lateral_shortfall_fraction(partial.controls);
  CHECK(straight_short == Approx(1.0));
  CHECK(partial_short < 0.9);
  // By the violation alone (the old cost) braking straight ranks better: the reason for the shortfall term.
  CHECK(straight.assessment.violation < partial.assessment.violation);
  CHECK(fz::scenario_cost(partial.assessment, partial_short) < fz::scenario_cost(straight.assessment, straight_short));
  // Every failure costs more than any success; a success costs its objective.
  Assessment ok;
  ok.objective = 0.4;
  CHECK(fz::scenario_cost(ok, 1.0) == 0.4);
  CHECK(fz::scenario_cost(partial.assessment, 0.0) > fz::failure_floor);
  // Without the features in the log there is no shortfall to measure.
  CHECK(fz::lateral_shortfall_fraction(ControlLog{}) == 0.0);
}
