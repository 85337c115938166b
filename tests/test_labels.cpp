// Optimal labels: the baselines a result must never lose to, the search's
// margins that keep its successes true at the reference step, and the polish.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "case_fixture.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/error.hpp"
#include "test_process.hpp"

using namespace swerve;

namespace {

using test::at_multiple;
using test::static_case;

Assessment reference_assessment(const CaseSpec& c, const SolveSettings& s, const SolveResult& r,
                                std::span<const double> genes) {
  const EncodingSettings e = encoding_for(c, s, r.horizon_s);
  const ReferenceRun run = run_reference(c, s, decode(genes, e), r.horizon_s);
  return assess(run.metrics, s.objective, s.vehicle.vehicle.gravity_mps2, Road{}.lane_width_m);
}

}  // namespace

TEST_CASE("labels: where full braking succeeds, solve returns it (objective 0, no steer)", "[labels]") {
  // The new-user finding: a lead braking from 45 km/h that full
  // braking avoids, where the search used to return a swerve at 8 m/s^2.
  CaseSpec c = static_case(77, 18);
  c.obstacle.speed_mps = 45.0 / 3.6;
  c.obstacle.decel_mps2 = 4.9;
  const SolveSettings s;
  const SolveResult r = solve(c, s);
  REQUIRE(r.assessment.outcome == Outcome::success);
  CHECK(r.label_source == LabelSource::full_brake);
  CHECK(r.assessment.objective == 0.0);
  CHECK(r.metrics.peak_ay_mps2 == 0.0);
  // Independently of the baselines' code: full braking driven directly.
  const double brake_n = encoding_for(c, s, r.horizon_s).brake_max_n;
  const ReferenceRun brake = run_driver(c, s, r.horizon_s, [&](double) { return Input{0.0, brake_n}; });
  const Assessment b = assess(brake.metrics, s.objective, 9.81, 3.5);
  REQUIRE(b.outcome == Outcome::success);
  CHECK_FALSE(better(b.evaluation, r.assessment.evaluation));
  for (const Sample& p : r.trajectory.samples) REQUIRE(p.y_m == 0.0);
}

TEST_CASE("labels: a longer budget once feasible runs no search where full braking is optimal", "[labels]") {
  CaseSpec c = static_case(77, 18);
  c.obstacle.speed_mps = 45.0 / 3.6;
  c.obstacle.decel_mps2 = 4.9;
  SolveSettings s;
  s.de.feasible_generations = 4 * s.de.generations;
  const SolveResult r = solve(c, s);
  CHECK(r.label_source == LabelSource::full_brake);
  CHECK(r.search.generations == 0);  // the baseline is feasible from the start: no budget of either kind
}

TEST_CASE("labels: where braking fails, the result is never worse than any baseline", "[labels]") {
  for (const CaseSpec& c : {at_multiple(static_case(90, 1), 1.6), at_multiple(static_case(100, 1, Surface::wet), 1.7),
                            at_multiple(static_case(100, 1, Surface::snow), 1.8)}) {
    const SolveSettings s;
    REQUIRE(c.obstacle.gap_m < case_limits(c, s.vehicle, s.objective.clearance_margin_m).braking_gap_m);
    const SolveResult r = solve(c, s);
    INFO(to_string(c.surface) << " " << c.speed_mps * 3.6 << " km/h, gap " << c.obstacle.gap_m << " m");
    std::size_t baselines = 0;
    for (const ReferenceJudgement& j : r.judged) {
      if (j.source == LabelSource::search) continue;
      ++baselines;
      // Re-simulated here, not taken from the solver's own judgement.
      const Assessment a = reference_assessment(c, s, r, j.genes);
      INFO(to_string(j.source) << ": " << to_string(a.outcome) << " " << a.objective);
      CHECK(a.objective == j.assessment.objective);
      CHECK_FALSE(better(a.evaluation, r.assessment.evaluation));
      if (j.source == LabelSource::full_brake) CHECK(a.outcome != Outcome::success);  // braking fails here
    }
    CHECK(baselines == baseline_sources.size());
    CHECK(r.assessment.outcome == Outcome::success);
    const Assessment again = reference_assessment(c, s, r, r.best_genes);
    CHECK(again.objective == r.assessment.objective);
  }
}

