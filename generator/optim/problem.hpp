#pragma once
// What the optimiser needs from a problem (after pagmo2's user-defined
// problems: a plain struct, no base class). The optimiser never looks inside.
//
//   std::size_t dimension() const;
//       Number of genes of a member.
//   std::pair<std::vector<double>, std::vector<double>> get_bounds() const;
//       Lower and upper bound of every gene (each of size dimension(),
//       finite, lower <= upper). The car problems use [0, 1]^n.
//   void evaluate(std::span<const double> members, std::size_t count,
//                 std::span<Evaluation> out) const;
//       Evaluate `count` members stored row-major (count x dimension) into
//       out[0..count). Called once per generation with the whole batch, so
//       this is where a problem parallelises (e.g. tbb::parallel_for); it must
//       be deterministic for the run to be. The optimiser itself is serial.
//   void evaluate_against(std::span<const double> members, std::size_t count,
//                         std::span<const Evaluation> incumbents,
//                         std::span<Evaluation> out) const;            (optional)
//       The same, for a caller that only needs to know whether member i is
//       better() than incumbents[i] (DE's greedy replacement: a trial against
//       its parent). out[i] must be exact whenever the member is better than
//       its incumbent; otherwise it may be any evaluation that is not better
//       than it, so the problem can stop working on a member as soon as it
//       can prove that. A dead incumbent asks for the exact evaluation.
//   void repair(std::span<double> x) const;            (optional)
//       Move a member that is already inside the bounds onto the problem's
//       valid set (e.g. order the encoding's times). Called after crossover
//       and mutation, on every random draw and on seeded members. Should be
//       idempotent and keep x inside the bounds.
#include <concepts>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "generator/optim/evaluation.hpp"

namespace swerve {

template <class P>
concept OptimisationProblem = requires(const P& p, std::span<const double> members, std::size_t count,
                                       std::span<Evaluation> out) {
  { p.dimension() } -> std::convertible_to<std::size_t>;
  { p.get_bounds() } -> std::convertible_to<std::pair<std::vector<double>, std::vector<double>>>;
  p.evaluate(members, count, out);
};

template <class P>
concept IncumbentAwareProblem = OptimisationProblem<P> &&
    requires(const P& p, std::span<const double> members, std::size_t count, std::span<const Evaluation> incumbents,
             std::span<Evaluation> out) {
  p.evaluate_against(members, count, incumbents, out);
};

template <class P>
concept RepairableProblem = OptimisationProblem<P> && requires(const P& p, std::span<double> x) {
  p.repair(x);
};

}  // namespace swerve
