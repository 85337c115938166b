// Cases that start mid-manoeuvre (case.hpp's StartState): the state and the
// accrued metrics carry over exactly, and a re-solve from a state on an
// optimal trajectory is at least as good as that trajectory's remainder.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "case_fixture.hpp"
#include "generator/io/dataset.hpp"
#include "generator/io/start_case_toml.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/error.hpp"
#include "test_process.hpp"

using namespace swerve;

namespace {

using test::at_multiple;
using test::static_case;

// The case that goes on from `t_s` into the run of `m` on `c`.
CaseSpec case_at(const CaseSpec& c, const SolveSettings& s, const Manoeuvre& m, double horizon_s, double t_s) {
  std::optional<CaseSpec> out;
  const auto step = static_cast<std::size_t>(std::llround(t_s / s.step_s));
  run_driver(
      c, s, horizon_s,
      [&](double t) {
        return Input{m.steer_rad(t), m.brake_n(t)};
      },
      [&](const Simulator& sim, const RunMetrics& so_far) {
        if (sim.steps() == step) out = case_from(c, sim, so_far);
      });
  REQUIRE(out);
  return *out;
}

Assessment judged(const ReferenceRun& run, const SolveSettings& s) {
  return assess(run.metrics, s.objective, s.vehicle.vehicle.gravity_mps2, Road{}.lane_width_m);
}

}  // namespace

TEST_CASE("from state: the remainder of a run, started from its state, measures the same run", "[from-state]") {
  const CaseSpec c = at_multiple(static_case(90, 1), 1.6);
  const SolveSettings s;
  const SolveResult r = solve(c, s);
  REQUIRE(r.assessment.outcome == Outcome::success);
  REQUIRE(r.metrics.peak_ay_mps2 > 1.0);
  for (const double t0 : {0.25, 0.8, 1.6}) {
    INFO("t0 = " << t0);
    const CaseSpec from = case_at(c, s, r.manoeuvre, r.horizon_s, t0);
    REQUIRE(from.start);
    CHECK(from.start->accrued.elapsed_s == Approx(t0));
    CHECK(from.start->vehicle.state.x_m == 0.0);
    const ReferenceRun tail = run_reference(from, s, r.manoeuvre.shifted(t0), r.horizon_s - t0);
    const Assessment a = judged(tail, s);
    CHECK(a.outcome == r.assessment.outcome);
    CHECK(a.objective == Approx(r.assessment.objective).epsilon(1e-9));
    CHECK(tail.metrics.min_clearance_m == Approx(r.metrics.min_clearance_m).epsilon(1e-9));
    CHECK(tail.metrics.peak_ay_mps2 == Approx(r.metrics.peak_ay_mps2).epsilon(1e-9));
    CHECK(tail.metrics.final_y_m == Approx(r.metrics.final_y_m).margin(1e-9));
    CHECK(tail.metrics.duration_s == Approx(r.metrics.duration_s));
    // Positions along the road go on from x(t0), the obstacle's with them.
    const double x0 = r.trajectory.samples[static_cast<std::size_t>(std::lround(t0 / s.output_interval_s))].x_m;
    CHECK(tail.trajectory.samples.back().x_m + x0 == Approx(r.trajectory.samples.back().x_m).epsilon(1e-12));
    const VehicleParams& v = s.vehicle.vehicle;
    CHECK(obstacle_rect(from.obstacle, v, Road{}, 0.5).centre_x_m + x0 ==
          Approx(obstacle_rect(c.obstacle, v, Road{}, t0 + 0.5).centre_x_m));
  }
}

TEST_CASE("from state: searching again from an optimal trajectory's state is at least as good as its remainder",
          "[from-state]") {
  for (const CaseSpec& c : {at_multiple(static_case(90, 1), 1.6), at_multiple(static_case(80, 1, Surface::wet), 1.8)}) {
    SolveSettings s;
    const SolveResult r = solve(c, s);
    REQUIRE(r.assessment.outcome == Outcome::success);
    for (const double t0 : {0.3, 1.0}) {
      INFO(to_string(c.surface) << " t0 = " << t0);
      const CaseSpec from = case_at(c, s, r.manoeuvre, r.horizon_s, t0);
      SolveSettings again = s;
      again.horizon_s = r.horizon_s - t0;
      const Continuation planned{r.manoeuvre.shifted(t0), r.best_genes, t0};
      const SolveResult q = solve(from, again, &planned);
      CHECK(q.assessment.outcome == Outcome::success);
      CHECK(q.assessment.objective <= r.assessment.objective * (1.0 + 1e-9));
      // The continuation was judged beside the baselines and the search.
      REQUIRE(q.judged.back().source == LabelSource::continuation);
      CHECK(q.judged.back().assessment.objective == Approx(r.assessment.objective).epsilon(1e-9));
      if (q.label_source == LabelSource::continuation) CHECK(q.genes_offset_s == t0);
    }
  }
}

