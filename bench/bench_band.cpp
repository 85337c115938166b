// The success-rate study of issue 3 (point 2): cases beyond the braking limit,
// where steering must do the work, at gaps from 1.0 to 2.0 x the combined
// brake+steer limit of docs/method.md §8. Each case is solved on one core (cases run in
// parallel across cores); prints Markdown tables: success rate per multiple
// and surface, the smallest multiple solved per speed and surface, and the
// per-case time and evaluation rate.
//
//   bench_band [--quick] [--model single-track|double-track|point] [--every K] [--min-multiple M]
//   [--per-case] [--threads N] [any of swerve solve's search options: --population, --stall-generations, ...]
#include <fmt/core.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "cli/settings_options.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/error.hpp"
#include "generator/util/statistics.hpp"

using namespace swerve;

namespace {
struct Row {
  CaseSpec spec;
  double multiple = 0.0;
  bool moving = false;
  bool success = false;
  bool below_limit = false;
  Outcome outcome = Outcome::success;
  double objective = 0.0;
  std::string label;
  double wall_s = 0.0;
  double cpu_s = 0.0;
  std::size_t evaluations = 0;
  int first_feasible_generation = -1;   // of the search history; -1: never
  std::size_t searches = 1;             // searches on the record: the first, restarts, refinements, further searches
  double first_search_violation = 0.0;  // the first search's least violation (0: it found a feasible member)
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int threads = 2;
  std::size_t every = 1;
  double min_multiple = 0.0;
  bool per_case = false;
  SolveSettings base;
  base.parallel = false;
  std::string model = "single-track";
  CLI::App app{
      "bench_band: success rate, smallest multiple solved and time per case on the band beyond the braking "
      "limit"};
  app.add_flag("--quick", quick, "three speeds, stopped obstacles, every other multiple");
  app.add_option("--every", every, "only every K-th case")->capture_default_str();
  app.add_option("--min-multiple", min_multiple, "only gaps at least this multiple of the combined limit")
      ->capture_default_str();
  app.add_flag("--per-case", per_case, "print every case's row");
  app.add_option("--threads", threads, "worker threads")->capture_default_str();
  app.add_option("--model", model, "vehicle model: single-track, double-track or point")->capture_default_str();
  swerve::cli::add_settings_options(app, base);  // the variant of the default the run measures
  try {
    app.parse(argc, argv);
    base.model = parse_model(model, "--model");
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const InputError& e) {  // a settings option out of its range, an unknown model
    fmt::print(stderr, "bench_band: {}\n", e.what());
    return 2;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  const std::vector<Surface> surfaces{Surface::dry, Surface::wet, Surface::snow};
  const std::vector<double> speeds =
      quick ? std::vector<double>{50, 90, 130} : std::vector<double>{50, 70, 90, 110, 130};
  std::vector<double> multiples;
  for (int k = 0; k <= 10; k += quick ? 2 : 1) multiples.push_back(1.0 + 0.1 * k);

  std::vector<Row> rows;
  for (Surface s : surfaces)
    for (double kmh : speeds)
      for (bool moving : {false, true}) {
        if (quick && moving) continue;
        CaseSpec c;
        c.speed_mps = kmh / 3.6;
        c.surface = s;
        c.obstacle.speed_mps = moving ? 20.0 / 3.6 : 0.0;
        const Limits L = case_limits(c, base.vehicle, base.objective.clearance_margin_m);
        for (double mult : multiples) {
          c.obstacle.gap_m = mult * L.combined_gap_m;
          if (c.obstacle.gap_m >= L.braking_gap_m) continue;  // braking alone would do
          if (mult < min_multiple - 1e-9) continue;
          Row row;
          row.spec = c;
          row.multiple = mult;
          row.moving = moving;
          rows.push_back(row);
        }
      }
  if (every > 1) {
    std::vector<Row> kept;
    for (std::size_t i = 0; i < rows.size(); i += every) kept.push_back(rows[i]);
    rows = std::move(kept);
  }
  fmt::print(stderr, "{} cases\n", rows.size());
  tbb::parallel_for(std::size_t{0}, rows.size(), [&](std::size_t i) {
    const double cpu0 = thread_cpu_s();
    const SolveResult r = solve(rows[i].spec, base);
    rows[i].cpu_s = thread_cpu_s() - cpu0;
    rows[i].outcome = r.assessment.outcome;
    rows[i].objective = r.assessment.objective;
    rows[i].label = std::string(to_string(r.label_source)) + (r.polished ? "+polish" : "");
    rows[i].success = r.assessment.outcome == Outcome::success;
    rows[i].below_limit = rows[i].spec.obstacle.gap_m < r.limits.combined_gap_m;
    rows[i].wall_s = r.wall_time_s;
    rows[i].evaluations = r.search.evaluations + r.baseline_evaluations + r.polish_evaluations;
    for (const DeGeneration& g : r.search.history) {
      rows[i].searches = g.search + 1;
      if (g.search == 0) rows[i].first_search_violation = g.best_feasible ? 0.0 : g.best_violation;
    }
    for (const DeGeneration& g : r.search.history)
      if (g.best_feasible) {
        rows[i].first_feasible_generation = static_cast<int>(g.generation);
        break;
      }
  });
  if (per_case)
    for (const Row& r : rows)
      fmt::print(
          "case {} {:g} km/h obstacle {:g} km/h {:.1f}x: {} objective {:.6f} [{}] first feasible at generation "
          "{}, {} evaluations, {:.2f} CPU s, {} search{} (the first's least violation {:.3f})\n",
          to_string(r.spec.surface), r.spec.speed_mps * 3.6, r.spec.obstacle.speed_mps * 3.6, r.multiple,
          to_string(r.outcome), r.objective, r.label, r.first_feasible_generation, r.evaluations, r.cpu_s, r.searches,
          r.searches == 1 ? "" : "es", r.first_search_violation);

  fmt::print("\n| gap / combined limit |");
  for (Surface s : surfaces) fmt::print(" {} |", to_string(s));
  fmt::print(" all |\n|---|");
  for (std::size_t k = 0; k <= surfaces.size(); ++k) fmt::print("---|");
  fmt::print("\n");
  for (double mult : multiples) {
    fmt::print("| {:.1f} |", mult);
    int all_n = 0, all_ok = 0;
    for (Surface s : surfaces) {
      int n = 0, ok = 0;
      for (const Row& r : rows)
        if (r.spec.surface == s && std::abs(r.multiple - mult) < 1e-9) n++, ok += r.success;
      all_n += n, all_ok += ok;
      if (n)
        fmt::print(" {:.0f}% ({}/{}) |", 100.0 * ok / n, ok, n);
      else
        fmt::print(" - |");
    }
    fmt::print(" {:.0f}% ({}/{}) |\n", all_n ? 100.0 * all_ok / all_n : 0.0, all_ok, all_n);
  }

  fmt::print("\nSmallest multiple solved (static / moving 20 km/h obstacle):\n\n| speed km/h |");
  for (Surface s : surfaces) fmt::print(" {} |", to_string(s));
  fmt::print("\n|---|");
  for (std::size_t k = 0; k < surfaces.size(); ++k) fmt::print("---|");
  fmt::print("\n");
  for (double kmh : speeds) {
    fmt::print("| {:g} |", kmh);
    for (Surface s : surfaces) {
      std::string cell;
      for (bool moving : {false, true}) {
        if (quick && moving) continue;
        double best = 0.0;
        bool any = false;
        for (const Row& r : rows)
          if (r.spec.surface == s && std::abs(r.spec.speed_mps * 3.6 - kmh) < 1e-9 && r.moving == moving && r.success &&
              (!any || r.multiple < best))
            best = r.multiple, any = true;
        cell += (cell.empty() ? "" : " / ") + (any ? fmt::format("{:.1f}", best) : std::string("none"));
      }
      fmt::print(" {} |", cell);
    }
    fmt::print("\n");
  }
  std::vector<double> walls, cpus, rates, objectives;
  std::map<std::string, int> outcomes;
  int bad = 0;
  for (const Row& r : rows) {
    walls.push_back(r.wall_s);
    cpus.push_back(r.cpu_s);
    rates.push_back(static_cast<double>(r.evaluations) / r.cpu_s);
    outcomes[std::string(to_string(r.outcome))]++;
    if (r.success) objectives.push_back(r.objective);
    bad += r.below_limit && r.success;
  }
  fmt::print("\nFailures at 1.5 x the combined limit and above:\n");
  for (const Row& r : rows)
    if (!r.success && r.multiple >= 1.5 - 1e-9)
      fmt::print("  {} {:g} km/h, obstacle {:g} km/h, {:.1f} x ({:.1f} m): {}\n", to_string(r.spec.surface),
                 r.spec.speed_mps * 3.6, r.spec.obstacle.speed_mps * 3.6, r.multiple, r.spec.obstacle.gap_m,
                 to_string(r.outcome));
  fmt::print("\noutcomes:");
  for (const auto& [name, n] : outcomes) fmt::print(" {} {}", name, n);
  double objective_sum = 0.0;
  for (double o : objectives) objective_sum += o;
  fmt::print(
      "\n{} cases; median per case (one core): wall {:.3f} s, CPU {:.3f} s; median {:.0f} evaluations per "
      "CPU second; successes below the physical limit: {}; objective over the successes: median {:.5f}, "
      "sum {:.5f}\n",
      rows.size(), median(walls), median(cpus), median(rates), bad, median(objectives), objective_sum);
  return bad == 0 ? 0 : 1;
}
