// swerve's DE against pagmo2's sade, de1220 and cmaes (issue 3, point 3), on
// exactly the same fitness, at the same evaluation budget and at 10x, over a
// fixed set of cases beyond the braking limit where steering is needed.
//
// Same fitness: every optimiser sees swerve::ManoeuvreProblem (search step,
// SIMD path). pagmo's algorithms are unconstrained and single-objective, so
// the feasibility ranking is scalarised (see scalarise); pagmo has no repair
// hook, so the encoding's repair runs inside fitness() on a copy of x: pagmo
// keeps the unrepaired vector it proposed (Baldwinian), swerve's DE keeps the
// repaired one (Lamarckian). Either way the same repaired genes are simulated.
// Same budget: population x (generations + 1) evaluations at most, from
// the search's defaults (SolveSettings{}.de), and the same with generations x 10. Every optimiser
// keeps its own early stop (swerve: stall rule; pagmo: ftol/xtol 1e-6), so the
// evaluations actually used are reported; "swerve DE full" turns the stall
// rule off and spends the whole budget.
// Outcome: as `swerve solve` does, the best few members of each run
// (SolveSettings::reference_candidates) are re-simulated at the reference step
// (run_reference + assess) and the best of those runs is the result.
//
//   bench_pagmo [--quick] [--threads N] [--budgets 1,10]
//
// Jobs (case x optimiser x budget) run in parallel across --threads cores,
// each on one core. Wall time covers search + reference re-run.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <time.h>

#include "generator/manoeuvre/problem.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/statistics.hpp"
#include "generator/util/version.hpp"

using namespace swerve;

