#pragma once
// `swerve replay`: every scenario of a grid driven three ways on the same
// model and actuators: by a closed-loop controller, by the optimiser (solve(),
// cached), and by full braking from t = 0. Parallel across scenarios with
// TBB; each scenario's result depends only on the scenario, the settings and
// the controller, so the results are the same whatever the thread count.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "generator/replay/closed_loop.hpp"
#include "generator/replay/optimiser_cache.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/sweep/progress.hpp"

namespace swerve {

struct ReplayOptions {
  int threads = 0;  // 0: every core
  ClosedLoopSettings loop;
  std::filesystem::path cache_dir;  // empty: no optimiser cache
  // Called once with the counters' source when the work starts (for a ProgressPrinter).
  std::function<void(std::function<ProgressCounts()>)> on_start;
  std::function<void()> on_finish;
};

struct ScenarioTiming {  // not reproducible: stored apart
  double fuzzy_cpu_s = 0.0, brake_cpu_s = 0.0, optimiser_wall_s = 0.0;
  bool optimiser_cached = false;
};

struct ScenarioResult {
  std::size_t index = 0;  // in the grid's case list
  CaseSpec spec;
  double horizon_s = 0.0;
  Limits limits;
  DriverRun controller, brake;
  OptimiserReference optimiser;
  ScenarioTiming timing;
};

struct ReplayRun {
  std::vector<ScenarioResult> scenarios;  // in case order
  int threads = 0;
  double wall_s = 0.0, cpu_s = 0.0;
};

ReplayRun run_replay(const Grid& grid, const ControllerFactory& make_controller, const ReplayOptions& options);

}  // namespace swerve
