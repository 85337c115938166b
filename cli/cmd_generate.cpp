// swerve generate: a grid file swept into one HDF5 dataset, resumable.
#include <unistd.h>

#include <fmt/format.h>

#include <cstdlib>
#include <memory>
#include <optional>
#include <thread>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/stop_signal.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/sweep/estimate.hpp"
#include "generator/sweep/report.hpp"
#include "generator/sweep/sweep.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

struct GenerateOptions {
  std::string grid;
  std::string output;
  int threads = 0;
  bool resume = false, json = false, dry_run = false, quiet = false;
  std::string cases = "all";
  std::string shard;  // "" = auto when in a Slurm job array, else none
  std::size_t commit_cases = 16;
  double commit_interval_s = 30.0;
  GridModelOption model;
};

void run(const GenerateOptions& o) {
  Grid grid = read_grid_file(o.grid);
  o.model.apply(grid);
  SweepOptions so;
  so.selection = parse_case_selection(o.cases, "--cases");
  std::vector<std::size_t> selected = selected_cases(so.selection, grid.cases.size(), "--cases");
  std::string selection = canonical_selection(so.selection, grid.cases.size());
  so.shard = resolve_shard(o.shard, SlurmArrayEnv::from_environment(), "--shard");
  std::optional<ShardBalance> balance;
  if (so.shard) {
    const auto shards = partition_cases(grid, selected, so.shard->count);
    balance = shard_balance(grid, shards);
    selected = shards[so.shard->index];
    selection += fmt::format(", shard {}", shard_label(so.shard));
  }
  if (o.threads < 0 || o.threads > 1024) throw InputError(fmt::format("--threads: must be 0-1024 (got {})", o.threads));
  if (o.commit_cases < 1) throw InputError("--commit-cases: must be at least 1");
  if (!(o.commit_interval_s > 0.0)) throw InputError("--commit-interval-s: must be > 0");
  so.threads = o.threads;
  if (o.dry_run) {
    const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const SweepEstimate e = estimate_sweep(grid, selected, threads);
    nlohmann::ordered_json plan = plan_json(grid, selection, e);
    if (balance) add_shard_plan(plan, *so.shard, *balance);
    if (o.json)
      fmt::print("{}\n", plan.dump(2));
    else
      fmt::print("{}{}", plan_text(grid, selection, e), balance ? shard_plan_text(*so.shard, *balance) : "");
    return;
  }
  if (o.output.empty()) throw InputError("-o: the output dataset is required (or use --dry-run)");

  so.resume = o.resume;
  so.commit_cases = o.commit_cases;
  so.commit_interval_s = o.commit_interval_s;
  so.stop_requested = stop_requested;
  std::unique_ptr<ProgressPrinter> progress;
  if (!o.quiet) {
    so.on_start = [&](std::function<ProgressCounts()> sample) {
      progress = std::make_unique<ProgressPrinter>(stderr, ::isatty(STDERR_FILENO) == 1, std::move(sample));
    };
    so.on_finish = [&] {
      if (progress) progress->stop();
    };
    so.on_output = [&](double expected_s) {
      fmt::print(stderr, "writing {} from the parts (about {})\n", o.output, format_duration(expected_s));
    };
  }
  const SweepReport r = [&] {
    const StopSignals signals;
    return run_sweep(grid, o.output, so);
  }();
  progress.reset();

  const std::string digest = r.complete ? content_digest(r.output) : std::string();
  if (o.json)
    fmt::print("{}\n", sweep_summary_json(grid, r, digest).dump(2));
  else
    fmt::print("{}", sweep_summary_text(grid, r, digest));
  if (r.interrupted) {
    std::fflush(stdout);
    fmt::print(stderr,
               "swerve: interrupted: {} of {} cases are committed in {}; run the same command with --resume to "
               "continue\n",
               r.computed + r.resumed, r.total, r.parts_dir.string());
    std::fflush(stderr);
    std::exit(130);
  }
}

}  // namespace

void add_generate(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Sweep a grid file into one HDF5 dataset (resumable)");
  cmd->add_option("grid", o->grid, "grid file (TOML; see grids/ and docs/usage.md)")->required();
  cmd->add_option("-o,--output", o->output, "dataset to write (.h5, the layout of schema/dataset.md)");
  cmd->add_option("--threads", o->threads, "cases solved at once (0: every core)")->capture_default_str();
  o->model.add_to(*cmd, "the cases are solved on");
  cmd->add_flag("--resume", o->resume,
                "continue an interrupted run from OUTPUT.parts/ (same grid file, settings and build)");
  cmd->add_flag("--dry-run", o->dry_run, "validate the grid, print the case count and an estimated duration");
  cmd->add_option("--cases", o->cases, "only these cases: START:STOP[:STEP] of the case indices (e.g. ::50)")
      ->capture_default_str();
  cmd->add_option("--shard", o->shard,
                  "only shard K of N (0-based) of the cases, balanced by expected cost; auto: from "
                  "SLURM_ARRAY_TASK_ID/COUNT (the default inside a Slurm job array); none");
  cmd->add_option("--commit-cases", o->commit_cases, "cases per committed batch (the most a kill can lose)")
      ->capture_default_str();
  cmd->add_option("--commit-interval-s", o->commit_interval_s, "commit a batch at least this often [s]")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print the summary as one JSON object");
  cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  cmd->callback([o] { run(*o); });
}

}  // namespace swerve::cli