namespace {

// Feasible members score their objective, which lies far below this (f_time
// <= 1, f_position <= settle offset / lane width, f_lateral = peak |a_y|/g of
// a car that stayed on its tyres: well under 10 in total); infeasible ones
// score the constant plus their violation, so every feasible member beats
// every infeasible one and infeasible ones rank by violation, as in better().
// Not kept: swerve's tie-break by objective between equal violations.
// The run checks the bound: the largest feasible objective seen is printed.
constexpr double kInfeasibleOffset = 1000.0;
constexpr double kDead = 1e12;  // never produced by the feasibility objective

struct FitnessStats {
  std::atomic<double> max_feasible_objective{0.0};
};

double scalarise(const Evaluation& e, FitnessStats& stats) {
  if (e.dead || std::isnan(e.objective) || std::isnan(e.violation)) return kDead;
  if (e.violation > 0.0) return kInfeasibleOffset + e.violation;
  double seen = stats.max_feasible_objective.load();
  while (e.objective > seen && !stats.max_feasible_objective.compare_exchange_weak(seen, e.objective)) {
  }
  return e.objective;
}

// ManoeuvreProblem as a pagmo user-defined problem. pagmo copies UDPs, so the
// problem and the stats are shared.
struct PagmoManoeuvre {
  std::shared_ptr<const ManoeuvreProblem> problem;
  std::shared_ptr<FitnessStats> stats;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    std::vector<double> genes(x);
    problem->repair(genes);
    Evaluation e;
    problem->evaluate(genes, 1, std::span<Evaluation>(&e, 1));
    return {scalarise(e, *stats)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return problem->get_bounds(); }
  std::string get_name() const { return "swerve manoeuvre"; }
};

// swerve_de and swerve_de_full are one search each (no restarts), so every
// row but swerve_solve has exactly the same budget; swerve_solve is `swerve
// solve` as shipped, whose restarts (SolveSettings::restarts) may spend up to
// (restarts + 1) x the budget on a case whose first search found nothing.
enum class Optimiser { swerve_de, swerve_de_full, swerve_solve, sade, de1220, cmaes };
constexpr Optimiser kOptimisers[] = {Optimiser::swerve_de, Optimiser::swerve_de_full, Optimiser::swerve_solve,
                                     Optimiser::sade,      Optimiser::de1220,         Optimiser::cmaes};
bool is_swerve(Optimiser o) {
  return o == Optimiser::swerve_de || o == Optimiser::swerve_de_full || o == Optimiser::swerve_solve;
}

const char* name_of(Optimiser o) {
  switch (o) {
    case Optimiser::swerve_de: return "swerve DE";
    case Optimiser::swerve_de_full: return "swerve DE full";
    case Optimiser::swerve_solve: return "swerve solve (restarts)";
    case Optimiser::sade: return "pagmo sade";
    case Optimiser::de1220: return "pagmo de1220";
    case Optimiser::cmaes: return "pagmo cmaes";
  }
  return "?";
}

struct Case {
  std::string label;
  CaseSpec spec;
  double multiple = 0.0;  // gap / combined limit
};

struct Job {
  std::size_t case_index = 0;
  Optimiser optimiser = Optimiser::swerve_de;
  std::size_t budget_multiple = 1;
  // results
  Assessment assessment;     // of the reference re-run
  double search_best = 0.0;  // the optimiser's best fitness (scalarised), at the search step
  std::size_t evaluations = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // this thread's CPU time: what the job cost, however loaded the machine
};

CaseSpec make_case(double kmh, Surface s, double obstacle_kmh, double obstacle_decel) {
  CaseSpec c;
  c.speed_mps = kmh / 3.6;
  c.surface = s;
  c.obstacle.speed_mps = obstacle_kmh / 3.6;
  c.obstacle.decel_mps2 = obstacle_decel;
  return c;
}

// A mix of surfaces, speeds and obstacles, at gaps between 1.2 and 2 x the
// combined limit and always below the braking-only limit.
std::vector<Case> fixed_cases(const SolveSettings& s) {
  struct Def {
    double kmh;
    Surface surface;
    double obstacle_kmh, obstacle_decel, multiple;
  };
  const Def defs[] = {
      {80, Surface::dry, 0, 0, 1.5},   {120, Surface::dry, 0, 0, 1.3}, {100, Surface::dry, 30, 0, 1.4},
      {130, Surface::dry, 60, 3, 1.2}, {70, Surface::wet, 0, 0, 1.4},  {100, Surface::wet, 20, 0, 1.6},
      {130, Surface::wet, 0, 0, 1.2},  {50, Surface::snow, 0, 0, 1.8}, {90, Surface::snow, 20, 0, 1.5},
      {110, Surface::snow, 0, 0, 2.0},
  };
  std::vector<Case> out;
  for (const Def& d : defs) {
    Case c{{}, make_case(d.kmh, d.surface, d.obstacle_kmh, d.obstacle_decel), d.multiple};
    const Limits L = case_limits(c.spec, s.vehicle, s.objective.clearance_margin_m);
    c.spec.obstacle.gap_m = d.multiple * L.combined_gap_m;
    if (!(c.spec.obstacle.gap_m < L.braking_gap_m))
      throw std::logic_error(fmt::format("case {} km/h {}: {:.1f} x combined limit is not below the braking limit",
                                         d.kmh, to_string(d.surface), d.multiple));
    std::string obstacle = d.obstacle_kmh == 0 ? "static"
                           : d.obstacle_decel > 0
                               ? fmt::format("{:g} km/h braking {:g} m/s²", d.obstacle_kmh, d.obstacle_decel)
                               : fmt::format("{:g} km/h", d.obstacle_kmh);
    c.label = fmt::format("{} {:g} km/h, {}, gap {:.1f} m ({:.1f}x; brake {:.1f} m)", to_string(d.surface), d.kmh,
                          obstacle, c.spec.obstacle.gap_m, d.multiple, L.braking_gap_m);
    out.push_back(std::move(c));
  }
  return out;
}

pagmo::algorithm make_algorithm(Optimiser o, unsigned generations, unsigned seed) {
  switch (o) {
    case Optimiser::sade: return pagmo::algorithm(pagmo::sade(generations, 2u, 1u, 1e-6, 1e-6, false, seed));
    case Optimiser::de1220:
      return pagmo::algorithm(
          pagmo::de1220(generations, pagmo::de1220_statics<void>::allowed_variants, 1u, 1e-6, 1e-6, false, seed));
    // force_bounds: keep CMA-ES's samples inside the box; outside it the
    // repair's clipping would make the fitness flat.
    case Optimiser::cmaes:
      return pagmo::algorithm(pagmo::cmaes(generations, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, false, true, seed));
    default: throw std::logic_error("not a pagmo optimiser");
  }
}

void run_job(Job& job, const Case& c, const SolveSettings& base, const std::shared_ptr<FitnessStats>& stats) {
  using clock = std::chrono::steady_clock;
  const double c0 = thread_cpu_s();
  SolveSettings s = base;
  s.de.generations *= job.budget_multiple;
  s.de.stall_generations *= job.budget_multiple;
  if (is_swerve(job.optimiser)) {
    if (job.optimiser != Optimiser::swerve_solve) s.restarts = 0;
    if (job.optimiser == Optimiser::swerve_de_full) s.de.stall_generations = 0;
    const SolveResult r = solve(c.spec, s);
    job.assessment = r.assessment;
    job.search_best = scalarise(r.search.best, *stats);
    job.evaluations = r.search.evaluations;
    job.wall_s = r.wall_time_s;
    job.cpu_s = thread_cpu_s() - c0;
    return;
  }
  const auto t0 = clock::now();
  const ResolvedCase rc = resolve_case(c.spec, s);
  const double horizon_s = rc.horizon_s;
  const EncodingSettings& enc = rc.encoding;
  auto problem = std::make_shared<const ManoeuvreProblem>(s.model, s.vehicle, c.spec, enc, s.objective,
                                                          resolved_search_step_s(s), false);
  // pagmo seeds are 32-bit; each optimiser draws from its own stream of the case's seed.
  const std::uint64_t seed64 = rc.seed ^ (0x9E3779B97F4A7C15ull * static_cast<unsigned>(job.optimiser));
  const unsigned seed = static_cast<unsigned>(seed64 ^ (seed64 >> 32));
  pagmo::problem prob{PagmoManoeuvre{problem, stats}};
  pagmo::population pop(prob, s.de.population, seed);
  const pagmo::algorithm algo = make_algorithm(job.optimiser, static_cast<unsigned>(s.de.generations), seed);
  pop = algo.evolve(pop);
  job.evaluations = static_cast<std::size_t>(pop.get_problem().get_fevals());
  job.search_best = pop.champion_f()[0];
  // As solve() does: the best few are ranked again at the reference step.
  // The champion comes first (CMA-ES's final population need not hold it),
  // then the final population by fitness.
  std::vector<pagmo::vector_double> candidates{pop.champion_x()};
  std::vector<std::size_t> order(pop.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pop.get_f()[a][0] < pop.get_f()[b][0]; });
  for (std::size_t k = 0; k < order.size() && candidates.size() < s.reference_candidates; ++k)
    if (pop.get_x()[order[k]] != pop.champion_x()) candidates.push_back(pop.get_x()[order[k]]);
  bool have = false;
  for (const pagmo::vector_double& x : candidates) {
    const ReferenceRun run = run_reference(c.spec, s, decode(x, enc), horizon_s);  // decode repairs
    const Assessment a = assess(run.metrics, s.objective, s.vehicle.vehicle.gravity_mps2, Road{}.lane_width_m);
    if (have && !better(a.evaluation, job.assessment.evaluation)) continue;
    have = true;
    job.assessment = a;
  }
  job.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  job.cpu_s = thread_cpu_s() - c0;
}

