#pragma once
// Differential evolution, DE/best/1 with binomial crossover and the thesis's
// extra per-gene mutation (docs/method.md §6). Generic: it sees a box, a batch fitness
// and an optional repair, nothing about cars.
//
// One generation, built entirely from the population at its start:
//   best  = the best member by better() (lowest index on ties; never dead),
//   for every member i:
//     donor  V = X_best + F (X_r1 − X_r2), r1 != r2, both != i, uniform;
//            (if every member is dead there is no best and X_i's slot uses a
//             uniformly drawn member as base instead, i.e. DE/rand/1)
//     trial  U_j = V_j with probability CR, else X_ij; gene j_rand always V;
//     mutate each gene of U redrawn uniformly in its bounds with prob. mutation;
//     clip   into the bounds, then problem.repair(U) if the problem has one;
//   or, if member i is dead and was picked for death replacement at the end of
//   the previous generation, a fresh random (repaired) member instead of a trial.
// All `population` rows are evaluated in ONE evaluate() call (evaluate_against()
// with the parents as incumbents, if the problem has it: trials that cannot
// replace their parent may then be cut short). Then each trial
// replaces its parent only if better(trial, parent) (ties keep the parent);
// a fresh member replaces its dead parent unconditionally. Finally every dead
// member is picked for replacement in the next batch with probability
// `death_replacement` (the thesis's "uniform draw exceeds 0.95").
//
// Randomness: one Rng seeded with `seed`, consumed serially in a fixed order,
// so the result depends only on (problem, settings, seed, initial members).
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "generator/optim/evaluation.hpp"
#include "generator/optim/problem.hpp"
#include "generator/optim/problem_view.hpp"

namespace swerve {

struct DeSettings {
  std::size_t population = 40;    // constant; at least 3
  std::size_t generations = 200;  // generation budget, not counting the initial population
  double weight_f = 0.7;          // F, used when dither is off
  bool dither = false;            // draw F per member (Price et al. "dither")...
  double weight_f_lo = 0.5;       // ...uniformly in [lo, hi]
  double weight_f_hi = 0.9;
  double crossover_rate = 0.7;         // CR, probability a gene comes from the donor
  double mutation_rate = 0.1;          // probability a trial gene is redrawn uniformly
  double death_replacement = 0.05;     // probability per generation a dead member is replaced
  std::size_t stall_generations = 30;  // stop after this many generations without improvement; 0 = never
  double stall_tolerance = 1e-9;       // smallest objective (or violation) decrease that counts
  // While the best is infeasible, a violation decrease counts only if it is
  // also at least this fraction of the violation: a search creeping along a
  // plateau of misses stalls instead of spending its budget there.
  double stall_violation_fraction = 0.0;
  // Once the best member is feasible, the generation budget and the stall
  // rule may be longer than while none is (0: the same): more search pays
  // where there is an optimum to refine, not where nothing is feasible yet.
  std::size_t feasible_generations = 0;
  std::size_t feasible_stall_generations = 0;
  std::size_t max_evaluations = 0;  // evaluation budget incl. the initial population; 0 = none
};

// Throws InputError naming the setting when a value is out of range.
void validate(const DeSettings& settings);

enum class StopReason { generation_budget, stalled, evaluation_budget };

std::string_view to_string(StopReason reason) noexcept;

// State of the population after one generation (entry 0: the initial population).
struct DeGeneration {
  std::size_t generation = 0;
  double best_objective = 0.0;
  double best_violation = 0.0;
  bool best_feasible = false;   // false also when every member is dead
  bool best_alive = false;      // some member is not dead
  std::size_t dead = 0;         // dead members in the population
  std::size_t replaced = 0;     // fresh members that replaced dead ones in this generation
  std::size_t evaluations = 0;  // cumulative
  std::size_t search = 0;       // which search of a record (restarts, refinements, further searches): 0 first
};

struct DeResult {
  std::vector<double> best_x;         // dimension genes; the population's best (its first member if all are dead)
  Evaluation best;                    // best.dead == true means no member was ever alive
  std::vector<DeGeneration> history;  // generations + 1 entries
  std::size_t evaluations = 0;
  std::size_t generations = 0;  // generations run after the initial population
  std::size_t death_replacements = 0;
  StopReason stop = StopReason::generation_budget;
  std::vector<double> population;  // final population, row-major population x dimension
  std::vector<Evaluation> population_evaluations;
};

namespace detail {
DeResult run_differential_evolution(const ProblemView& problem, const DeSettings& settings, std::uint64_t seed,
                                    std::span<const double> initial_members);
}  // namespace detail

// Minimise `problem`. `initial_members` (row-major, k x dimension, k <= population)
// seed the first k members of the initial population, e.g. for warm starts;
// they are clipped and repaired like any other member. The rest are uniform
// random in the box. Throws InputError on invalid settings, bounds or seeds.
template <OptimisationProblem P>
DeResult differential_evolution(const P& problem, const DeSettings& settings, std::uint64_t seed,
                                std::span<const double> initial_members = {}) {
  return detail::run_differential_evolution(detail::view_of(problem), settings, seed, initial_members);
}

}  // namespace swerve
