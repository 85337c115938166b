// swerve replay: a small fitted controller in closed loop, the references, the
// replay file read back and its metrics recomputed from the stored
// trajectories, determinism across thread counts, the optimiser cache, bad input.
#include <fmt/format.h>
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/wang_mendel.hpp"
#include "generator/geometry/contact.hpp"
#include "generator/replay/replay_file.hpp"
#include "generator/replay/replay_report.hpp"
#include "generator/sweep/digest.hpp"
#include "grid_fixture.hpp"
#include "tests/test_sweep_fixture.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;
using swerve::test::ScratchDir;
using swerve::test::write_text;

namespace {

// A controller fitted by Wang-Mendel to a hand-written lane-change law (steer
// towards the other lane while the obstacle is ahead, back once it is passed,
// damped by the lateral speed; brake while far off the target): small (3
// inputs, 60 rules) but a real fit through the real engine.
fz::Engine fitted_controller() {
  std::vector<double> in, out;
  for (double gap = -40.0; gap <= 120.0; gap += 4.0)
    for (double y = -1.0; y <= 5.0; y += 0.25)
      for (double vy = -3.0; vy <= 3.0; vy += 0.5) {
        const double target = gap > -8.0 ? 3.5 : 0.0;
        const double steer = std::clamp(0.02 * (target - y) - 0.03 * vy, -0.06, 0.06);
        in.insert(in.end(), {gap, y, vy});
        out.insert(out.end(), {steer, gap > 0.0 && gap < 15.0 && y < 1.0 ? 6000.0 : 0.0});
      }
  return fz::wang_mendel(
      {{"gap_m", -40.0, 120.0, 5}, {"lateral_offset_m", -1.0, 5.0, 4}, {"lateral_speed_mps", -3.0, 3.0, 3}},
      {{"steer_rad", -0.06, 0.06, 5, 0.0}, {"brake_n", 0.0, 6000.0, 2, 0.0}}, in, out);
}

// Four scenarios (static, moving and offset obstacles, dry and wet), every
// integration step stored so the file's trajectories carry all the metrics
// saw, and a tiny optimiser budget.
std::string test_grid() { return swerve::test::slurp(swerve::test::fixture_grid_path("replay-test")); }

struct Replayed {
  ReplayRun run;
  std::filesystem::path file;
};

Replayed replay(const ScratchDir& dir, const std::string& name, int threads, const std::filesystem::path& cache = {}) {
  static const fz::Engine engine = fitted_controller();
  const Grid grid = parse_grid(test_grid(), "test.toml");
  ReplayOptions o;
  o.threads = threads;
  o.cache_dir = cache;
  Replayed r{run_replay(grid, fz::fuzzy_controller_factory(engine, fz::bind_features(engine, "fitted")), o),
             dir / name};
  ReplayHeader h;
  h.rulebase_file = "fitted.fll";
  h.rulebase_fll = fz::to_fll(engine);
  h.feature_names.assign(fz::feature_names.begin(), fz::feature_names.end());
  h.scenarios_toml = grid.text;
  h.grid_name = grid.name;
  h.settings = grid.settings;
  h.loop = o.loop;
  h.created_utc = swerve::test::fixed_time;
  write_replay_file(r.file, h, r.run);
  return r;
}

// The file's bytes with every /timing column's raw data zeroed.
std::string bytes_without_timing(const std::filesystem::path& p) {
  std::string bytes = swerve::test::slurp(p);
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  for (const char* name : {"timing/case_index", "timing/fuzzy_cpu_s", "timing/brake_cpu_s", "timing/optimiser_wall_s",
                           "timing/optimiser_cached"}) {
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    const haddr_t offset = H5Dget_offset(d);
    const hsize_t size = H5Dget_storage_size(d);
    H5Dclose(d);
    REQUIRE(offset != HADDR_UNDEF);
    bytes.replace(offset, size, size, '\0');
  }
  H5Fclose(f);
  return bytes;
}

struct Cli {
  int exit_code;
  std::string err;
};

Cli swerve_cli(const std::string& args, const ScratchDir& dir) {
  const std::string err = (dir / "stderr.txt").string();
  const int status = std::system(fmt::format("'{}' {} >/dev/null 2>'{}'", SWERVE_BINARY, args, err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, swerve::test::slurp(err)};
}

}  // namespace

TEST_CASE("replay: stored metrics equal a recomputation from the stored trajectories", "[replay]") {
  const ScratchDir dir("replay_metrics");
  const Replayed r = replay(dir, "replay.h5", 2);
  const h5::File f = h5::File::open_read(r.file);
  CHECK(f.root().attr<std::string>("schema") == "swerve-replay");
  const h5::Table s = h5::read_table(f.root(), "summary");
  REQUIRE(s.rows() == 4);
  const ObjectiveSettings margins;
  const Road road;
  const double dt = 0.001, divider = lane_divider_y_m(road);
  std::size_t checked = 0, fuzzy_steered = 0;
  for (std::size_t i = 0; i < s.rows(); ++i) {
    const std::string g = "cases/" + case_group_name(i);
    for (const char* d : driver_names) {
      INFO("case " << i << " driver " << d);
      const std::string tr = g + "/" + d + "/trajectory/";
      auto col = [&](const char* name) { return h5::read_column<double>(f.root(), tr + name); };
      const auto t = col("t_s"), y = col("y_m"), ay = col("ay_mps2"), beta = col("beta_rad"), clr = col("clearance_m"),
                 road_x = col("road_excess_m"), psi = col("psi_rad"), vx = col("vx_mps"), vy = col("vy_mps");
      REQUIRE(t.size() > 100);
      CHECK(t[1] - t[0] == Approx(dt));
      // The metrics see the state at the start of every step: all samples but the last.
      const std::size_t n = t.size() - 1;
      double min_clr = 1e9, peak_ay = 0, peak_beta = 0, excess = -1e9, other = 0;
      for (std::size_t k = 0; k < n; ++k) {
        min_clr = std::min(min_clr, clr[k]);
        peak_ay = std::max(peak_ay, std::fabs(ay[k]));
        peak_beta = std::max(peak_beta, std::fabs(beta[k]));
        excess = std::max(excess, road_x[k]);
        if (y[k] > divider) other += dt;
      }
      const std::string p = std::string(d) + "_";
      // Exact within kExactClearanceWithin_m; beyond it the metrics keep a lower bound.
      if (min_clr < kExactClearanceWithin_m)
        CHECK(s.get<double>(p + "min_clearance_m")[i] == Approx(min_clr).margin(1e-9));
      else
        CHECK(s.get<double>(p + "min_clearance_m")[i] <= min_clr);
      CHECK(s.get<double>(p + "peak_ay_mps2")[i] == Approx(peak_ay).margin(1e-9));
      CHECK(s.get<double>(p + "peak_beta_rad")[i] == Approx(peak_beta).margin(1e-12));
      CHECK(s.get<double>(p + "max_road_excess_m")[i] == Approx(excess).margin(1e-12));
      const bool stopped = vx.back() == 0.0;
      if (!stopped) CHECK(s.get<double>(p + "time_other_lane_s")[i] == Approx(other).margin(1e-6));
      CHECK(s.get<double>(p + "final_offset_m")[i] == y.back());
      // docs/method.md §10 success, recomputed: clear by the margin, on the road, settled in the lane.
      const double dy_dt = vx.back() * std::sin(psi.back()) + vy.back() * std::cos(psi.back());
      const bool settled = std::fabs(y.back()) <= margins.settle_offset_m &&
                           std::fabs(dy_dt) <= margins.settle_lateral_speed_mps &&
                           std::fabs(psi.back()) <= margins.settle_heading_rad;
      const bool success = min_clr >= margins.clearance_margin_m && excess <= 0.0 && settled;
      const bool stored = s.get<std::uint8_t>(p + "success")[i] == 1;
      if (stored) CHECK(success);  // success also needs the car resolved (stopped or past): stricter
      if (!success) CHECK_FALSE(stored);
      if (min_clr < margins.clearance_margin_m) CHECK(s.get<std::string>(p + "outcome")[i] == "collision");
      ++checked;
    }
    const auto steer = h5::read_column<double>(f.root(), g + "/fuzzy/controls/steer_cmd_rad");
    const auto ctl_t = h5::read_column<double>(f.root(), g + "/fuzzy/controls/t_s");
    REQUIRE(ctl_t.size() > 10);
    CHECK(ctl_t[1] - ctl_t[0] == Approx(0.01));  // 100 Hz
    if (*std::max_element(steer.begin(), steer.end()) > 0.01) ++fuzzy_steered;
  }
  CHECK(checked == 12);
  CHECK(fuzzy_steered >= 3);  // the fitted controller does swerve
}

TEST_CASE("replay: brake-only stops in the closed-form braking distance", "[replay]") {
  const VehicleConfig cfg;
  const VehicleParams& v = cfg.vehicle;
  const double k = 0.5 * v.air_density_kgpm3 * v.frontal_area_m2 * v.drag_coefficient;
  SolveSettings s;
  for (Surface surf : {Surface::dry, Surface::wet, Surface::snow}) {
    for (double kmh : {40.0, 90.0}) {
      CaseSpec c;
      c.speed_mps = kmh / 3.6;
      c.surface = surf;
      const double D = cfg.surfaces.tyre(surf, cfg.switches).D;
      const double expected =
          v.mass_kg / (2.0 * k) * std::log1p(k * c.speed_mps * c.speed_mps / (v.mass_kg * D * v.gravity_mps2));
      c.obstacle.gap_m = expected + 5.0;  // just beyond: brake-only must stop short and succeed
      const DriverRun r = run_brake_only(c, s, estimate_horizon_s(c, s.vehicle));
      INFO(to_string(surf) << " " << kmh << " km/h");
      REQUIRE(r.trajectory.stopped);
      CHECK(r.metrics.final_x_m == Approx(expected).epsilon(0.02));
      CHECK(r.metrics.peak_ay_mps2 < 1e-9);
      CHECK(r.assessment.outcome == Outcome::success);
      c.obstacle.gap_m = 0.8 * expected;  // too short: it hits
      CHECK(run_brake_only(c, s, estimate_horizon_s(c, s.vehicle)).assessment.outcome == Outcome::collision);
    }
  }
}

TEST_CASE("replay: 1 and 2 threads give the same bytes but for /timing; the cache is reused", "[replay]") {
  const ScratchDir dir("replay_threads");
  const auto cache = dir / "cache";
  const Replayed one = replay(dir, "one.h5", 1, cache);
  for (const ScenarioResult& r : one.run.scenarios) CHECK_FALSE(r.timing.optimiser_cached);
  const Replayed two = replay(dir, "two.h5", 2, cache);
  for (const ScenarioResult& r : two.run.scenarios) CHECK(r.timing.optimiser_cached);
  CHECK(bytes_without_timing(one.file) == bytes_without_timing(two.file));
  CHECK(content_digest(one.file) == content_digest(two.file));
  const Replayed uncached = replay(dir, "uncached.h5", 2);
  CHECK(bytes_without_timing(one.file) == bytes_without_timing(uncached.file));

  // A damaged entry is solved again and replaced, with the same result.
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(cache)) {
    ++entries;
    if (entries == 1) write_text(e.path(), "not an HDF5 file");
  }
  CHECK(entries == 4);
  const Replayed again = replay(dir, "again.h5", 2, cache);
  std::size_t cached = 0;
  for (const ScenarioResult& r : again.run.scenarios) cached += r.timing.optimiser_cached;
  CHECK(cached == 3);
  CHECK(bytes_without_timing(one.file) == bytes_without_timing(again.file));
  // The figures: counts agree with the table.
  const ReplayFigures fig = replay_figures(one.run);
  CHECK(fig.overall[0].scenarios == 4);
  std::size_t fuzzy_ok = 0;
  for (const ScenarioResult& r : one.run.scenarios) fuzzy_ok += r.controller.assessment.outcome == Outcome::success;
  CHECK(fig.overall[0].fuzzy == fuzzy_ok);
}

