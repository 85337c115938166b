#pragma once
// evaluate() for an unconstrained problem whose members cost one fitness()
// call each (the fit's RMSE tuning, the closed-loop tuning): the batch in
// parallel, member i's fitness as its objective, every member feasible.
#include <tbb/parallel_for.h>

#include <cstddef>
#include <span>

#include "generator/optim/evaluation.hpp"

namespace swerve {

template <class P>
void evaluate_fitness_batch(const P& problem, std::span<const double> members, std::size_t count,
                            std::span<Evaluation> out) {
  const std::size_t d = problem.dimension();
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
    out[i] = Evaluation{problem.fitness(members.subspan(i * d, d)), 0.0, false};
  });
}

}  // namespace swerve
