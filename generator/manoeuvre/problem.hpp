#pragma once
// One case as an optimisation problem over [0, 1]^n (pagmo-style: the
// optimiser sees dimension, bounds, repair and a batch fitness, nothing else).
// A batch is simulated side by side on the SIMD path at the search step.
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "generator/manoeuvre/case.hpp"
#include "generator/manoeuvre/encoding.hpp"
#include "generator/manoeuvre/objective.hpp"
#include "generator/sim/model.hpp"

namespace swerve {

struct MemberResult {
  RunMetrics metrics;
  Assessment assessment;
};

class ManoeuvreProblem {
 public:
  ManoeuvreProblem(Model model, const VehicleConfig& cfg, const CaseSpec& spec, const EncodingSettings& encoding,
                   const ObjectiveSettings& objective, double step_s, bool parallel);

  std::size_t dimension() const { return gene_count(encoding_); }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const;
  void repair(std::span<double> x) const { swerve::repair(x, encoding_); }
  void evaluate(std::span<const double> members, std::size_t count, std::span<Evaluation> out) const;
  // With the feasibility objective, stops simulating a member once it cannot
  // beat its incumbent (optim/problem.hpp); the thesis objective ignores them.
  void evaluate_against(std::span<const double> members, std::size_t count, std::span<const Evaluation> incumbents,
                        std::span<Evaluation> out) const;

  // The same simulation with everything it measured, for any number of members.
  std::vector<MemberResult> simulate_members(std::span<const double> members, std::size_t count) const;

  // The same problem, judging a member that falls short of the clearance
  // margin by its shortfall alone (objective.hpp's shortfall_evaluation), so
  // that it is decided, and stops being simulated, once the shortfall ends.
  ManoeuvreProblem deciding_shortfalls(double floor) const {
    ManoeuvreProblem p = *this;
    p.shortfall_floor_ = floor;
    return p;
  }

  const EncodingSettings& encoding() const { return encoding_; }
  const ObjectiveSettings& objective() const { return objective_; }
  std::size_t steps() const { return steps_; }

 private:
  std::vector<MemberResult> simulate_members(std::span<const double> members, std::size_t count,
                                             std::span<const Evaluation> incumbents) const;
  void simulate_chunk(std::span<const double> members, std::size_t first, std::size_t count,
                      std::span<const Evaluation> incumbents, std::span<MemberResult> out) const;

  Model model_;
  VehicleConfig cfg_;
  Scenario scenario_;
  AccruedMetrics accrued_;
  EncodingSettings encoding_;
  ObjectiveSettings objective_;
  double step_s_;
  std::size_t steps_;
  bool parallel_;
  std::optional<double> shortfall_floor_;
};

}  // namespace swerve
