// The manoeuvre optimiser end to end: objective, flags, determinism, and
// outcomes that respect the physical limits.
#include <catch2/catch.hpp>

#include <tbb/global_control.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "case_fixture.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/error.hpp"

using namespace swerve;

namespace {
RunMetrics clean_run() {
  RunMetrics m;
  m.duration_s = 8.0;
  m.min_clearance_m = 0.8;
  m.max_road_excess_m = -0.3;
  m.peak_ay_mps2 = 4.905;
  m.time_other_lane_s = 2.0;
  m.final_y_m = 0.35;
  return m;
}

using test::static_case;

SolveSettings small_budget() {
  SolveSettings s;
  s.de.population = 24;
  s.de.generations = 40;
  return s;
}

int run_cli(const std::string& args, std::string* err = nullptr) {
  const std::string errfile = (std::filesystem::temp_directory_path() / "swerve_solve_err.txt").string();
  const int rc = std::system((std::string(SWERVE_BINARY) + " " + args + " >/dev/null 2>" + errfile).c_str());
  if (err) {
    std::ifstream in(errfile);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  return WEXITSTATUS(rc);
}
}  // namespace

TEST_CASE("objective terms and the success conditions", "[solve]") {
  const ObjectiveSettings s;
  const Assessment a = assess(clean_run(), s, 9.81, 3.5);
  CHECK(a.outcome == Outcome::success);
  CHECK(a.violation == 0.0);
  CHECK(a.f_time == Approx(0.25));
  CHECK(a.f_lateral == Approx(0.5));
  CHECK(a.f_position == Approx(0.1));
  CHECK(a.objective == Approx(0.2 * 0.25 + 0.2 * 0.5 + 0.6 * 0.1));
  CHECK(feasible(a.evaluation));

  RunMetrics graze = clean_run();
  graze.min_clearance_m = 0.1;  // inside the 0.2 m margin: not a success
  const Assessment g = assess(graze, s, 9.81, 3.5);
  CHECK(g.outcome == Outcome::collision);
  CHECK(g.violation == Approx(10.0 * 0.1));
  CHECK_FALSE(feasible(g.evaluation));
  // Any success ranks above any failure, whatever their weighted sums.
  RunMetrics slow = clean_run();
  slow.peak_ay_mps2 = 9.81;
  slow.time_other_lane_s = 8.0;
  CHECK(better(assess(slow, s, 9.81, 3.5).evaluation, g.evaluation));
  // Among failures, the smaller violation wins.
  RunMetrics off = clean_run();
  off.max_road_excess_m = 0.05;
  CHECK(assess(off, s, 9.81, 3.5).outcome == Outcome::off_road);
  CHECK(better(assess(off, s, 9.81, 3.5).evaluation, g.evaluation));
  // Leaving the road weighs as much as a collision: a swerve to the wrong side,
  // clear of the obstacle but 1.5 m off the road, ranks below a graze.
  RunMetrics wrong_side = clean_run();
  wrong_side.max_road_excess_m = 1.5;
  CHECK(assess(wrong_side, s, 9.81, 3.5).violation == Approx(10.0 * 1.5));
  CHECK(better(g.evaluation, assess(wrong_side, s, 9.81, 3.5).evaluation));
  RunMetrics drift = clean_run();
  drift.final_psi_rad = 0.05;
  CHECK(assess(drift, s, 9.81, 3.5).outcome == Outcome::not_settled);
  RunMetrics short_run = clean_run();
  short_run.unresolved_m = 3.0;
  CHECK(assess(short_run, s, 9.81, 3.5).outcome == Outcome::unresolved);
}

TEST_CASE("the thesis's flags and multiplicative penalties", "[solve]") {
  ObjectiveSettings s;
  s.kind = ObjectiveKind::thesis;
  struct Row {
    double clearance, overlap, road, lateral_speed;
    int flag;
    double penalty;
    bool dead;
  };
  const Row rows[] = {
      {0.8, 0.0, -0.3, 0.0, 0, 1.0, false},    // clean
      {-0.1, 0.2, -0.3, 0.0, 1, 5.0, false},   // touches, small area
      {0.8, 0.0, 0.2, 0.0, 1, 5.0, false},     // a little off the road
      {0.8, 0.0, -0.3, 0.5, 2, 10.0, false},   // still moving sideways at the end
      {-0.1, 0.2, -0.3, 0.5, 3, 20.0, false},  // both
      {-1.0, 2.5, -0.3, 0.0, 4, 1.0, true},    // large overlap: death
      {0.8, 0.0, 1.2, 0.0, 4, 1.0, true},      // far off the road: death
  };
  for (const Row& r : rows) {
    RunMetrics m = clean_run();
    m.min_clearance_m = r.clearance;
    m.max_overlap_area_m2 = r.overlap;
    m.max_road_excess_m = r.road;
    m.final_lateral_speed_mps = r.lateral_speed;
    const Assessment a = assess(m, s, 9.81, 3.5);
    INFO("expected flag " << r.flag);
    CHECK(a.thesis_flag == r.flag);
    CHECK(a.evaluation.dead == r.dead);
    if (!r.dead) CHECK(a.evaluation.objective == Approx(a.objective * r.penalty));
    CHECK(a.evaluation.violation == 0.0);
  }
}

TEST_CASE("horizon, collision time and seeds come from the case alone", "[solve]") {
  const CaseSpec c = static_case(80, 40);
  CHECK(predicted_collision_time_s(c) == Approx(40.0 / (80.0 / 3.6)));
  CaseSpec moving = c;
  moving.obstacle.speed_mps = 20.0 / 3.6;
  CHECK(predicted_collision_time_s(moving) == Approx(40.0 / (60.0 / 3.6)));
  CHECK(estimate_horizon_s(c, {}) > predicted_collision_time_s(c) + 2.0);
  CHECK(estimate_horizon_s(static_case(80, 40, Surface::ice), {}) > estimate_horizon_s(c, {}));
  CHECK(case_seed(1, c) == case_seed(1, c));
  CHECK(case_seed(1, c) != case_seed(2, c));
  CHECK(case_seed(1, c) != case_seed(1, moving));
}

TEST_CASE("a lane-balanced steer brings the single-track car back straight and in lane", "[solve][encoding]") {
  // encoding.hpp's argument for SteerBalance: in the linear range of the tyres
  // at constant speed, zero ∫δ dt ends the car straight, and zero ∫ t δ dt too
  // ends it where it started. Checked on the real model, not the argument.
  const CaseSpec c = static_case(80, 400);  // the obstacle is beyond the horizon
  SolveSettings s;
  s.steer_points = 5;
  const double horizon_s = 12.0;
  for (SteerBalance balance : {SteerBalance::none, SteerBalance::lane}) {
    s.steer_balance = balance;
    const EncodingSettings e = encoding_for(c, s, horizon_s);
    const GeneLayout L = gene_layout(e);
    std::vector<double> g(L.count, 0.0);
    g[L.st1] = 0.05;
    g[L.st2] = 0.6;
    const double knots[] = {0.56, 0.475, 0.455, 0.525, 0.51};  // +-0.1 x the steer range: about 0.35 g
    for (std::size_t k = 0; k < 5; ++k) g[L.sp_begin + k] = knots[k];
    const ReferenceRun run = run_reference(c, s, decode(g, e), horizon_s);
    INFO(to_string(balance) << ": final y " << run.metrics.final_y_m << " m, heading "
                            << run.metrics.final_psi_rad * 180 / 3.14159 << " deg, peak a_y "
                            << run.metrics.peak_ay_mps2);
    CHECK(run.metrics.peak_ay_mps2 > 1.0);
    CHECK(run.metrics.peak_ay_mps2 < 4.0);
    const double heading_deg = std::abs(run.metrics.final_psi_rad) * 180.0 / 3.14159265358979;
    const double offset_m = std::abs(run.metrics.final_y_m);
    if (balance == SteerBalance::none) {
      CHECK(heading_deg > 2.0);
    } else {
      CHECK(heading_deg < 0.05);
      CHECK(std::abs(run.metrics.final_lateral_speed_mps) < 0.02);
    }
    if (balance == SteerBalance::lane)
      CHECK(offset_m < 0.05);
    else
      CHECK(offset_m > 1.0);
  }
}

TEST_CASE("a case braking alone cannot solve is solved by a swerve", "[solve]") {
  // 28 m at 90 km/h on dry: short of the 32 m braking needs, so full braking
  // collides and only a steer gets past (braking suffices is test_labels.cpp's).
  const CaseSpec c = static_case(90, 28);
  REQUIRE(c.obstacle.gap_m < case_limits(c, {}, ObjectiveSettings{}.clearance_margin_m).braking_gap_m);
  const SolveResult r = solve(c, small_budget());
  CHECK(r.assessment.outcome == Outcome::success);
  CHECK(r.assessment.thesis_flag == 0);
  CHECK(r.metrics.min_clearance_m >= 0.2);
  CHECK(r.label_source != LabelSource::full_brake);
  double max_abs_y = 0.0;
  for (const Sample& p : r.trajectory.samples) max_abs_y = std::max(max_abs_y, std::abs(p.y_m));
  CHECK(max_abs_y > 1.5);                       // beside the obstacle, not behind it
  CHECK(std::abs(r.metrics.final_y_m) <= 0.5);  // and back in lane
  REQUIRE(r.search.history.size() == r.search.generations + 1);
}

TEST_CASE("an obstacle left of the lane centre is passed on the left, where the car fits", "[solve]") {
  // The right of it is the shorter way round but leaves the road; the search
  // once started there (its seeds steered away from the offset) and failed.
  // 28 m is short of the 32 m that braking alone needs at 90 km/h on dry.
  CaseSpec c = static_case(90, 28);
  c.obstacle.lateral_offset_m = 0.6;
  REQUIRE(c.obstacle.gap_m < case_limits(c, {}, ObjectiveSettings{}.clearance_margin_m).braking_gap_m);
  const SolveResult r = solve(c, small_budget());
  CHECK(r.assessment.outcome == Outcome::success);
  CHECK(r.metrics.final_y_m > -0.5);
  double max_y = 0.0;
  for (const Sample& p : r.trajectory.samples) max_y = std::max(max_y, p.y_m);
  CHECK(max_y > 2.0);  // out to the left, past the obstacle
}

TEST_CASE("below the combined physical limit nothing is ever a success", "[solve]") {
  for (Surface s : {Surface::dry, Surface::wet, Surface::snow}) {
    for (double kmh : {60.0, 100.0}) {
      CaseSpec c = static_case(kmh, 1.0, s);
      const Limits L = case_limits(c, {}, ObjectiveSettings{}.clearance_margin_m);
      c.obstacle.gap_m = 0.9 * L.combined_gap_m;
      const SolveResult r = solve(c, small_budget());
      INFO(to_string(s) << " " << kmh << " km/h, gap " << c.obstacle.gap_m);
      CHECK(r.assessment.outcome != Outcome::success);
    }
  }
}

TEST_CASE("a case gives identical results serially, in parallel and with one thread", "[solve]") {
  CaseSpec c = static_case(90, 22, Surface::wet);
  SolveSettings s = small_budget();
  s.parallel = true;
  const SolveResult a = solve(c, s);
  s.parallel = false;
  const SolveResult b = solve(c, s);
  SolveResult d;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    s.parallel = true;
    d = solve(c, s);
  }
  REQUIRE(a.best_genes == b.best_genes);
  REQUIRE(a.best_genes == d.best_genes);
  REQUIRE(a.search.evaluations == b.search.evaluations);
  REQUIRE(a.trajectory.samples.size() == b.trajectory.samples.size());
  for (std::size_t k = 0; k < a.trajectory.samples.size(); ++k)
    REQUIRE(a.trajectory.samples[k].y_m == b.trajectory.samples[k].y_m);
  for (std::size_t g = 0; g < a.search.history.size(); ++g)
    REQUIRE(a.search.history[g].best_objective == d.search.history[g].best_objective);
}

