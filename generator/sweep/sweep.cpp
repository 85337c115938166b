#include "generator/sweep/sweep.hpp"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>

#include "generator/io/atomic_file.hpp"
#include "generator/sweep/active_clock.hpp"
#include "generator/sweep/eta.hpp"
#include "generator/sweep/merge.hpp"
#include "generator/sweep/parts.hpp"
#include "generator/sweep/run_order.hpp"
#include "generator/sweep/shard.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace fs = std::filesystem;

namespace {

using clock_type = std::chrono::steady_clock;

// Hidden leftovers of killed runs beside OUTPUT: a merge's temporary file and
// a journal that was being removed. Only called while holding the journal's lock.
void remove_leftovers(const fs::path& output, const fs::path& parts) {
  const fs::path dir = output.parent_path().empty() ? fs::path(".") : output.parent_path();
  const std::string tmp = fmt::format(".{}.tmp.", output.filename().string());
  const std::string removing = fmt::format(".{}.removing.", parts.filename().string());
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    std::error_code ec;
    if (name.starts_with(tmp)) fs::remove(e.path(), ec);
    if (name.starts_with(removing)) fs::remove_all(e.path(), ec);
  }
}

// Why a journal or an output file cannot be continued by this run, or "".
std::string mismatch(const DatasetRoot& found, const DatasetRoot& ours) {
  if (found.header.grid_toml != ours.header.grid_toml) return "a different grid file (its grid_toml differs)";
  if (found.settings_json != ours.settings_json) return "different settings (its settings_json differs)";
  if (found.vehicle_json != ours.vehicle_json) return "a different vehicle (its vehicle_json differs)";
  if (found.swerve_version != ours.swerve_version || found.swerve_commit != ours.swerve_commit)
    return fmt::format("another swerve build ({} {}, this is {} {})", found.swerve_version, found.swerve_commit,
                       ours.swerve_version, ours.swerve_commit);
  if (found.header.case_selection != ours.header.case_selection)
    return fmt::format("another case selection ({}, this run: {})", found.header.case_selection,
                       ours.header.case_selection);
  if (found.header.shard != ours.header.shard)
    return fmt::format("another shard ({}, this run: {})", found.header.shard, ours.header.shard);
  return "";
}

struct Finished {
  std::size_t index;
  std::unique_ptr<SolveResult> result;
};

// Collects finished cases and commits them in batches. Thread-safe.
class Committer {
 public:
  Committer(fs::path dir, const DatasetRoot& root, std::size_t batch, double interval_s)
      : dir_(std::move(dir)), root_(root), batch_(std::max<std::size_t>(1, batch)), interval_s_(interval_s) {}

  void add(Finished f) {
    std::vector<Finished> full;
    {
      std::lock_guard lock(pending_m_);
      if (pending_.empty()) oldest_ = clock_type::now();
      pending_.push_back(std::move(f));
      const double age = std::chrono::duration<double>(clock_type::now() - oldest_).count();
      if (pending_.size() >= batch_ || age >= interval_s_) full.swap(pending_);
    }
    if (!full.empty()) write(full);
  }

  void flush() {
    std::vector<Finished> rest;
    {
      std::lock_guard lock(pending_m_);
      rest.swap(pending_);
    }
    if (!rest.empty()) write(rest);
  }

  std::size_t parts() const { return parts_; }
  // The seconds expected for writing the output of `total` cases from the
  // parts, priced by the bytes of this run's parts (output_eta_s, eta.hpp).
  double output_s(std::size_t total) const {
    std::lock_guard lock(size_m_);
    return output_eta_s(part_bytes_, written_, total);
  }

 private:
  void write(const std::vector<Finished>& batch) {
    std::vector<std::pair<std::size_t, const SolveResult*>> cases;
    for (const Finished& f : batch) cases.emplace_back(f.index, f.result.get());
    std::lock_guard lock(write_m_);  // HDF5 serialises anyway; one writer keeps part names simple
    const double bytes = static_cast<double>(fs::file_size(write_part(dir_, root_, cases)));
    {
      // Its own lock: the progress line reads these while the next part is written.
      std::lock_guard size(size_m_);
      part_bytes_ += bytes;
      written_ += cases.size();
    }
    ++parts_;
  }