TEST_CASE("labels: the baseline families have the shapes they are named for", "[labels]") {
  const CaseSpec c = at_multiple(static_case(90, 1), 1.6);
  const SolveSettings s;
  const double horizon = estimate_horizon_s(c, s.vehicle);
  const EncodingSettings e = encoding_for(c, s, horizon);
  const GeneLayout g = gene_layout(e);
  auto family = [&](LabelSource f) { return baseline_family(f, e, 0.05, 9.81, c.speed_mps, PassSide::left); };
  const std::vector<double> brake = family(LabelSource::full_brake);
  REQUIRE(brake.size() == g.count);
  const Manoeuvre m = decode(brake, e);
  for (double t = 0.0; t < horizon; t += 0.1) {
    CHECK(m.steer_rad(t) == 0.0);
    CHECK(m.brake_n(t) == Approx(e.brake_max_n));
  }
  const std::vector<double> steer = family(LabelSource::steer_only);
  REQUIRE(steer.size() % g.count == 0);
  for (std::size_t i = 0; i < steer.size() / g.count; ++i) {
    const Manoeuvre k = decode(std::span<const double>(steer).subspan(i * g.count, g.count), e);
    CHECK(k.brake_peak_n() == 0.0);
    CHECK(k.steer_rad(0.25 * k.steer_end_s()) > 0.0);  // out to the left first
  }
  const std::vector<double> both = family(LabelSource::brake_then_steer);
  for (std::size_t i = 0; i < both.size() / g.count; ++i) {
    const Manoeuvre k = decode(std::span<const double>(both).subspan(i * g.count, g.count), e);
    CHECK(k.brake_n(0.0) == Approx(e.brake_max_n));
    // The brake is off when the steer begins (or, for a steer that begins
    // within the release time, as soon as the release allows).
    CHECK(k.brake_zero_s() <= std::max(k.steer_start_s(), e.brake_release_s) + 1e-9);
    CHECK(k.steer_start_s() > 0.0);
  }
  // The count the sweep's cost model uses is the families' own.
  CHECK((brake.size() + steer.size() + both.size()) / g.count == baseline_member_count());
}

TEST_CASE("labels: the search's margins are stricter than the reference's success", "[labels]") {
  const ObjectiveSettings ref;
  const ObjectiveSettings search = search_objective(ref, SolveSettings{}.search_margins);
  RunMetrics m;
  m.duration_s = 8.0;
  m.min_clearance_m = ref.clearance_margin_m + 0.01;  // a success at the reference, too close for the search
  m.max_road_excess_m = -0.5;
  m.final_y_m = 0.1;
  CHECK(assess(m, ref, 9.81, 3.5).outcome == Outcome::success);
  CHECK(assess(m, search, 9.81, 3.5).outcome == Outcome::collision);
  m.min_clearance_m = 1.0;
  m.max_road_excess_m = -0.01;
  CHECK(assess(m, ref, 9.81, 3.5).outcome == Outcome::success);
  CHECK(assess(m, search, 9.81, 3.5).outcome == Outcome::off_road);
  m.max_road_excess_m = -0.5;
  m.final_lateral_speed_mps = 0.95 * ref.settle_lateral_speed_mps;
  CHECK(assess(m, ref, 9.81, 3.5).outcome == Outcome::success);
  CHECK(assess(m, search, 9.81, 3.5).outcome == Outcome::not_settled);
  // The weighted sum is the same: margins change feasibility, not the ranking among successes.
  m.final_lateral_speed_mps = 0.0;
  CHECK(assess(m, ref, 9.81, 3.5).objective == assess(m, search, 9.81, 3.5).objective);
}

namespace {
// Every candidate the search found feasible is a success when re-run at the
// reference step, and so is the result.
void check_search_successes_hold(std::size_t budget_factor) {
  for (const CaseSpec& c :
       {at_multiple(static_case(90, 1), 1.6), at_multiple(static_case(110, 1, Surface::wet), 1.7)}) {
    SolveSettings s;
    s.de.generations *= budget_factor;
    s.de.stall_generations *= budget_factor;
    const SolveResult r = solve(c, s);
    INFO(budget_factor << "x, " << to_string(c.surface) << " " << c.speed_mps * 3.6 << " km/h");
    std::size_t checked = 0;
    for (const ReferenceJudgement& j : r.judged) {
      if (!feasible(j.search_evaluation)) continue;
      ++checked;
      CHECK(j.assessment.outcome == Outcome::success);
    }
    CHECK(checked > 0);
    CHECK(r.assessment.outcome == Outcome::success);
  }
}
}  // namespace

TEST_CASE("labels: every search-feasible candidate stays a success at the reference step", "[labels]") {
  check_search_successes_hold(1);
}

TEST_CASE("labels: a 10x longer search loses no success at the reference step", "[labels][slow]") {
  // The longer search polishes its members towards the constraints, which
  // the margins must absorb (without them it collided at 1 ms).
  check_search_successes_hold(10);
}