TEST_CASE("replay figures: the peak a_y ratio where brake-only fails, fuzzy a_y where it succeeds", "[replay]") {
  // fuzzy, optimiser peak |a_y|; brake-only and fuzzy succeed?
  const struct {
    double fuzzy_ay, optimiser_ay;
    bool brake_ok, fuzzy_ok;
  } rows[] = {{0.01, 2.0, true, true}, {0.01, 2.0, true, true}, {0.0, 0.0, true, true},
              {4.4, 4.0, false, true}, {3.3, 3.0, false, true}, {9.0, 3.0, false, false}};
  ReplayRun run;
  for (const auto& row : rows) {
    ScenarioResult r;
    r.spec.speed_mps = 25.0;
    r.controller.metrics.peak_ay_mps2 = row.fuzzy_ay;
    r.controller.assessment.outcome = row.fuzzy_ok ? Outcome::success : Outcome::off_road;
    r.optimiser.run.metrics.peak_ay_mps2 = row.optimiser_ay;
    r.optimiser.run.assessment.outcome = Outcome::success;
    r.brake.assessment.outcome = row.brake_ok ? Outcome::success : Outcome::collision;
    run.scenarios.push_back(r);
  }
  const ReplayFigures f = replay_figures(run);
  CHECK(f.fuzzy_among_optimiser == 5);
  CHECK(f.both_success == 5);
  CHECK(f.both_success_swerve == 2);
  CHECK(f.both_success_brake == 3);
  CHECK(f.median_peak_ay_fuzzy_brake_mps2 == Approx(0.01));
  CHECK(f.median_peak_ay_ratio_swerve == Approx(1.1));
  const auto j = replay_figures_json(f, "x.h5")["peak_ay"];
  CHECK(j["median_ratio_where_brake_fails"].get<double>() == Approx(1.1));
  CHECK(j["median_fuzzy_mps2_where_brake_succeeds"].get<double>() == Approx(0.01));
  CHECK(!j.contains("median_ratio_fuzzy_over_optimiser"));
}

