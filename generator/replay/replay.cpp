#include "generator/replay/replay.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>

#include "generator/util/cpu_time.hpp"
#include "generator/util/error.hpp"

namespace swerve {

ReplayRun run_replay(const Grid& grid, const ControllerFactory& make_controller, const ReplayOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const double cpu0 = process_cpu_s();
  if (opt.threads < 0 || opt.threads > 1024)
    throw InputError(fmt::format("--threads: must be 0-1024 (got {})", opt.threads));
  validate(opt.loop, grid.settings.step_s);
  SolveSettings settings = grid.settings;
  settings.parallel = false;

  ReplayRun out;
  out.threads = opt.threads > 0 ? opt.threads : tbb::info::default_concurrency();
  out.scenarios.resize(grid.cases.size());
  std::atomic<std::size_t> done{0}, successes{0};
  if (opt.on_start)
    opt.on_start([&, total = grid.cases.size()] {
      return ProgressCounts{total, done.load(), 0, successes.load(),
                            std::chrono::duration<double>(clock::now() - t0).count()};
    });
  try {
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(out.threads));
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, grid.cases.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const CaseSpec& c = grid.cases[i];
            const ResolvedCase rc = resolve_case(c, settings);
            ScenarioResult& r = out.scenarios[i];
            r.index = i;
            r.spec = c;
            r.horizon_s = rc.horizon_s;
            r.limits = rc.limits;
            double t = thread_cpu_s();
            {
              const std::unique_ptr<Controller> controller = make_controller();
              r.controller = run_closed_loop(c, settings, r.horizon_s, *controller, opt.loop);
            }
            r.timing.fuzzy_cpu_s = thread_cpu_s() - t;
            t = thread_cpu_s();
            r.brake = run_brake_only(c, settings, r.horizon_s);
            r.timing.brake_cpu_s = thread_cpu_s() - t;
            r.optimiser = optimiser_reference(rc, settings, opt.cache_dir);
            r.timing.optimiser_wall_s = r.optimiser.solve_wall_s;
            r.timing.optimiser_cached = r.optimiser.from_cache;
            if (r.controller.assessment.outcome == Outcome::success) ++successes;
            ++done;
          }
        },
        tbb::simple_partitioner());
  } catch (...) {
    if (opt.on_finish) opt.on_finish();
    throw;
  }
  if (opt.on_finish) opt.on_finish();
  out.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  out.cpu_s = process_cpu_s() - cpu0;
  return out;
}

}  // namespace swerve