TEST_CASE("labels: the polish never returns worse than it started and keeps to its budget", "[labels]") {
  const CaseSpec c = at_multiple(static_case(90, 1), 1.6);
  SolveSettings s;
  s.polish.method = PolishMethod::none;
  const SolveResult unpolished = solve(c, s);
  REQUIRE(unpolished.assessment.outcome == Outcome::success);
  const double horizon = unpolished.horizon_s;
  const EncodingSettings e = encoding_for(c, s, horizon);
  const ManoeuvreProblem problem(s.model, s.vehicle, c, e, search_objective(s.objective, s.search_margins),
                                 resolved_search_step_s(s), false);
  Evaluation start;
  problem.evaluate(unpolished.best_genes, 1, std::span<Evaluation>(&start, 1));
  for (PolishMethod m :
       {PolishMethod::bobyqa, PolishMethod::cobyla, PolishMethod::sbplx, PolishMethod::cobyla_constraints}) {
    PolishSettings p;
    p.method = m;
    p.max_evaluations = 60;
    const PolishResult out = polish(problem, unpolished.best_genes, start, p);
    INFO(to_string(m));
    CHECK(out.evaluations <= 60);
    CHECK(out.evaluations > 10);
    CHECK_FALSE(better(start, out.evaluation));
    Evaluation again;
    problem.evaluate(out.genes, 1, std::span<Evaluation>(&again, 1));
    CHECK(again.objective == out.evaluation.objective);  // the genes it returns are the ones it scored
  }
  // Through solve(): the polish is kept only when the reference step agrees.
  s.polish = PolishSettings{};
  const SolveResult polished = solve(c, s);
  CHECK_FALSE(better(unpolished.assessment.evaluation, polished.assessment.evaluation));
  CHECK(polished.polish_evaluations > 0);
  CHECK(polished.polish_evaluations <= s.polish.max_evaluations);
}

TEST_CASE("labels: the success constraints are all <= 0 exactly where assess() finds a success", "[labels]") {
  // Metrics drawn around every threshold, so that each criterion is met and
  // missed many times, alone and together.
  ObjectiveSettings s;
  s.road_margin_m = 0.02;
  std::mt19937_64 rng(7);
  auto around = [&](double centre, double spread) {
    return std::uniform_real_distribution<double>(centre - spread, centre + spread)(rng);
  };
  int successes = 0;
  for (int i = 0; i < 20000; ++i) {
    RunMetrics m;
    m.min_clearance_m = around(s.clearance_margin_m, 0.3);
    m.max_road_excess_m = around(-s.road_margin_m, 0.3);
    m.final_y_m = around(0.0, 2.0 * s.settle_offset_m);
    m.final_lateral_speed_mps = around(0.0, 2.0 * s.settle_lateral_speed_mps);
    m.final_psi_rad = around(0.0, 2.0 * s.settle_heading_rad);
    m.unresolved_m = i % 4 == 0 ? around(0.5, 0.5) : 0.0;
    m.peak_ay_mps2 = around(4.0, 3.0);
    const Assessment a = assess(m, s, 9.81, 3.5);
    const auto c = success_constraints(m, s);
    const bool all_met = std::all_of(c.begin(), c.end(), [](double v) { return v <= 0.0; });
    INFO("case " << i);
    REQUIRE(all_met == (a.outcome == Outcome::success));
    REQUIRE(all_met == (a.violation == 0.0));
    successes += all_met;
  }
  CHECK(successes > 200);
  CHECK(successes < 19800);
}

TEST_CASE("labels: bad polish settings are one line naming the option, exit 2, no file", "[labels][cli]") {
  const auto out = std::filesystem::temp_directory_path() / "swerve_bad_polish.h5";
  std::filesystem::remove(out);
  CHECK_THROWS_WITH(parse_polish_method("newton", "--polish"),
                    Catch::Contains("--polish: unknown polish method 'newton'"));
  PolishSettings p;
  p.max_evaluations = 0;
  CHECK_THROWS_AS(validate(p), InputError);
  struct Bad {
    std::vector<std::string> args;
    std::string message;
  };
  const Bad bad[] = {
      {{"--polish", "newton"}, "--polish: unknown polish method 'newton'"},
      {{"--polish-evaluations", "-5"}, "--polish-evaluations: must be between 1 and 1000000 (got -5)"},
      {{"--polish-evaluations", "0"}, "--polish-evaluations: must be between 1 and 1000000 (got 0)"},
  };
  const auto log = std::filesystem::temp_directory_path() / "swerve_bad_polish.log";
  for (const Bad& b : bad) {
    std::vector<std::string> args{"solve", "--speed-kmh", "80", "--gap-m", "30", "-o", out.string()};
    args.insert(args.end(), b.args.begin(), b.args.end());
    INFO(b.args[0] << " " << b.args[1]);
    CHECK(test::run_swerve(args, log) == 2);
    std::ifstream in(log);
    const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(err, Catch::Matchers::Contains(b.message));
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}