// From 0.2, 0.3 and 0.4 s into this swerve, with seeds 1, 2 and 3, 8 of the 9
// searches succeed; the miss (0.3 s, seed 1) ends not settled by a violation
// of 0.05 after every restart. A search from mid-manoeuvre is not sure to find
// a way on, which is why DAgger's labels also judge carrying on as planned
// (Continuation, the test above).
TEST_CASE("from state: a search alone finds a way on from early in a swerve", "[from-state]") {
  const CaseSpec c = at_multiple(static_case(90, 1), 1.6);
  SolveSettings s;
  const SolveResult r = solve(c, s);
  const CaseSpec from = case_at(c, s, r.manoeuvre, r.horizon_s, 0.2);
  REQUIRE(std::fabs(from.start->vehicle.applied.steer_rad) > 1e-3);
  s.horizon_s = r.horizon_s - 0.2;
  const SolveResult q = solve(from, s);
  CHECK(q.assessment.outcome == Outcome::success);
  CHECK(q.label_source != LabelSource::continuation);
  // What to command now is the search's choice (the s0 and b0 genes).
  const EncodingSettings e = encoding_for(from, s, q.horizon_s);
  const GeneLayout g = gene_layout(e);
  REQUIRE(q.best_genes.size() == g.count);
  CHECK(q.manoeuvre.steer_rad(1e-9) == Approx((2 * q.best_genes[g.s0] - 1) * e.steer_max_rad));
  if (q.manoeuvre.brake_start_s() > 1e-9)
    CHECK(q.manoeuvre.brake_n(1e-9) == Approx(q.best_genes[g.b0] * e.brake_max_n).margin(1e-6));
  // Deterministic: the same state gives the same result.
  const SolveResult q2 = solve(from, s);
  CHECK(q2.best_genes == q.best_genes);
  CHECK(q2.assessment.objective == q.assessment.objective);
}

TEST_CASE("from state: the encoding holds the start genes' steer and brake, then takes over smoothly", "[from-state]") {
  EncodingSettings e;
  e.start_genes = true;
  e.steer_points = 4;
  e.horizon_s = 4.0;
  e.collision_time_s = 1.0;
  e.steer_max_rad = 0.1;
  e.brake_max_n = 8000.0;
  e.initial_steer_rad = 0.04;
  e.initial_brake_n = 3000.0;
  std::vector<double> genes = {0.1, 0.8, 0.5, 0.5, 0.5, 0.5, 0.2, 0.3, 0.6, 1.0, 0.0, 0.0};
  REQUIRE(gene_count(e) == genes.size());
  hold_start_genes(genes, e);  // s0 and b0 from what the wheels hold
  CHECK(genes[10] == Approx(0.7));
  CHECK(genes[11] == Approx(0.375));
  for (const SteerBalance b : {SteerBalance::none, SteerBalance::lane}) {
    e.steer_balance = b;
    const Manoeuvre m = decode(genes, e);
    INFO(to_string(b));
    // Held until the window opens (st1 T = 0.4 s), then continuous.
    CHECK(m.steer_rad(0.2) == Approx(0.04).epsilon(1e-12));
    CHECK(m.steer_rad(0.4 + 1e-9) == Approx(0.04).margin(1e-6));
    CHECK(m.steer_rad(3.2 - 1e-9) == Approx(0.0).margin(1e-6));
    // Brake held until bt1 T = 0.8 s, then ramps to the peak at 1.2 s.
    CHECK(m.brake_n(0.5) == 3000.0);
    CHECK(m.brake_n(1.0) == Approx(3000.0 + 0.5 * (8000.0 - 3000.0)));
    CHECK(m.brake_n(1.5) == 8000.0);
    // The analytic rate matches the curve's difference quotient.
    for (const double t : {0.7, 1.3, 2.5}) {
      const double h = 1e-6;
      CHECK(m.steer_rate_radps(t) == Approx((m.steer_rad(t + h) - m.steer_rad(t - h)) / (2 * h)).epsilon(1e-5));
    }
    if (b == SteerBalance::none) continue;
    // The balance counts the blend of the initial steer: the window's steer integrates to 0.
    double integral = 0.0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) integral += m.steer_rad(0.4 + (k + 0.5) * 2.8 / n) * 2.8 / n;
    CHECK(integral == Approx(0.0).margin(1e-8));
  }
  // Without start genes, the encoding is the one of a car that starts straight.
  e.start_genes = false;
  genes.resize(10);
  CHECK(decode(genes, e).steer_rad(0.2) == 0.0);
  CHECK(decode(genes, e).brake_n(0.5) == 0.0);
}

