// The optimality-gap study (issue 10): how far swerve's default result is
// from the best it can find with far more effort, and whether more effort
// ever turns a success into a failure.
//
// 64 cases across the band: 1.2-3x the combined limit, all four surfaces,
// static, moving (20 km/h) and braking (from 40 km/h at 0.5 mu g) obstacles,
// offsets 0 and +-0.3 m, at speeds off the training grid's. Each is solved
//   default:    the shipped settings, or the variant the options below name;
//   reference:  the shipped settings with --factor x the generations and the
//               stall rule (10 by default), the same restarts, then a polish
//               of --factor x the budget; with --reference-seeds K the best
//               (success first, then the objective) of K such runs with the
//               base seeds 1..K, since one 10x run is itself several percent
//               from the best known in many cases (docs/studies/
//               2026-12-25-strong-reference.md). It never takes the variant's
//               options or seed, so that every variant meets the same (cached)
//               reference.
// For each the outcome and objective of the reference-step run, its label
// source, and how many of the search-feasible candidates re-run at the
// reference step stayed feasible there. The gap of a case is
// (f_default - f_best) / f_best, f_best the smaller of the two objectives
// (0 when both are 0; infinite when only the reference succeeds).
//
//   bench_gap [--threads N] [--per-case] [--every K] [--factor F] [--reference-seeds K]
//             [--reference-cache FILE]
//             [any of swerve solve's settings options: --polish METHOD, --population N, ...]
//
// --reference-cache keeps the reference results (one line per case and seed;
// a seed-1 line's key has no seed, so older caches still serve) so that
// variants of the default (another polish method or budget) are compared with
// the same reference without searching it again.
#include <fmt/core.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/settings_options.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/statistics.hpp"

using namespace swerve;

namespace {

struct Run {
  bool success = false;
  double objective = 0.0;
  std::string outcome, source;
  bool polished = false;
  int search_feasible = 0, stayed_feasible = 0;  // of the search's candidates re-run at the reference step
  bool worse_than_baseline = false;
  double cpu_s = 0.0;
  std::size_t evaluations = 0;
};

struct Row {
  CaseSpec spec;
  double multiple = 0.0;
  std::string kind;
  Run def, ref;           // ref: the best of the reference runs
  std::vector<Run> refs;  // one a reference seed
};

// The better of two runs by their reference-step judgement: a success, then the
// lower objective.
bool better_run(const Run& a, const Run& b) {
  if (a.success != b.success) return a.success;
  return a.objective < b.objective;
}

// The reference of several seeds: the best run, with the runs' costs and
// candidate counts summed.
Run best_of(const std::vector<Run>& runs) {
  Run best = runs.front();
  for (const Run& r : runs)
    if (better_run(r, best)) best = r;
  best.cpu_s = best.evaluations = 0;
  best.search_feasible = best.stayed_feasible = 0;
  best.worse_than_baseline = false;
  for (const Run& r : runs) {
    best.cpu_s += r.cpu_s;
    best.evaluations += r.evaluations;
    best.search_feasible += r.search_feasible;
    best.stayed_feasible += r.stayed_feasible;
    best.worse_than_baseline = best.worse_than_baseline || r.worse_than_baseline;
  }
  return best;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(k, v.size() - 1)];
}

Run measure(const CaseSpec& c, const SolveSettings& s) {
  Run out;
  const double cpu0 = thread_cpu_s();
  const SolveResult r = solve(c, s);
  out.cpu_s = thread_cpu_s() - cpu0;
  out.success = r.assessment.outcome == Outcome::success;
  out.objective = r.assessment.objective;
  out.outcome = std::string(to_string(r.assessment.outcome));
  out.source = std::string(to_string(r.label_source));
  out.polished = r.polished;
  out.evaluations = r.search.evaluations + r.baseline_evaluations + r.polish_evaluations;
  for (const ReferenceJudgement& j : r.judged) {
    if (j.source != LabelSource::search) {
      if (better(j.assessment.evaluation, r.assessment.evaluation)) out.worse_than_baseline = true;
      continue;
    }
    if (!feasible(j.search_evaluation)) continue;
    ++out.search_feasible;
    out.stayed_feasible += j.assessment.outcome == Outcome::success;
  }
  return out;
}