TEST_CASE("replay: bad rulebase, bad scenarios and wrong-kind files are one line, exit 2, no output", "[replay][cli]") {
  const ScratchDir dir("replay_bad");
  const std::string grid = write_text(dir / "grid.toml", test_grid()).string();
  const std::string out = (dir / "out.h5").string();
  fz::Engine good = fitted_controller();
  const std::string good_fll = fz::to_fll(good);
  std::string renamed = good_fll;
  renamed.replace(renamed.find("InputVariable: gap_m"), 20, "InputVariable: gap_x");
  for (std::size_t at; (at = renamed.find("gap_m is")) != std::string::npos;) renamed.replace(at, 8, "gap_x is");
  write_text(dir / "wrong_input.fll", renamed);
  write_text(dir / "grid_error.toml", "name = \"x\"\n[cases]\nspeed_kmh = 300\ngap_m = 20\n");
  write_text(dir / "good.fll", good_fll);
  // an HDF5 file in place of the rulebase
  {
    h5::File f = h5::File::create(dir / "data.h5");
    f.root().set_attr("schema", "swerve-dataset");
    f.close();
  }
  const struct {
    std::string args, expect;
  } cases[] = {
      {fmt::format("replay '{}' '{}' -o '{}'", (dir / "wrong_input.fll").string(), grid, out), "gap_x"},
      {fmt::format("replay '{}' '{}' -o '{}'", (dir / "good.fll").string(), (dir / "grid_error.toml").string(), out),
       "speed_kmh"},
      {fmt::format("replay '{}' '{}' -o '{}'", (dir / "data.h5").string(), grid, out), "HDF5"},
      {fmt::format("replay '{}' '{}' -o '{}' --control-rate-hz 300", (dir / "good.fll").string(), grid, out),
       "control-rate-hz"},
      {fmt::format("replay '{}' '{}' -o '{}'", (dir / "missing.fll").string(), grid, out), "missing.fll"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const Cli r = swerve_cli(c.args, dir);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find("swerve: error:") == 0);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK_FALSE(std::filesystem::exists(dir / "out.optimiser-cache"));
  }
}
