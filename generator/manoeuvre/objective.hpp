#pragma once
// What a simulated manoeuvre achieved (RunMetrics, gathered step by step) and
// how it ranks (docs/method.md §5): the default feasibility ranking, and the thesis's
// flags with multiplicative penalties, both computed for every run so the two
// schemes can be compared on the same results.
#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <optional>
#include <string_view>
#include <vector>

#include "generator/optim/evaluation.hpp"
#include "generator/sim/scenario.hpp"
#include "generator/util/units.hpp"

namespace swerve {

enum class ObjectiveKind { feasibility, thesis };
enum class LateralTerm { acceleration, body_slip };
std::string_view to_string(ObjectiveKind k);
std::string_view to_string(LateralTerm t);
std::vector<std::string_view> objective_kind_names();  // feasibility, thesis
std::vector<std::string_view> lateral_term_names();    // acceleration, body-slip
ObjectiveKind parse_objective(std::string_view name, std::string_view where);
LateralTerm parse_lateral_term(std::string_view name, std::string_view where);

struct ObjectiveSettings {
  ObjectiveKind kind = ObjectiveKind::feasibility;
  // f = w_time f_time + w_lateral f_lateral + w_position f_position (thesis: 0.2, 0.2, 0.6)
  double weight_time = 0.2;
  double weight_lateral = 0.2;
  double weight_position = 0.6;
  LateralTerm lateral_term = LateralTerm::acceleration;  // f_lat = peak |a_y| / g, or peak |beta| / reference
  double body_slip_reference_rad = 3.0 * rad_per_deg;
  // Success: every condition below. The clearance margin makes swerve's
  // "no collision" a little stricter than touching, so a controller fitted
  // to the optimum is not trained on grazes.
  double clearance_margin_m = 0.2;
  double settle_offset_m = 0.5;                   // |y| at the end, from the ego lane centre
  double settle_lateral_speed_mps = 0.2;          // |dY/dt| at the end
  double settle_heading_rad = 1.0 * rad_per_deg;  // else the car drifts after the horizon
  // A body corner within this of a road edge counts as off the road. 0 for
  // the reference run; a search at a coarser step sets it (search_objective).
  double road_margin_m = 0.0;
  // The thesis's flags: a "small" collision or excursion (flag 1) against a
  // large one (flag 4, "death"), and the end lateral speed of flag 2.
  double thesis_small_overlap_m2 = 0.5;
  double thesis_far_off_road_m = 0.5;
  std::array<double, 3> thesis_penalties{5.0, 10.0, 20.0};  // of flags 1, 2 and 3
};

// How much more strictly a search at a coarser step than the reference's
// judges success, so that what it finds feasible stays feasible when re-run at
// the reference step: the search's trajectory differs from the reference's by
// its integration error, and it sees contact only at its own steps.
struct SearchMargins {
  double clearance_m = 0.0;      // added to the clearance margin
  double road_m = 0.0;           // kept from the road edges
  double settle_fraction = 0.0;  // of each settle threshold, taken off it
};
// `s` with the margins applied (the objective's weights are untouched, so
// the ranking of feasible members is the same).
ObjectiveSettings search_objective(ObjectiveSettings s, const SearchMargins& m);

struct RunMetrics {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  double duration_s = 0.0;
  double min_clearance_m = inf;  // signed; < 0 is penetration depth
  double max_overlap_area_m2 = 0.0;
  double first_contact_s = std::numeric_limits<double>::quiet_NaN();
  double max_road_excess_m = -inf;  // > 0: beyond an edge
  double peak_ay_mps2 = 0.0;        // max |a_y|
  double peak_beta_rad = 0.0;       // max |body slip|
  double time_other_lane_s = 0.0;   // CG beyond the lane divider
  double final_x_m = 0.0, final_y_m = 0.0, final_psi_rad = 0.0;
  double final_lateral_speed_mps = 0.0;  // dY/dt in the ground frame
  double final_speed_mps = 0.0;
  bool stopped = false;
  // > 0: at the end the car has neither stopped nor passed the obstacle nor
  // fallen back behind a faster one: how far its rear still is from the obstacle's front.
  double unresolved_m = 0.0;
};

// What a manoeuvre accrued before a mid-manoeuvre start (case.hpp's
// StartState): RunMetrics' running terms over its first elapsed_s.
struct AccruedMetrics {
  double elapsed_s = 0.0;
  double min_clearance_m = RunMetrics::inf;
  double max_overlap_area_m2 = 0.0;
  double max_road_excess_m = -RunMetrics::inf;
  double peak_ay_mps2 = 0.0;
  double peak_beta_rad = 0.0;
  double time_other_lane_s = 0.0;
};
// The running terms of a run measured so far, `elapsed_s` into it.
AccruedMetrics accrued_metrics(const RunMetrics& so_far, double elapsed_s);

// A run that is only ranked (a search member) needs its clearance only up to
// its objective's clearance margin and its road excess only from minus its
// road margin: nothing the objective reads depends on the rest. Where a cheap
// bound shows a step to be beyond both, the accumulator records the bound and
// does not place the car. min(min_clearance_m, clearance_m) and
// max(max_road_excess_m, road_excess_m) are then exact; beyond them the
// metrics are bounds (the clearance a lower one, the excess an upper one).
struct DecisiveRange {
  double clearance_m = 0.0;    // exact up to this
  double road_excess_m = 0.0;  // exact from this
};
// The objective's margins, and always 0 (where the thesis ranking reads a touch
// and an excursion).
inline DecisiveRange decisive_range(const ObjectiveSettings& s) {
  return {std::max(0.0, s.clearance_margin_m), std::min(0.0, -s.road_margin_m)};
}

// Feeds on the state at every integration step, the same way for the SIMD
// search and for the final reference run.
class MetricsAccumulator {
 public:
  MetricsAccumulator() = default;
  // A run of `duration_s` that goes on from `carried`: its metrics cover
  // both (duration_s in RunMetrics is then elapsed + duration; first_contact_s
  // is on this run's clock). With `decisive`, only that range is exact (above).
  MetricsAccumulator(const Scenario& sc, const VehicleParams& v, double duration_s, const AccruedMetrics& carried = {},
                     const std::optional<DecisiveRange>& decisive = {});
  // The state at time t, held for dt.
  void add(double t_s, const State& s, double ay_mps2, double dt_s);
  // The state at the end of the run (t_s <= duration: a stopped car stays put till the end).
  void finish(double t_s, const State& s, bool stopped);
  // Once stopped, whether the rest of the run can change nothing: the
  // obstacle is at rest or ahead and moving away.
  bool rest_is_static(double t_s, const State& s) const;
  const RunMetrics& metrics() const { return m_; }
  // The clearance at the last step added (infinite without an obstacle).
  double last_clearance_m() const { return last_clearance_m_; }