std::string key(const CaseSpec& c, std::uint64_t seed) {
  std::string k =
      fmt::format("{} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}", to_string(c.surface), c.speed_mps, c.obstacle.gap_m,
                  c.obstacle.speed_mps, c.obstacle.decel_mps2, c.obstacle.lateral_offset_m);
  if (seed != 1) k += fmt::format(" seed {}", seed);
  return k;
}

std::vector<Row> study_cases(const SolveSettings& s) {
  const Surface surfaces[] = {Surface::dry, Surface::wet, Surface::snow, Surface::ice};
  const double speeds[] = {65, 75, 85, 95, 105, 125};
  const double multiples[] = {1.2, 1.3, 1.4, 1.5, 1.7, 2.0, 2.5, 3.0};
  const double offsets[] = {0.0, 0.3, -0.3};
  std::vector<Row> rows;
  // Case k of 64: the multiple from k / 8, the surface from k % 4, and the
  // speed, obstacle kind and offset cycling with coprime periods, so every
  // multiple meets every surface twice and the rest is spread.
  for (int k = 0; k < 64; ++k) {
    Row row;
    CaseSpec& c = row.spec;
    row.multiple = multiples[k / 8];
    c.surface = surfaces[k % 4];
    c.speed_mps = speeds[(5 * k + k / 8) % 6] / 3.6;
    const int kind = (k + k / 4) % 3;
    c.obstacle.lateral_offset_m = offsets[(k / 2 + k / 8) % 3];
    if (kind == 1) {
      c.obstacle.speed_mps = 20.0 / 3.6;
      row.kind = "moving";
    } else if (kind == 2) {
      c.obstacle.speed_mps = 40.0 / 3.6;
      c.obstacle.decel_mps2 = 0.5 * s.vehicle.surfaces.tyre(c.surface, s.vehicle.switches).D * 9.81;
      row.kind = "braking";
    } else {
      row.kind = "static";
    }
    const Limits L = case_limits(c, s.vehicle, s.objective.clearance_margin_m);
    c.obstacle.gap_m = row.multiple * L.combined_gap_m;
    rows.push_back(row);
  }
  // A fixed shuffle (37 is coprime with 64), so that --every K takes a spread subset.
  std::vector<Row> shuffled(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) shuffled[k] = rows[(37 * k) % rows.size()];
  return shuffled;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2;
  std::size_t every = 1;
  bool per_case = false;
  double factor = 10.0;
  std::size_t reference_seeds = 1;
  std::string cache_path;
  SolveSettings base;
  base.parallel = false;
  CLI::App app{"bench_gap: the optimality gap of the default search against a reference with far more effort"};
  app.add_option("--threads", threads, "worker threads")->capture_default_str();
  app.add_flag("--per-case", per_case, "print every case's row");
  app.add_option("--every", every, "only every K-th case")->capture_default_str();
  app.add_option("--factor", factor, "the reference's budget over the default's")->capture_default_str();
  app.add_option("--reference-seeds", reference_seeds,
                 "the reference is the best of this many runs, with the base seeds 1..K")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--reference-cache", cache_path,
                 "keep the reference results in this file (one line per case and seed)");
  swerve::cli::add_settings_options(app, base);  // the variant of the default the row measures
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const InputError& e) {  // a settings option out of its range
    fmt::print(stderr, "bench_gap: {}\n", e.what());
    return 2;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  SolveSettings reference;
  reference.parallel = false;
  auto scaled = [&](std::size_t n) { return static_cast<std::size_t>(std::lround(factor * static_cast<double>(n))); };
  reference.de.generations = scaled(reference.de.generations);
  reference.de.stall_generations = scaled(reference.de.stall_generations);
  reference.polish.max_evaluations = scaled(reference.polish.max_evaluations);

  std::vector<Row> rows = study_cases(base);
  if (every > 1) {
    std::vector<Row> kept;
    for (std::size_t i = 0; i < rows.size(); i += every) kept.push_back(rows[i]);
    rows = std::move(kept);
  }
  std::map<std::string, Run> cached;
  if (!cache_path.empty()) {
    std::ifstream in(cache_path);
    std::string line;
    while (std::getline(in, line)) {
      const std::size_t bar = line.find('|');
      if (bar == std::string::npos) continue;
      std::istringstream f(line.substr(bar + 1));
      Run r;
      f >> r.success >> r.objective >> r.outcome >> r.source >> r.polished >> r.search_feasible >> r.stayed_feasible >>
          r.worse_than_baseline >> r.cpu_s >> r.evaluations;
      if (f) cached[line.substr(0, bar)] = r;
    }
  }
  fmt::print(stderr, "{} cases, {} references cached\n", rows.size(), cached.size());
  // Each reference is appended to the cache as soon as it is done, so an
  // interrupted study loses none; the longest (references) are started first.
  std::ofstream cache_out;
  if (!cache_path.empty()) cache_out.open(cache_path, std::ios::app);
  std::mutex io;
  std::size_t done = 0;
  // A job is (case, run): run 0 the default, run k the reference with seed k.
  const std::size_t runs_per_case = 1 + reference_seeds;
  for (Row& row : rows) row.refs.resize(reference_seeds);
  std::vector<std::size_t> jobs;
  for (std::size_t k = 1; k <= reference_seeds; ++k)
    for (std::size_t i = 0; i < rows.size(); ++i) jobs.push_back(i * runs_per_case + k);
  for (std::size_t i = 0; i < rows.size(); ++i) jobs.push_back(i * runs_per_case);
  tbb::parallel_for(std::size_t{0}, jobs.size(), std::size_t{1}, [&](std::size_t j) {
    Row& row = rows[jobs[j] / runs_per_case];
    const std::size_t run = jobs[j] % runs_per_case;
    if (run == 0) {
      row.def = measure(row.spec, base);
    } else if (auto it = cached.find(key(row.spec, run)); it != cached.end()) {
      row.refs[run - 1] = it->second;
    } else {
      SolveSettings seeded = reference;
      seeded.seed = run;
      const Run r = measure(row.spec, seeded);
      row.refs[run - 1] = r;
      const std::lock_guard<std::mutex> lock(io);
      if (cache_out)
        cache_out << key(row.spec, run) << '|'
                  << fmt::format("{} {:.17g} {} {} {} {} {} {} {:.4f} {}", int(r.success), r.objective, r.outcome,
                                 r.source, int(r.polished), r.search_feasible, r.stayed_feasible,
                                 int(r.worse_than_baseline), r.cpu_s, r.evaluations)
                  << std::endl;
    }
    const std::lock_guard<std::mutex> lock(io);
    ++done;
    if (isatty(2)) fmt::print(stderr, "\r{}/{} runs", done, jobs.size());
  });
  for (Row& row : rows) row.ref = best_of(row.refs);
  if (isatty(2)) fmt::print(stderr, "\n");

  std::vector<double> gaps, swerve_gaps, def_cpu, ref_cpu;
  int over_1pct = 0, swerve_over_1pct = 0, lost_by_more = 0, worse_than_baseline = 0, compared = 0;
  int def_feasible = 0, def_stayed = 0, ref_feasible = 0, ref_stayed = 0;
  std::map<std::string, int> sources;
  for (const Row& row : rows) {
    const Run &d = row.def, &r = row.ref;
    def_cpu.push_back(d.cpu_s);
    ref_cpu.push_back(r.cpu_s);
    def_feasible += d.search_feasible, def_stayed += d.stayed_feasible;
    ref_feasible += r.search_feasible, ref_stayed += r.stayed_feasible;
    worse_than_baseline += d.worse_than_baseline + r.worse_than_baseline;
    lost_by_more += d.success && !r.success;
    sources[d.source + (d.polished ? "+polish" : "")]++;
    if (!d.success && !r.success) continue;
    ++compared;
    double gap = 0.0;
    if (!d.success) {
      gap = std::numeric_limits<double>::infinity();
    } else if (r.success) {
      const double best = std::min(d.objective, r.objective);
      gap = d.objective == best ? 0.0
            : best > 0.0        ? (d.objective - best) / best
                                : std::numeric_limits<double>::infinity();
    }
    gaps.push_back(gap);
    over_1pct += gap > 0.01;
    // Where full braking wins, its objective 0 is the optimum and both runs find it.
    const std::string full_brake(to_string(LabelSource::full_brake));
    if (d.source != full_brake || r.source != full_brake) {
      swerve_gaps.push_back(gap);
      swerve_over_1pct += gap > 0.01;
    }
  }

  if (per_case)
    for (const Row& row : rows) {
      const CaseSpec& c = row.spec;
      fmt::print(
          "{} {:g} km/h {} {:g} km/h off {:+.1f} m {:.2f}x: default {} {:.5f} [{}{}] {:.2f} s | reference {} "
          "{:.5f} [{}{}] {:.2f} s\n",
          to_string(c.surface), c.speed_mps * 3.6, row.kind, c.obstacle.speed_mps * 3.6, c.obstacle.lateral_offset_m,
          row.multiple, row.def.outcome, row.def.objective, row.def.source, row.def.polished ? "+polish" : "",
          row.def.cpu_s, row.ref.outcome, row.ref.objective, row.ref.source, row.ref.polished ? "+polish" : "",
          row.ref.cpu_s);
    }

  auto band = [&](double lo, double hi, bool reference_run) {
    int n = 0, ok = 0;
    for (const Row& row : rows)
      if (row.multiple >= lo - 1e-9 && row.multiple < hi - 1e-9) {
        ++n;
        ok += reference_run ? row.ref.success : row.def.success;
      }
    return fmt::format("{}/{} ({:.0f}%)", ok, n, n ? 100.0 * ok / n : 0.0);
  };
  const std::string reference_name = reference_seeds == 1
                                         ? fmt::format("{:g}x", factor)
                                         : fmt::format("{:g}x, best of {} seeds", factor, reference_seeds);
  fmt::print("\n| gap / combined limit | default | reference ({}) |\n|---|---|---|\n", reference_name);
  fmt::print("| 1.2-1.5 | {} | {} |\n", band(1.2, 1.5, false), band(1.2, 1.5, true));
  fmt::print("| 1.5-2.0 | {} | {} |\n", band(1.5, 2.0, false), band(1.5, 2.0, true));
  fmt::print("| 2.0-3.0 | {} | {} |\n", band(2.0, 3.01, false), band(2.0, 3.01, true));
  fmt::print(
      "\nobjective gap of the default to the best known, over the {} cases either succeeds in: median {:.2f}%, "
      "90th percentile {:.2f}%, {} cases more than 1% worse\n",
      compared, 100.0 * median(gaps), 100.0 * percentile(gaps, 0.9), over_1pct);
  fmt::print(
      "the same over the {} of them that are not full braking in both runs (the swerves): median {:.2f}%, "
      "90th percentile {:.2f}%, {} more than 1% worse\n",
      swerve_gaps.size(), 100.0 * median(swerve_gaps), 100.0 * percentile(swerve_gaps, 0.9), swerve_over_1pct);
  fmt::print("search-feasible candidates still feasible at the reference step: default {}/{}, reference {}/{}\n",
             def_stayed, def_feasible, ref_stayed, ref_feasible);
  fmt::print("successes of the default lost by the reference ({}): {}\n", reference_name, lost_by_more);
  fmt::print("results worse than a baseline (default and reference runs): {}\n", worse_than_baseline);
  fmt::print("label sources of the default:");
  for (const auto& [name, n] : sources) fmt::print(" {} {}", name, n);
  fmt::print("\nmedian CPU s per case (one core): default {:.3f}, reference {:.3f}\n", median(def_cpu),
             median(ref_cpu));
  return worse_than_baseline == 0 ? 0 : 1;
}