TEST_CASE("swerve solve: bad input is one line, exit 2, no file", "[solve][cli]") {
  const auto out = std::filesystem::temp_directory_path() / "swerve_bad_solve.h5";
  std::filesystem::remove(out);
  const std::string o = " -o " + out.string();
  struct Bad {
    std::string args, message;
  };
  const Bad bad[] = {
      {"--speed-kmh 80 --gap-m 0", "--gap-m: must be in (0, 10000] m (got 0)"},
      {"--speed-kmh 80 --gap-m -5", "--gap-m: must be in (0, 10000] m"},
      {"--speed-kmh 0.5 --gap-m 20", "--speed-kmh: must be between 1 and 250 km/h (got 0.5)"},
      {"--speed-kmh 300 --gap-m 20", "--speed-kmh: must be between 1 and 250 km/h (got 300)"},
      {"--speed-kmh 50 --gap-m 20 --obstacle-speed-kmh 60", "the gap never closes"},
      {"--speed-kmh 50 --gap-m 20 --surface gravel", "--surface: unknown surface 'gravel'"},
      {"--speed-kmh 50 --gap-m 20 --model bicycle", "--model: unknown model 'bicycle'"},
      {"--speed-kmh 50 --gap-m 20 --objective fast", "--objective: unknown objective 'fast'"},
  };
  for (const Bad& b : bad) {
    std::string err;
    INFO(b.args);
    CHECK(run_cli("solve " + b.args + o, &err) == 2);
    CHECK_THAT(err, Catch::Matchers::Contains(b.message));
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("solve: the search step is the model's unless set; the polish step is checked", "[solve]") {
  SolveSettings s;
  CHECK(resolved_search_step_s(s) == 0.008);  // single-track: inside the margins at 8 ms
  s.model = Model::double_track;
  CHECK(resolved_search_step_s(s) == 0.004);  // 34 mm at 8 ms: not
  s.model = Model::point;
  CHECK(resolved_search_step_s(s) == 0.004);
  s.search_step_s = 0.002;
  CHECK(resolved_search_step_s(s) == 0.002);
  s.polish.step_s = 0.5;
  CHECK_THROWS_WITH(validate(s), Catch::Contains("polish_step_s: must be between 0.0001 and 0.01 s (got 0.5)"));
}
