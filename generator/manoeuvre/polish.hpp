#pragma once
// A derivative-free local polish of a search's result (NLopt's local
// optimisers): from the best member, on the same problem and at the same step
// as the search, a bounded number of single-member evaluations. NLopt sees one
// scalar, the problem's evaluation with infeasibility as a wall:
//   feasible:    the objective;
//   infeasible:  kInfeasibleFloor + the violation, above every feasible value,
// so a polish never trades a success for a lower objective. The caller keeps
// the polished member only if the reference step says it is better.
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "generator/manoeuvre/problem.hpp"

namespace swerve {

// none: no polish. The others are NLopt's LN_BOBYQA, LN_COBYLA, LN_SBPLX;
// cobyla_constraints is LN_COBYLA given success_constraints() as inequality
// constraints and the objective alone, not the walled scalar.
enum class PolishMethod { none, bobyqa, cobyla, sbplx, cobyla_constraints };
std::vector<std::string_view> polish_method_names();  // none, bobyqa, cobyla, sbplx, cobyla_constraints
std::string_view to_string(PolishMethod m);
// InputError naming `where` for a name not in polish_method_names().
PolishMethod parse_polish_method(std::string_view name, std::string_view where);

struct PolishSettings {
  PolishMethod method = PolishMethod::cobyla;  // docs/studies/2026-12-22-optimiser-figures.md "Optimal labels":
                                               // objective gained per CPU s
  std::size_t max_evaluations = 150;           // > 0 unless method is none
  double initial_step = 0.02;                  // first step of every gene (genes live in [0, 1])
  // The polish's integration step [s], or the search's where that is finer:
  // at 4 ms a polished member keeps more of its gain at the reference step
  // than at the single-track search's 8 ms (docs/studies/2026-12-21-search-step.md).
  double step_s = 0.004;
};

// Throws InputError naming the setting.
void validate(const PolishSettings& s);

struct PolishResult {
  std::vector<double> genes;  // the best member seen (the start if nothing beat it), repaired
  Evaluation evaluation;      // at the problem's step
  std::size_t evaluations = 0;
};

PolishResult polish(const ManoeuvreProblem& problem, std::span<const double> start, const Evaluation& start_evaluation,
                    const PolishSettings& settings);

}  // namespace swerve
