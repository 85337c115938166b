#pragma once
// A local covariance-matrix-adaptation evolution strategy, (mu/mu_w, lambda)-
// CMA-ES as in Hansen, "The CMA Evolution Strategy: A Tutorial" (2016), with
// its default learning rates. It refines a search's result: it starts at a
// given mean with the spread of a given population (the search's final one),
// so it begins where the search ended and learns the local shape of the
// landscape (ridges that a coordinate-wise crossover crosses slowly).
// Generic, like de.hpp: a box, a batch fitness and an optional repair.
//
// One generation: lambda samples x_k = m + sigma B D z_k (z_k standard normal),
// clipped into the box and repaired; all evaluated in ONE evaluate() call and
// ranked by better() (feasibility first, so no penalty weight is needed); the
// mean, the evolution paths, C and sigma updated from the repaired samples'
// steps (x_k - m) / sigma. The best member ever evaluated is the result.
// Stops after `generations`, or after `stall_generations` without improving
// the best by more than `stall_tolerance`, or when sigma times the largest
// axis falls below `min_step`.
//
// Randomness: one Gaussian stream from `seed`, consumed serially.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "generator/optim/de.hpp"

namespace swerve {

struct CmaesSettings {
  std::size_t lambda = 16;             // samples a generation (at least 4)
  std::size_t generations = 0;         // 0: no refinement
  std::size_t stall_generations = 40;  // 0: never
  double stall_tolerance = 1e-9;
  double spread = 1.0;       // the start's covariance is spread^2 x the population's
  double min_spread = 1e-4;  // per gene, added to the start's standard deviations
  double min_step = 1e-7;
};

void validate(const CmaesSettings& s);

struct CmaesResult {
  std::vector<double> best_x;
  Evaluation best;
  std::size_t evaluations = 0;
  std::size_t generations = 0;
  std::vector<DeGeneration> history;  // entry 0: the start
};

namespace detail {
CmaesResult run_cmaes(const ProblemView& problem, const CmaesSettings& settings, std::uint64_t seed,
                      std::span<const double> start, const Evaluation& start_evaluation,
                      std::span<const double> population);
}  // namespace detail

// Refine from `start` (already evaluated as `start_evaluation`), with the
// spread of `population` (row-major, k x dimension).
template <OptimisationProblem P>
CmaesResult cmaes_refine(const P& problem, const CmaesSettings& settings, std::uint64_t seed,
                         std::span<const double> start, const Evaluation& start_evaluation,
                         std::span<const double> population) {
  return detail::run_cmaes(detail::view_of(problem), settings, seed, start, start_evaluation, population);
}

}  // namespace swerve
