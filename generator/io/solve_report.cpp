#include "generator/io/solve_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace swerve {

namespace {
// JSON has no infinity: limits that do not exist are null.
nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }
}  // namespace

nlohmann::ordered_json solve_summary_json(const SolveResult& r) {
  const Obstacle& o = r.spec.obstacle;
  const RunMetrics& m = r.metrics;
  const Assessment& a = r.assessment;
  nlohmann::ordered_json j;
  j["case"] = {{"speed_kmh", r.spec.speed_mps * 3.6},
               {"surface", to_string(r.spec.surface)},
               {"gap_m", o.gap_m},
               {"obstacle_speed_kmh", o.speed_mps * 3.6},
               {"obstacle_decel_mps2", o.decel_mps2},
               {"obstacle_offset_m", o.lateral_offset_m},
               {"obstacle_length_m", o.length_m},
               {"obstacle_width_m", o.width_m}};
  if (const auto& st = r.spec.start) {
    const State& x = st->vehicle.state;
    j["case"]["start"] = {{"y_m", x.y_m},
                          {"psi_rad", x.psi_rad},
                          {"vx_mps", x.vx_mps},
                          {"vy_mps", x.vy_mps},
                          {"r_radps", x.r_radps},
                          {"steer_rad", st->vehicle.applied.steer_rad},
                          {"brake_n", st->vehicle.applied.brake_n},
                          {"elapsed_s", st->accrued.elapsed_s}};
  }
  j["outcome"] = to_string(a.outcome);
  j["success"] = a.outcome == Outcome::success;
  j["thesis_flag"] = a.thesis_flag;
  j["objective"] = a.objective;
  j["terms"] = {{"f_time", a.f_time}, {"f_lateral", a.f_lateral}, {"f_position", a.f_position}};
  j["thesis_objective"] = a.thesis_objective;
  j["violation"] = a.violation;
  j["min_clearance_m"] = number(m.min_clearance_m);
  j["max_overlap_area_m2"] = m.max_overlap_area_m2;
  j["max_road_excess_m"] = m.max_road_excess_m;
  j["peak_lateral_acceleration_mps2"] = m.peak_ay_mps2;
  j["peak_body_slip_deg"] = m.peak_beta_rad * 180.0 / M_PI;
  j["time_in_other_lane_s"] = m.time_other_lane_s;
  j["final_offset_m"] = m.final_y_m;
  j["final_lateral_speed_mps"] = m.final_lateral_speed_mps;
  j["stopped"] = m.stopped;
  j["horizon_s"] = r.horizon_s;
  j["predicted_collision_time_s"] = number(r.collision_time_s);
  j["limits"] = {{"braking_gap_m", number(r.limits.braking_gap_m)},
                 {"steering_gap_m", number(r.limits.steering_gap_m)},
                 {"lane_change_gap_m", number(r.limits.lane_change_gap_m)},
                 {"combined_gap_m", number(r.limits.combined_gap_m)},
                 {"gap_over_combined", number(gap_over_combined_limit(o.gap_m, r.limits))},
                 {"beyond_braking_limit", o.gap_m < r.limits.braking_gap_m},
                 {"below_combined_limit", o.gap_m < r.limits.combined_gap_m}};
  j["label_source"] = to_string(r.label_source);
  j["polished"] = r.polished;
  nlohmann::ordered_json baselines = nlohmann::ordered_json::object();
  for (const ReferenceJudgement& b : r.judged)
    if (b.source != LabelSource::search)
      baselines[std::string(to_string(b.source))] = {{"outcome", to_string(b.assessment.outcome)},
                                                     {"objective", b.assessment.objective}};
  j["baselines"] = baselines;
  j["evaluations"] = r.search.evaluations;
  j["baseline_evaluations"] = r.baseline_evaluations;
  j["polish_evaluations"] = r.polish_evaluations;
  j["generations"] = r.search.generations;
  j["stop_reason"] = to_string(r.search.stop);
  j["seed"] = r.seed;
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

std::string solve_summary_text(const SolveResult& r) {
  const Obstacle& o = r.spec.obstacle;
  const RunMetrics& m = r.metrics;
  const Assessment& a = r.assessment;
  const Limits& L = r.limits;
  std::string s;
  s += fmt::format("case      {:g} km/h on {}, gap {:g} m, obstacle {:g} km/h", r.spec.speed_mps * 3.6,
                   to_string(r.spec.surface), o.gap_m, o.speed_mps * 3.6);
  if (o.decel_mps2 > 0) s += fmt::format(" braking at {:g} m/s^2", o.decel_mps2);
  s += fmt::format("\noutcome   {} (thesis flag {})\n", to_string(a.outcome), a.thesis_flag);
  s += fmt::format("objective {:.4f} = time {:.4f}, lateral {:.4f}, position {:.4f} (weighted); violation {:.4f}\n",
                   a.objective, a.f_time, a.f_lateral, a.f_position, a.violation);
  s += fmt::format(
      "motion    min clearance {:.3f} m, peak lateral acceleration {:.2f} m/s^2, {:.2f} s in the "
      "other lane, end offset {:.3f} m{}\n",
      m.min_clearance_m, m.peak_ay_mps2, m.time_other_lane_s, m.final_y_m, m.stopped ? ", stopped" : "");
  s += fmt::format("limits    braking {:.1f} m, steering {:.1f} m, combined {:.1f} m: gap = {:.2f} x combined{}{}\n",
                   L.braking_gap_m, L.steering_gap_m, L.combined_gap_m, gap_over_combined_limit(o.gap_m, L),
                   o.gap_m < L.braking_gap_m ? ", beyond braking alone" : ", braking alone suffices",
                   o.gap_m < L.combined_gap_m ? ", BELOW the physical limit" : "");
  s += fmt::format("label     {}{}; baselines:", to_string(r.label_source), r.polished ? ", polished" : "");
  for (const ReferenceJudgement& b : r.judged)
    if (b.source != LabelSource::search)
      s += fmt::format(" {} {} ({:.4f})", to_string(b.source), to_string(b.assessment.outcome), b.assessment.objective);
  s += fmt::format(
      "\nsearch    {} evaluations, {} generations ({}), {} baseline and {} polish evaluations, horizon "
      "{:.2f} s, {:.2f} s wall\n",
      r.search.evaluations, r.search.generations, to_string(r.search.stop), r.baseline_evaluations,
      r.polish_evaluations, r.horizon_s, r.wall_time_s);
  return s;
}

}  // namespace swerve