TEST_CASE("from state: bad start states are refused by name", "[from-state]") {
  CaseSpec c = static_case(90, 30);
  c.start = StartState{};
  c.start->vehicle.state.vx_mps = 20.0;
  c.obstacle.gap_m = -2.0;  // alongside the obstacle: fine mid-manoeuvre
  CHECK_NOTHROW(validate(c));
  auto refused = [&](auto edit, const std::string& key) {
    CaseSpec bad = c;
    edit(*bad.start);
    CHECK_THROWS_WITH(validate(bad), Catch::Contains("start." + key));
  };
  refused([](StartState& s) { s.vehicle.state.vx_mps = 0.0; }, "vx_mps");
  refused([](StartState& s) { s.vehicle.state.psi_rad = 2.0; }, "psi_rad");
  refused([](StartState& s) { s.vehicle.applied.brake_n = -1.0; }, "brake_n");
  refused([](StartState& s) { s.vehicle.state.y_m = std::nan(""); }, "y_m");
  refused([](StartState& s) { s.accrued.elapsed_s = -1.0; }, "elapsed_s");
  refused([](StartState& s) { s.accrued.time_other_lane_s = 1.0; }, "time_other_lane_s");
  CaseSpec from_rest = static_case(90, -2.0);
  CHECK_THROWS_WITH(validate(from_rest), Catch::Contains("gap_m"));
  // Two starts that differ only in the state get different seeds.
  CaseSpec other = c;
  other.start->vehicle.state.y_m = 0.1;
  CHECK(case_seed(1, other) != case_seed(1, c));
}

TEST_CASE("from state: a state file reads back to the same case, and the command line's --from-state runs it",
          "[from-state]") {
  const CaseSpec c = at_multiple(static_case(90, 1), 1.6);
  const SolveSettings s;
  const SolveResult r = solve(c, s);
  const CaseSpec from = case_at(c, s, r.manoeuvre, r.horizon_s, 0.6);
  const std::string text = start_case_toml(from);
  const CaseSpec back = parse_start_case(text, "state.toml");
  REQUIRE(back.start);
  CHECK(back.speed_mps == Approx(from.speed_mps).epsilon(1e-15));
  CHECK(back.obstacle.gap_m == from.obstacle.gap_m);
  CHECK(back.obstacle.speed_mps == Approx(from.obstacle.speed_mps).epsilon(1e-15));
  const State &a = back.start->vehicle.state, &b = from.start->vehicle.state;
  CHECK(std::tie(a.x_m, a.y_m, a.psi_rad, a.vx_mps, a.vy_mps, a.r_radps) ==
        std::tie(b.x_m, b.y_m, b.psi_rad, b.vx_mps, b.vy_mps, b.r_radps));
  CHECK(back.start->vehicle.applied.steer_rad == from.start->vehicle.applied.steer_rad);
  CHECK(back.start->vehicle.applied.brake_n == from.start->vehicle.applied.brake_n);
  const AccruedMetrics &p = back.start->accrued, &q = from.start->accrued;
  CHECK(std::tie(p.elapsed_s, p.min_clearance_m, p.max_overlap_area_m2, p.max_road_excess_m, p.peak_ay_mps2,
                 p.peak_beta_rad, p.time_other_lane_s) ==
        std::tie(q.elapsed_s, q.min_clearance_m, q.max_overlap_area_m2, q.max_road_excess_m, q.peak_ay_mps2,
                 q.peak_beta_rad, q.time_other_lane_s));

  const auto dir = std::filesystem::temp_directory_path() / "swerve_from_state";
  std::filesystem::create_directories(dir);
  const auto state = dir / "state.toml", out = dir / "case.h5", log = dir / "log.txt";
  std::filesystem::remove(out);
  std::ofstream(state) << text;
  REQUIRE(test::run_swerve({"solve", "--from-state", state.string(), "-o", out.string()}, log) == 0);
  const h5::File f = h5::File::open_read(out);
  const h5::Group g = f.root().open_group("cases/" + case_group_name(0));
  CHECK(g.attr<std::int64_t>("from_state") == 1);
  CHECK(g.attr<double>("accrued_elapsed_s") == from.start->accrued.elapsed_s);
  CHECK(g.attr<double>("start_steer_rad") == from.start->vehicle.applied.steer_rad);
  // The command line solves the case the file describes: the same result as the library's solve of it.
  const SolveResult again = solve(back, s);
  CHECK(g.attr<std::string>("outcome") == std::string(to_string(again.assessment.outcome)));
  CHECK(g.attr<double>("objective") == again.assessment.objective);
}
