// Closed-loop replay speed: the fuzzy controller driving every scenario of
// grids/heldout.toml at the default 100 Hz control rate and 1 ms step (the
// brake-only and optimiser references are not timed). Counter: closed-loop
// scenarios per CPU second of one thread (issue 6's target: >= 100).
//
//   SWERVE_RULES=out/rules.fll build/bench/bench_replay --benchmark_repetitions=3
//
// Without SWERVE_RULES it drives examples/replay/hand_lane_change.fll.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/io/fll.hpp"
#include "generator/replay/closed_loop.hpp"
#include "generator/sweep/grid.hpp"

using namespace swerve;

namespace {

const std::filesystem::path source_dir = std::filesystem::path(__FILE__).parent_path().parent_path();

void BM_ClosedLoopHeldout(benchmark::State& st) {
  const char* env = std::getenv("SWERVE_RULES");
  const std::string rules = env ? env : (source_dir / "examples/replay/hand_lane_change.fll").string();
  const fuzzy::Engine engine = fuzzy::read_fll_file(rules);
  const ControllerFactory make = fuzzy::fuzzy_controller_factory(engine, fuzzy::bind_features(engine, rules));
  const Grid grid = read_grid_file((source_dir / "grids/heldout.toml").string());
  SolveSettings s = grid.settings;
  const ClosedLoopSettings loop;
  std::size_t scenarios = 0, steps = 0;
  for (auto _ : st) {
    for (const CaseSpec& c : grid.cases) {
      const double horizon = case_horizon_s(c, s);
      const auto controller = make();
      const DriverRun r = run_closed_loop(c, s, horizon, *controller, loop);
      benchmark::DoNotOptimize(r.metrics.min_clearance_m);
      ++scenarios;
      steps += static_cast<std::size_t>(horizon / s.step_s);
    }
  }
  st.counters["scenarios_per_s"] = benchmark::Counter(static_cast<double>(scenarios), benchmark::Counter::kIsRate);
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  st.SetLabel(std::filesystem::path(rules).filename().string() + ", " + std::to_string(engine.rule_count()) + " rules");
}

}  // namespace

BENCHMARK(BM_ClosedLoopHeldout)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

BENCHMARK_MAIN();