std::string cell(const Job& j) {
  const Assessment& a = j.assessment;
  const std::string result = a.outcome == Outcome::success
                                 ? fmt::format("**{:.4f}**", a.objective)
                                 : fmt::format("{} ({:.2f})", to_string(a.outcome), a.violation);
  return fmt::format("{}, {} ev, {:.1f} s", result, j.evaluations, j.cpu_s);
}

// Cost of one evaluation through ManoeuvreProblem::evaluate, one member per
// call (how pagmo calls) against one population-sized batch (how swerve's DE
// calls), on one core.
void print_call_cost(const Case& c, const SolveSettings& s) {
  const ResolvedCase rc = resolve_case(c.spec, s);
  const double horizon_s = rc.horizon_s;
  const ManoeuvreProblem problem(s.model, s.vehicle, c.spec, rc.encoding, s.objective, resolved_search_step_s(s),
                                 false);
  const std::size_t n = problem.dimension(), count = s.de.population;
  std::vector<double> members(count * n);
  for (std::size_t i = 0; i < members.size(); ++i)
    members[i] = std::fmod(0.6180339887 * static_cast<double>(i + 1), 1.0);
  for (std::size_t i = 0; i < count; ++i) problem.repair(std::span<double>(members).subspan(i * n, n));
  std::vector<Evaluation> out(count);
  auto time_it = [&](auto&& f) {
    f();  // warm-up
    const double c0 = thread_cpu_s();
    for (int rep = 0; rep < 3; ++rep) f();
    return (thread_cpu_s() - c0) / (3.0 * static_cast<double>(count));
  };
  const double batch = time_it([&] { problem.evaluate(members, count, out); });
  const double single = time_it([&] {
    for (std::size_t i = 0; i < count; ++i)
      problem.evaluate(std::span<const double>(members).subspan(i * n, n), 1, std::span<Evaluation>(out).subspan(i, 1));
  });
  fmt::print(
      "CPU time of one evaluation ({}, horizon {:.2f} s, {} search steps): batch of {}: {:.3f} ms; "
      "one member per call: {:.3f} ms ({:.1f}x).\n\n",
      c.label, horizon_s, problem.steps(), count, batch * 1e3, single * 1e3, single / batch);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int threads = 2;
  std::vector<std::size_t> budgets{1, 10};
  CLI::App app{"bench_pagmo: swerve's DE beside pagmo2's algorithms on the same problems and budgets"};
  app.add_flag("--quick", quick, "the first three cases only");
  app.add_option("--threads", threads, "worker threads")->capture_default_str();
  app.add_option("--budgets", budgets, "budgets as multiples of the default generations (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  SolveSettings base;
  base.parallel = false;  // one core per job; jobs run side by side
  std::vector<Case> cases = fixed_cases(base);
  if (quick) cases.resize(3);

  std::vector<Job> jobs;
  for (std::size_t b : budgets)
    for (std::size_t ci = 0; ci < cases.size(); ++ci)
      for (Optimiser o : kOptimisers) {
        Job j;
        j.case_index = ci, j.optimiser = o, j.budget_multiple = b;
        jobs.push_back(j);
      }
  // Longest first (10x pagmo) so the two cores finish together.
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) {
    auto cost = [](const Job& j) {
      return static_cast<double>(j.budget_multiple) * (is_swerve(j.optimiser) ? 1.0 : 8.0);
    };
    return cost(a) > cost(b);
  });
  const auto stats = std::make_shared<FitnessStats>();
  std::atomic<std::size_t> done{0};
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < threads; ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < jobs.size();) {
        run_job(jobs[i], cases[jobs[i].case_index], base, stats);
        fmt::print(stderr, "[{}/{}] {} x{} case {}: {}, wall {:.1f} s\n", ++done, jobs.size(),
                   name_of(jobs[i].optimiser), jobs[i].budget_multiple, jobs[i].case_index + 1, cell(jobs[i]),
                   jobs[i].wall_s);
      }
    });
  for (std::thread& w : workers) w.join();
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  fmt::print(
      "Commit {}; DE defaults: population {}, generations {}, stall {}; search step {:g} s; {} thread(s); "
      "total {:.0f} s.\n\n",
      swerve::swerve_commit(), base.de.population, base.de.generations, base.de.stall_generations,
      resolved_search_step_s(base), threads, total_s);
  print_call_cost(cases.front(), base);
  for (std::size_t b : budgets) {
    fmt::print(
        "Budget x{} (at most {} evaluations). Cell: reference-run objective if success (bold), else outcome "
        "(violation); evaluations used; CPU time of the job.\n\n| # | case |",
        b, base.de.population * (base.de.generations * b + 1));
    for (Optimiser o : kOptimisers) fmt::print(" {} |", name_of(o));
    fmt::print("\n|---|---|");
    for (Optimiser o : kOptimisers) (void)o, fmt::print("---|");
    fmt::print("\n");
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
      fmt::print("| {} | {} |", ci + 1, cases[ci].label);
      for (Optimiser o : kOptimisers)
        for (const Job& j : jobs)
          if (j.case_index == ci && j.optimiser == o && j.budget_multiple == b) fmt::print(" {} |", cell(j));
      fmt::print("\n");
    }
    fmt::print("\n");
  }
  fmt::print(
      "Totals over {} cases.\n\n| optimiser | budget | successes | median objective (successes) | median "
      "evaluations | median CPU s | median wall s | evaluations per CPU s |\n|---|---|---|---|---|---|---|---|\n",
      cases.size());
  for (std::size_t b : budgets)
    for (Optimiser o : kOptimisers) {
      int ok = 0;
      std::vector<double> objectives, evaluations, walls, cpus;
      double ev_sum = 0.0, cpu_sum = 0.0;
      for (const Job& j : jobs)
        if (j.optimiser == o && j.budget_multiple == b) {
          if (j.assessment.outcome == Outcome::success) ++ok, objectives.push_back(j.assessment.objective);
          evaluations.push_back(static_cast<double>(j.evaluations));
          walls.push_back(j.wall_s);
          cpus.push_back(j.cpu_s);
          ev_sum += static_cast<double>(j.evaluations), cpu_sum += j.cpu_s;
        }
      fmt::print("| {} | x{} | {}/{} | {:.4f} | {:.0f} | {:.2f} | {:.2f} | {:.0f} |\n", name_of(o), b, ok, cases.size(),
                 median(objectives), median(evaluations), median(cpus), median(walls), ev_sum / cpu_sum);
    }
  fmt::print("\nLargest feasible objective seen: {:.4f} (scalarisation offset for infeasible members: {:g}).\n",
             stats->max_feasible_objective.load(), kInfeasibleOffset);
  return stats->max_feasible_objective.load() < kInfeasibleOffset ? 0 : 1;
}
