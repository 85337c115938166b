#include "generator/sweep/estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "generator/manoeuvre/baselines.hpp"
#include "generator/manoeuvre/problem.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/random.hpp"

namespace swerve {

std::size_t evaluation_budget(const DeSettings& de) {
  const std::size_t full = de.population * (std::max(de.generations, de.feasible_generations) + 1);
  return de.max_evaluations > 0 ? std::min(full, de.max_evaluations) : full;
}

std::size_t case_evaluations_max(const SolveSettings& s) {
  const std::size_t polish = s.polish.method == PolishMethod::none ? 0 : s.polish.max_evaluations;
  // The restarts run while no search has succeeded, the further searches once one has.
  const auto searches = static_cast<std::size_t>(1 + s.restarts + (s.searches - 1));
  const std::size_t refine = s.refine.generations * s.refine.lambda * static_cast<std::size_t>(s.searches);
  return baseline_member_count() + searches * evaluation_budget(s.de) + refine + polish;
}

CaseSteps case_steps(const CaseSpec& c, const SolveSettings& s) {
  const double horizon = case_horizon_s(c, s);
  const auto member = static_cast<std::uint64_t>(std::ceil(horizon / resolved_search_step_s(s)));
  return {case_evaluations_max(s) * member,
          (baseline_sources.size() + s.reference_candidates * static_cast<std::size_t>(s.searches) + 1) *
              static_cast<std::uint64_t>(std::ceil(horizon / s.step_s)),
          member};
}

SweepEstimate estimate_sweep(const Grid& grid, const std::vector<std::size_t>& cases, int threads,
                             double calibration_s) {
  const SolveSettings& s = grid.settings;
  SweepEstimate e;
  e.cases = cases.size();
  e.threads = std::max(1, threads);
  for (std::size_t i : cases) {
    const CaseSteps steps = case_steps(grid.cases[i], s);
    e.search_steps += static_cast<double>(steps.search);
    e.reference_steps += static_cast<double>(steps.reference);
  }
  if (cases.empty()) return e;

  // Members that never brake run to the horizon: the per-step cost of a full run.
  const CaseSpec& c = grid.cases[cases.front()];
  const ResolvedCase rc = resolve_case(c, s);
  const double horizon = rc.horizon_s;
  const EncodingSettings& enc = rc.encoding;
  const ManoeuvreProblem problem(s.model, s.vehicle, c, enc, s.objective, resolved_search_step_s(s), false);
  const std::size_t n = problem.dimension(), pop = s.de.population;
  std::vector<double> members(pop * n);
  Rng rng(1);
  for (std::size_t m = 0; m < pop; ++m) {
    std::span<double> x(members.data() + m * n, n);
    for (double& g : x) g = rng.uniform();
    x[n - 1] = 0.0;  // bp1: no brake
    problem.repair(x);
  }
  std::vector<Evaluation> out(pop);
  double steps = 0.0;
  const double t0 = thread_cpu_s();
  do {
    problem.evaluate(members, pop, out);
    steps += static_cast<double>(pop * problem.steps());
  } while (thread_cpu_s() - t0 < calibration_s);
  e.search_steps_per_s = steps / (thread_cpu_s() - t0);

  const Manoeuvre m = decode(std::span<const double>(members.data(), n), enc);
  const double t1 = thread_cpu_s();
  double ref_steps = 0.0;
  do {
    run_reference(c, s, m, horizon);
    ref_steps += std::ceil(horizon / s.step_s);
  } while (thread_cpu_s() - t1 < calibration_s / 3.0);
  e.reference_steps_per_s = ref_steps / (thread_cpu_s() - t1);

  double load[1];
  if (getloadavg(load, 1) == 1) e.load_average = load[0];
  e.upper_bound_s = (e.search_steps / e.search_steps_per_s + e.reference_steps / e.reference_steps_per_s) / e.threads;
  return e;
}

}  // namespace swerve