  fs::path dir_;
  const DatasetRoot& root_;
  std::size_t batch_;
  double interval_s_;
  std::mutex pending_m_, write_m_;
  mutable std::mutex size_m_;
  double part_bytes_ = 0.0;
  std::size_t written_ = 0;
  std::vector<Finished> pending_;
  clock_type::time_point oldest_;
  std::atomic<std::size_t> parts_{0};
};

void count_outcome(SweepReport& r, const std::string& outcome) {
  ++r.outcomes[outcome];
  if (outcome == to_string(Outcome::success)) ++r.success;
}

}  // namespace

SweepReport run_sweep(const Grid& grid, const fs::path& output, const SweepOptions& opt) {
  const auto t0 = clock_type::now();
  const double cpu0 = process_cpu_s();
  if (output.extension() != ".h5") throw InputError(fmt::format("-o {}: the dataset must end in .h5", output.string()));
  if (fs::is_directory(output)) throw InputError(fmt::format("-o {}: is a directory", output.string()));
  check_writable_directory(output.parent_path());

  SweepReport report;
  report.output = output;
  report.parts_dir = parts_dir_for(output);
  report.threads = opt.threads > 0 ? opt.threads : tbb::info::default_concurrency();
  std::vector<std::size_t> selected = selected_cases(opt.selection, grid.cases.size(), "--cases");
  if (opt.shard) selected = partition_cases(grid, selected, opt.shard->count).at(opt.shard->index);
  report.total = selected.size();
  report.shard = shard_label(opt.shard);

  DatasetHeader header;
  header.grid_toml = grid.text;
  header.grid_name = grid.name;
  header.grid_case_count = grid.cases.size();
  header.case_selection = canonical_selection(opt.selection, grid.cases.size());
  header.shard = shard_label(opt.shard);
  header.created_utc = opt.created_utc;
  SolveSettings settings = grid.settings;
  settings.parallel = false;  // the sweep is parallel across cases; a case alone is serial
  const DatasetRoot root = dataset_root(settings, header);

  const fs::path& parts = report.parts_dir;
  if (fs::exists(parts)) {
    if (!opt.resume)
      throw InputError(
          fmt::format("'{}' holds the cases of an unfinished run: add --resume to continue it, or "
                      "delete the directory to start again",
                      parts.string()));
  } else {
    if (opt.resume && fs::exists(output)) {
      const DatasetRoot found = read_dataset_root(h5::File::open_read(output));
      if (const std::string why = mismatch(found, root); !why.empty())
        throw InputError(fmt::format("--resume: '{}' was made with {}", output.string(), why));
      if (static_cast<std::size_t>(found.case_count) == report.total) {
        const h5::Table summary = h5::read_table(h5::File::open_read(output).root(), "summary");
        for (const std::string& o : summary.get<std::string>("outcome")) count_outcome(report, o);
        report.resumed = report.total;
        report.complete = report.already_complete = true;
        report.wall_s = std::chrono::duration<double>(clock_type::now() - t0).count();
        return report;
      }
    }
    create_parts_dir(parts);
  }
  PartsLock lock(parts);
  remove_part_temporaries(parts);
  remove_leftovers(output, parts);

  // What earlier runs committed.
  const std::set<std::size_t> wanted(selected.begin(), selected.end());
  std::set<std::size_t> done;
  for (const fs::path& p : list_part_files(parts)) {
    const PartInfo info = read_part(p);
    if (const std::string why = mismatch(info.root, root); !why.empty())
      throw InputError(fmt::format("--resume: '{}' was started with {}; delete '{}' to start again", p.string(), why,
                                   parts.string()));
    for (std::size_t k = 0; k < info.cases.size(); ++k) {
      const std::size_t c = info.cases[k];
      if (!wanted.contains(c))
        throw InputError(fmt::format("--resume: '{}' holds case {}, which this run does not select", p.string(), c));
      if (!done.insert(c).second)
        throw InputError(fmt::format("--resume: case {} is in two part files of '{}'", c, parts.string()));
      count_outcome(report, info.outcomes[k]);
    }
  }
  report.resumed = done.size();
  // The cases still to solve, in run_order(), and what the ETA expects of them.
  std::vector<std::pair<std::uint64_t, std::size_t>> to_run;
  std::vector<std::size_t> eta_class(grid.cases.size());
  RemainingTime remaining;
  for (std::size_t c : selected) {
    if (done.contains(c)) continue;
    const CaseCost cost = case_cost(grid.cases[c], settings);
    eta_class[c] = 2 * static_cast<std::size_t>(grid.cases[c].surface) + (cost.search ? 1 : 0);
    remaining.expect(eta_class[c], static_cast<double>(cost.steps));
    to_run.emplace_back(cost.steps, c);
  }
  to_run = run_order(std::move(to_run));

  std::atomic<std::size_t> finished{report.resumed}, successes{report.success};
  std::mutex outcome_m;
  std::map<std::string, std::size_t> new_outcomes;
  // The ETA's clock: a stop of the process is not time the run took.
  ActiveClock active(wall_clock_s());
  Committer committer(parts, root, opt.commit_cases, opt.commit_interval_s);
  if (opt.on_start)
    opt.on_start([&, total = report.total, resumed = report.resumed] {
      const double now_s = active.at(wall_clock_s());
      // The cases, then the output written from the parts.
      double eta_s = remaining.eta_s(now_s);
      if (eta_s >= 0.0) eta_s += committer.output_s(total);
      return ProgressCounts{total, finished.load(), resumed, successes.load(), now_s, eta_s};
    });
  bool stopped = false;
  {
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(report.threads));
    tbb::task_group_context ctx;
    std::atomic<bool> stop_seen{false};
    try {
      // One worker per thread, each taking the next case in that order.
      std::atomic<std::size_t> next{0};
      tbb::parallel_for(
          0, report.threads,
          [&](int) {
            for (std::size_t k; (k = next++) < to_run.size();) {
              if (stop_seen.load() || (opt.stop_requested && opt.stop_requested())) {
                stop_seen = true;
                ctx.cancel_group_execution();
                return;
              }
              const auto [cost, index] = to_run[k];
              const Continuation* planned = grid.continuations.empty() || grid.continuations.at(index).genes.empty()
                                                ? nullptr
                                                : &grid.continuations[index];
              const double cpu0 = thread_cpu_s();
              auto r = std::make_unique<SolveResult>(solve(grid.cases[index], settings, planned));
              const double cpu_s = thread_cpu_s() - cpu0;
              const std::string outcome(to_string(r->assessment.outcome));
              if (r->assessment.outcome == Outcome::success) ++successes;
              {
                std::lock_guard g(outcome_m);
                ++new_outcomes[outcome];
              }
              remaining.finish(eta_class[index], static_cast<double>(cost), cpu_s, active.at(wall_clock_s()));
              committer.add({index, std::move(r)});
              ++finished;
            }
          },
          tbb::simple_partitioner(), ctx);
    } catch (const InputError& e) {  // e.g. the disk is full: say where the finished cases are
      try {
        committer.flush();  // keep what is finished, if there is still room
      } catch (const InputError&) {
      }
      if (opt.on_finish) opt.on_finish();
      throw InputError(
          fmt::format("{}; the cases committed so far are in '{}': run the same command with --resume "
                      "once the cause is fixed",
                      e.what(), parts.string()));
    } catch (...) {
      committer.flush();  // keep what is finished, then report the failure
      if (opt.on_finish) opt.on_finish();
      throw;
    }
    committer.flush();
    stopped = stop_seen.load();
  }
  if (opt.on_finish) opt.on_finish();
  for (const auto& [o, n] : new_outcomes) report.outcomes[o] += n;
  report.success = successes.load();
  report.computed = finished.load() - report.resumed;
  report.parts = committer.parts();

  if (finished.load() == report.total && !stopped) {
    MergeOptions mo;
    mo.created_utc = opt.created_utc;
    try {
      if (opt.on_output) opt.on_output(committer.output_s(report.total));
      merge_datasets(list_part_files(parts), output, mo);
    } catch (const InputError& e) {
      throw InputError(
          fmt::format("{}; every case is committed in '{}': run the same command with --resume once the "
                      "cause is fixed",
                      e.what(), parts.string()));
    }
    remove_parts_dir(parts);
    report.complete = true;
  } else {
    report.interrupted = true;
  }
  report.wall_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  report.cpu_s = process_cpu_s() - cpu0;
  return report;
}

}  // namespace swerve
