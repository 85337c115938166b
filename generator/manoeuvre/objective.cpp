#include "generator/manoeuvre/objective.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "generator/geometry/contact.hpp"
#include "generator/util/error.hpp"
#include "generator/util/named.hpp"

namespace swerve {

namespace {
constexpr Named<ObjectiveKind> objective_kinds[] = {{ObjectiveKind::feasibility, "feasibility"},
                                                    {ObjectiveKind::thesis, "thesis"}};
constexpr Named<LateralTerm> lateral_terms[] = {{LateralTerm::acceleration, "acceleration"},
                                                {LateralTerm::body_slip, "body-slip"}};
}  // namespace

std::string_view to_string(ObjectiveKind k) { return name_of(objective_kinds, k); }
std::string_view to_string(LateralTerm t) { return name_of(lateral_terms, t); }
std::vector<std::string_view> objective_kind_names() { return names_of(objective_kinds); }
std::vector<std::string_view> lateral_term_names() { return names_of(lateral_terms); }
ObjectiveKind parse_objective(std::string_view name, std::string_view where) {
  return parse_named(objective_kinds, name, where, "objective");
}
LateralTerm parse_lateral_term(std::string_view name, std::string_view where) {
  return parse_named(lateral_terms, name, where, "lateral term");
}

std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::success: return "success";
    case Outcome::collision: return "collision";
    case Outcome::off_road: return "off-road";
    case Outcome::unresolved: return "unresolved";
    case Outcome::not_settled: return "not-settled";
  }
  return "?";
}

ObjectiveSettings search_objective(ObjectiveSettings s, const SearchMargins& m) {
  s.clearance_margin_m += m.clearance_m;
  s.road_margin_m += m.road_m;
  const double keep = 1.0 - m.settle_fraction;
  s.settle_offset_m *= keep;
  s.settle_lateral_speed_mps *= keep;
  s.settle_heading_rad *= keep;
  return s;
}

AccruedMetrics accrued_metrics(const RunMetrics& m, double elapsed_s) {
  return {elapsed_s,      m.min_clearance_m, m.max_overlap_area_m2, m.max_road_excess_m,
          m.peak_ay_mps2, m.peak_beta_rad,   m.time_other_lane_s};
}

MetricsAccumulator::MetricsAccumulator(const Scenario& sc, const VehicleParams& v, double duration_s,
                                       const AccruedMetrics& carried, const std::optional<DecisiveRange>& decisive)
    : sc_(&sc), v_(&v), divider_y_m_(lane_divider_y_m(sc.road)), end_s_(duration_s), decisive_(decisive) {
  // The body centre lies within `ahead` of the CG, so |sin psi| <= min(|psi|,
  // 1) and |cos psi| <= 1 bound the body's reach across the road, and a circle
  // about the CG holds it. The slack covers the exact measures' rounding.
  constexpr double slack_m = 1e-9;
  const double ahead_m = 0.5 * std::fabs(v.cg_to_front_bumper_m() - v.cg_to_rear_bumper_m());
  const double half_length_m = 0.5 * (v.cg_to_front_bumper_m() + v.cg_to_rear_bumper_m());
  reach_ = {ahead_m + half_length_m, 0.5 * v.body_width_m + slack_m,
            ahead_m + std::hypot(half_length_m, 0.5 * v.body_width_m) + slack_m};
  m_.duration_s = carried.elapsed_s + duration_s;
  m_.min_clearance_m = carried.min_clearance_m;
  m_.max_overlap_area_m2 = carried.max_overlap_area_m2;
  m_.max_road_excess_m = carried.max_road_excess_m;
  m_.peak_ay_mps2 = carried.peak_ay_mps2;
  m_.peak_beta_rad = carried.peak_beta_rad;
  m_.time_other_lane_s = carried.time_other_lane_s;
}

