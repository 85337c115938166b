#pragma once
// The type-erased view of an OptimisationProblem (problem.hpp) that the
// optimisers' compiled code runs on (de.hpp, cmaes.hpp): the templates that
// take a problem build it once and hand it to their non-template run.
#include <cstddef>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "generator/optim/evaluation.hpp"
#include "generator/optim/problem.hpp"

namespace swerve::detail {

struct ProblemView {
  std::size_t dimension = 0;
  std::vector<double> lower, upper;
  std::function<void(std::span<const double>, std::size_t, std::span<Evaluation>)> evaluate;
  // may be empty; see IncumbentAwareProblem
  std::function<void(std::span<const double>, std::size_t, std::span<const Evaluation>, std::span<Evaluation>)>
      evaluate_against;
  std::function<void(std::span<double>)> repair;  // may be empty
};

template <OptimisationProblem P>
ProblemView view_of(const P& problem) {
  ProblemView view;
  view.dimension = static_cast<std::size_t>(problem.dimension());
  auto bounds = problem.get_bounds();
  view.lower = std::move(bounds.first);
  view.upper = std::move(bounds.second);
  view.evaluate = [&problem](std::span<const double> m, std::size_t n, std::span<Evaluation> out) {
    problem.evaluate(m, n, out);
  };
  if constexpr (IncumbentAwareProblem<P>) {
    view.evaluate_against = [&problem](std::span<const double> m, std::size_t n, std::span<const Evaluation> inc,
                                       std::span<Evaluation> out) { problem.evaluate_against(m, n, inc, out); };
  }
  if constexpr (RepairableProblem<P>) {
    view.repair = [&problem](std::span<double> x) { problem.repair(x); };
  }
  return view;
}

}  // namespace swerve::detail