 private:
  const Scenario* sc_ = nullptr;
  const VehicleParams* v_ = nullptr;
  double divider_y_m_ = 0.0;
  double end_s_ = 0.0;  // this run's end on its own clock
  double last_clearance_m_ = RunMetrics::inf;
  double peak_beta_ratio_ = 0.0;
  std::optional<DecisiveRange> decisive_;
  // The body's reach from the CG: across the road, along_m |sin psi| +
  // across_m at most; in any direction, radius_m.
  struct {
    double along_m = 0.0, across_m = 0.0, radius_m = 0.0;
  } reach_;  // the largest |vy| / vx measured, whose slip angle is in the peak
  RunMetrics m_;
};

enum class Outcome { success, collision, off_road, unresolved, not_settled };
std::string_view to_string(Outcome o);

struct Assessment {
  Outcome outcome = Outcome::success;
  int thesis_flag = 0;
  double f_time = 0.0, f_lateral = 0.0, f_position = 0.0;
  double objective = 0.0;         // the weighted sum
  double violation = 0.0;         // 0 exactly on success
  double thesis_objective = 0.0;  // objective x the flag's penalty (meaningless for flag 4)
  Evaluation evaluation;          // the ranking under the chosen ObjectiveKind
};

Assessment assess(const RunMetrics& m, const ObjectiveSettings& s, double gravity_mps2, double lane_width_m);

// The success criteria of assess() as signed constraints, each <= 0 exactly
// where that part of success holds (clearance, road, end offset, end lateral
// speed, end heading, resolution), in the units of its violation term: a
// constrained local optimiser can follow the boundary that the violation,
// zero on the whole feasible side, hides.
inline constexpr std::size_t success_constraint_count = 6;
std::array<double, success_constraint_count> success_constraints(const RunMetrics& m, const ObjectiveSettings& s);

// For a run still in progress, an evaluation that the finished run's
// feasibility evaluation (assess(...).evaluation) can only equal or exceed, in
// objective and in violation: the terms that only grow during a run (time in
// the other lane, peak lateral term, clearance shortfall, road excess), the
// end terms taken as zero. Same arithmetic as assess(), so the bound holds in
// floating point too. Only for ObjectiveKind::feasibility.
Evaluation running_lower_bound(const RunMetrics& so_far, const ObjectiveSettings& s, double gravity_mps2);

// The search's judgement of a member that fell short of the clearance margin:
// ranked by the shortfall and the road excess alone, `floor` above them.
Evaluation shortfall_evaluation(const RunMetrics& so_far, const ObjectiveSettings& s, double gravity_mps2,
                                double floor);

}  // namespace swerve