void MetricsAccumulator::add(double t_s, const State& s, double ay_mps2, double dt_s) {
  std::optional<Rect> obstacle;
  if (sc_->obstacle) obstacle = obstacle_rect(*sc_->obstacle, *v_, sc_->road, t_s);
  bool road_known = false, obstacle_known = !obstacle;
  if (decisive_) {
    // Bounds from the CG without trigonometry (the reach, above).
    const double reach_y_m = reach_.along_m * std::min(std::fabs(s.psi_rad), 1.0) + reach_.across_m;
    const double excess_bound_m =
        std::max(s.y_m + reach_y_m - sc_->road.left_edge_y_m, sc_->road.right_edge_y_m - (s.y_m - reach_y_m));
    if (excess_bound_m < decisive_->road_excess_m) {
      m_.max_road_excess_m = std::max(m_.max_road_excess_m, excess_bound_m);
      road_known = true;
    }
    if (obstacle) {
      const double dx = obstacle->centre_x_m - s.x_m, dy = obstacle->centre_y_m - s.y_m;
      const double radii_m = reach_.radius_m + bounding_radius_m(*obstacle);
      const double far_m = radii_m + decisive_->clearance_m;
      if (dx * dx + dy * dy > far_m * far_m) {
        last_clearance_m_ = std::sqrt(dx * dx + dy * dy) - radii_m;
        m_.min_clearance_m = std::min(m_.min_clearance_m, last_clearance_m_);
        obstacle_known = true;
      }
    }
  }
  if (!road_known || !obstacle_known) {
    const HeadingTrig yaw = heading_trig(s.psi_rad);  // once for the placement, the road and the contact
    const Rect car = car_rect(s, yaw, *v_);
    if (!road_known) m_.max_road_excess_m = std::max(m_.max_road_excess_m, road_excess_m(car, yaw, sc_->road));
    if (!obstacle_known) {
      const Contact c = contact(car, yaw, *obstacle, heading_trig(obstacle->heading_rad));
      last_clearance_m_ = c.clearance_m;
      m_.min_clearance_m = std::min(m_.min_clearance_m, c.clearance_m);
      m_.max_overlap_area_m2 = std::max(m_.max_overlap_area_m2, c.overlap_area_m2);
      if (c.overlap && std::isnan(m_.first_contact_s)) m_.first_contact_s = t_s;
    }
  }
  m_.peak_ay_mps2 = std::max(m_.peak_ay_mps2, std::fabs(ay_mps2));
  if (s.vx_mps > 0.0) {
    // The slip angle grows with |vy| / vx, so a step whose ratio is clearly
    // below one already measured cannot raise the peak: atan2 is skipped
    // there (the 1e-9 keeps far clear of atan2's last-bit rounding).
    const double ratio = std::fabs(s.vy_mps) / s.vx_mps;
    if (!(ratio < peak_beta_ratio_ * (1.0 - 1e-9))) {
      m_.peak_beta_rad = std::max(m_.peak_beta_rad, std::fabs(std::atan2(s.vy_mps, s.vx_mps)));
      peak_beta_ratio_ = std::max(peak_beta_ratio_, ratio);
    }
  }
  if (s.y_m > divider_y_m_) m_.time_other_lane_s += dt_s;
}

bool MetricsAccumulator::rest_is_static(double t_s, const State& s) const {
  if (!sc_->obstacle) return true;
  const Obstacle& o = *sc_->obstacle;
  if (obstacle_speed_mps(o, t_s) <= 0.0) return true;
  const double obstacle_rear_x = obstacle_rect(o, *v_, sc_->road, t_s).centre_x_m - 0.5 * o.length_m;
  return obstacle_rear_x > s.x_m + v_->cg_to_front_bumper_m();
}

void MetricsAccumulator::finish(double t_s, const State& s, bool stopped) {
  // A car that came to rest early spends the rest of the run where it stopped.
  if (stopped && s.y_m > divider_y_m_) m_.time_other_lane_s += std::max(0.0, end_s_ - t_s);
  m_.final_x_m = s.x_m;
  m_.final_y_m = s.y_m;
  m_.final_psi_rad = s.psi_rad;
  m_.final_lateral_speed_mps = s.vx_mps * std::sin(s.psi_rad) + s.vy_mps * std::cos(s.psi_rad);
  m_.final_speed_mps = s.vx_mps;
  m_.stopped = stopped;
  m_.unresolved_m = 0.0;
  if (sc_->obstacle && !stopped) {
    const Obstacle& o = *sc_->obstacle;
    const double t_end = end_s_;
    const double obstacle_front_x = obstacle_rect(o, *v_, sc_->road, t_end).centre_x_m + 0.5 * o.length_m;
    const double ego_rear_x = s.x_m - v_->cg_to_rear_bumper_m();
    const bool passed = ego_rear_x > obstacle_front_x;
    const bool falling_back = s.vx_mps <= obstacle_speed_mps(o, t_end) && m_.min_clearance_m > 0.0;
    if (!passed && !falling_back) m_.unresolved_m = obstacle_front_x - ego_rear_x;
  }
}

