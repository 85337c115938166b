#pragma once
// A grid sweep: every selected case solved (in parallel across cases, each
// case serially with its own seed), committed in batches to OUTPUT.parts/
// (parts.hpp), and merged into OUTPUT when all are in.
//
// A case's result depends only on the case, the settings and the build: not on
// the thread count, the order, the batches, or interruptions and resumes, so an
// interrupted and resumed run yields the same file content as an uninterrupted one.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "generator/sweep/grid.hpp"
#include "generator/sweep/progress.hpp"
#include "generator/sweep/selection.hpp"
#include "generator/sweep/shard.hpp"

namespace swerve {

struct SweepOptions {
  int threads = 0;  // 0: every core
  bool resume = false;
  CaseSelection selection;
  std::optional<Shard> shard;  // only this shard of the selection (shard.hpp)
  // A batch is committed when it holds commit_cases cases or its oldest case
  // finished commit_interval_s ago: the work a kill can lose.
  std::size_t commit_cases = 16;
  double commit_interval_s = 30.0;
  // Polled before each case starts: true stops the sweep after the cases in
  // flight are finished and committed (SIGINT, SIGTERM).
  std::function<bool()> stop_requested;
  // Called once with the counters' source when the work starts (for a ProgressPrinter).
  std::function<void(std::function<ProgressCounts()>)> on_start;
  std::function<void()> on_finish;
  // Called after on_finish when every case is done, before the output is
  // written from the parts, with the seconds that is expected to take.
  std::function<void(double expected_s)> on_output;
  std::string created_utc;  // "" = now or $SOURCE_DATE_EPOCH
};

struct SweepReport {
  std::filesystem::path output, parts_dir;
  std::string shard = "all";                    // shard_label()
  std::size_t total = 0;                        // selected cases (of the shard)
  std::size_t resumed = 0;                      // found committed by an earlier run
  std::size_t computed = 0;                     // solved and committed by this run
  std::size_t success = 0;                      // over resumed + computed
  std::map<std::string, std::size_t> outcomes;  // over resumed + computed
  std::size_t parts = 0;                        // batches committed by this run
  bool complete = false;                        // every case is in and OUTPUT is written
  bool already_complete = false;                // --resume found OUTPUT finished, nothing to do
  bool interrupted = false;
  int threads = 0;
  double wall_s = 0.0, cpu_s = 0.0;
};

// Throws InputError for a bad output path, a journal of another run (or any
// journal without `resume`), or a part that cannot be read.
SweepReport run_sweep(const Grid& grid, const std::filesystem::path& output, const SweepOptions& options);

}  // namespace swerve