namespace {

double f_time(const RunMetrics& m) { return m.duration_s > 0.0 ? m.time_other_lane_s / m.duration_s : 0.0; }

double f_lateral(const RunMetrics& m, const ObjectiveSettings& s, double gravity_mps2) {
  return s.lateral_term == LateralTerm::acceleration ? m.peak_ay_mps2 / gravity_mps2
                                                     : m.peak_beta_rad / s.body_slip_reference_rad;
}

// Penetration depth saturates at the overlap of the two widths (~1.8 m), so
// unweighted it would let driving straight through the obstacle outrank a
// swerve that misses it but ends off-centre: a collision weighs ten times.
double clearance_shortfall_m(const RunMetrics& m, const ObjectiveSettings& s) {
  return std::max(0.0, s.clearance_margin_m - m.min_clearance_m);
}

double road_violation_m(const RunMetrics& m, const ObjectiveSettings& s) {
  return std::max(0.0, m.max_road_excess_m + s.road_margin_m);
}

// Leaving the road weighs as much as a collision. Weighed less, a swerve to
// the wrong side, well off the road but clear of the obstacle, outranks a
// swerve to the right side that still touches it, and the search settles in
// that hopeless basin (docs/studies/2026-12-22-optimiser-figures.md, "Optimiser figures").
constexpr double kCollisionWeight = 10.0, kRoadWeight = 10.0;

}  // namespace

Evaluation running_lower_bound(const RunMetrics& m, const ObjectiveSettings& s, double gravity_mps2) {
  // assess() adds weight_position * f_position >= 0 to this same sum.
  const double objective = s.weight_time * f_time(m) + s.weight_lateral * f_lateral(m, s, gravity_mps2);
  return {objective, kCollisionWeight * clearance_shortfall_m(m, s) + kRoadWeight * road_violation_m(m, s), false};
}

Evaluation shortfall_evaluation(const RunMetrics& m, const ObjectiveSettings& s, double gravity_mps2, double floor) {
  Evaluation e = running_lower_bound(m, s, gravity_mps2);
  e.violation += floor;
  return e;
}

std::array<double, success_constraint_count> success_constraints(const RunMetrics& m, const ObjectiveSettings& s) {
  return {s.clearance_margin_m - m.min_clearance_m,
          m.max_road_excess_m + s.road_margin_m,
          std::fabs(m.final_y_m) - s.settle_offset_m,
          std::fabs(m.final_lateral_speed_mps) - s.settle_lateral_speed_mps,
          10.0 * (std::fabs(m.final_psi_rad) - s.settle_heading_rad),  // 10 m/rad
          m.unresolved_m};
}

Assessment assess(const RunMetrics& m, const ObjectiveSettings& s, double gravity_mps2, double lane_width_m) {
  Assessment a;
  a.f_time = f_time(m);
  a.f_lateral = f_lateral(m, s, gravity_mps2);
  a.f_position = std::fabs(m.final_y_m) / lane_width_m;
  a.objective = s.weight_time * a.f_time + s.weight_lateral * a.f_lateral + s.weight_position * a.f_position;

  // Violations, each in metres (or metres per second): zero exactly on success.
  const auto [clearance_c, road_c, offset_c, lateral_speed_c, heading_c, unresolved_c] = success_constraints(m, s);
  const double clearance_short = std::max(0.0, clearance_c);
  const double road = std::max(0.0, road_c);
  const double offset = std::max(0.0, offset_c);
  const double lateral_speed = std::max(0.0, lateral_speed_c);
  const double heading = std::max(0.0, heading_c);
  const double unresolved = std::max(0.0, unresolved_c);
  a.violation = kCollisionWeight * clearance_short + kRoadWeight * road + offset + lateral_speed + heading + unresolved;

  if (clearance_short > 0.0)
    a.outcome = Outcome::collision;
  else if (road > 0.0)
    a.outcome = Outcome::off_road;
  else if (unresolved > 0.0)
    a.outcome = Outcome::unresolved;
  else if (offset + lateral_speed + heading > 0.0)
    a.outcome = Outcome::not_settled;
  else
    a.outcome = Outcome::success;

  // The thesis's flags (its table 3.2): contact or excursion graded by size,
  // and the end lateral speed.
  const bool touched = m.min_clearance_m < 0.0;
  const bool large =
      (touched && m.max_overlap_area_m2 > s.thesis_small_overlap_m2) || m.max_road_excess_m > s.thesis_far_off_road_m;
  const bool small = touched || m.max_road_excess_m > 0.0;
  const bool moving = std::fabs(m.final_lateral_speed_mps) > s.settle_lateral_speed_mps;
  a.thesis_flag = large ? 4 : small && moving ? 3 : small ? 1 : moving ? 2 : 0;
  const double penalty[] = {1.0, s.thesis_penalties[0], s.thesis_penalties[1], s.thesis_penalties[2], 1.0};
  a.thesis_objective = a.objective * penalty[a.thesis_flag];

  if (s.kind == ObjectiveKind::feasibility)
    a.evaluation = {a.objective, a.violation, false};
  else
    a.evaluation = {a.thesis_objective, 0.0, a.thesis_flag == 4};
  return a;
}

}  // namespace swerve
