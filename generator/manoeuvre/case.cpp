#include "generator/manoeuvre/case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generator/util/error.hpp"
#include "generator/util/random.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve {

namespace {
void validate_start(const StartState& st) {
  const State& x = st.vehicle.state;
  const AccruedMetrics& a = st.accrued;
  auto need = [](bool ok, std::string_view key, double v) {
    if (!ok) throw InputError(fmt::format("start.{}: out of range (got {:g})", key, v));
  };
  need(std::isfinite(x.y_m) && std::fabs(x.y_m) < 100.0, "y_m", x.y_m);
  need(std::isfinite(x.psi_rad) && std::fabs(x.psi_rad) < 0.5 * std::numbers::pi, "psi_rad", x.psi_rad);
  need(x.vx_mps >= stop_speed_mps && x.vx_mps <= 250.0 / 3.6, "vx_mps", x.vx_mps);
  need(std::isfinite(x.vy_mps) && std::fabs(x.vy_mps) < 50.0, "vy_mps", x.vy_mps);
  need(std::isfinite(x.r_radps) && std::fabs(x.r_radps) < 10.0, "r_radps", x.r_radps);
  need(std::isfinite(st.vehicle.applied.steer_rad) && std::fabs(st.vehicle.applied.steer_rad) < 1.0, "steer_rad",
       st.vehicle.applied.steer_rad);
  need(std::isfinite(st.vehicle.applied.brake_n) && st.vehicle.applied.brake_n >= 0.0, "brake_n",
       st.vehicle.applied.brake_n);
  need(a.elapsed_s >= 0.0 && a.elapsed_s <= 120.0, "elapsed_s", a.elapsed_s);
  need(!std::isnan(a.min_clearance_m), "min_clearance_m", a.min_clearance_m);
  need(a.max_overlap_area_m2 >= 0.0 && std::isfinite(a.max_overlap_area_m2), "max_overlap_area_m2",
       a.max_overlap_area_m2);
  need(!std::isnan(a.max_road_excess_m), "max_road_excess_m", a.max_road_excess_m);
  need(a.peak_ay_mps2 >= 0.0 && std::isfinite(a.peak_ay_mps2), "peak_ay_mps2", a.peak_ay_mps2);
  need(a.peak_beta_rad >= 0.0 && std::isfinite(a.peak_beta_rad), "peak_beta_rad", a.peak_beta_rad);
  need(a.time_other_lane_s >= 0.0 && a.time_other_lane_s <= a.elapsed_s + 1e-9, "time_other_lane_s",
       a.time_other_lane_s);
}
}  // namespace

void validate(const CaseSpec& c) {
  const double kmh = c.speed_mps * 3.6;
  if (!(kmh >= 1.0 - 1e-9 && kmh <= 250.0 + 1e-9))
    throw InputError(fmt::format("speed_kmh: must be between 1 and 250 (got {:g})", kmh));
  const Obstacle& o = c.obstacle;
  if (c.start) {
    if (!(std::isfinite(o.gap_m) && std::fabs(o.gap_m) < 1000.0))
      throw InputError(fmt::format("gap_m: must be finite (got {:g})", o.gap_m));
  } else if (!(o.gap_m > 0.0)) {
    throw InputError(fmt::format("gap_m: must be > 0 (got {:g})", o.gap_m));
  }
  if (!(o.speed_mps >= 0.0))
    throw InputError(fmt::format("obstacle_speed_kmh: must be >= 0 (got {:g})", o.speed_mps * 3.6));
  if (!(o.decel_mps2 >= 0.0))
    throw InputError(fmt::format("obstacle_decel_mps2: must be >= 0 (got {:g})", o.decel_mps2));
  if (!(o.length_m > 0.0 && o.width_m > 0.0))
    throw InputError(fmt::format("obstacle size must be > 0 (got {:g} m x {:g} m)", o.length_m, o.width_m));
  if (c.start) {
    validate_start(*c.start);
    return;
  }
  if (!std::isfinite(predicted_collision_time_s(c)))
    throw InputError(
        fmt::format("obstacle_speed_kmh: the obstacle ({:g} km/h) is not slower than the car ({:g} km/h) "
                    "and does not brake, so the gap never closes",
                    o.speed_mps * 3.6, kmh));
}

CaseSpec case_from(const CaseSpec& c, const Simulator& sim, const RunMetrics& so_far) {
  const double t = sim.time_s();
  const double elapsed = c.accrued().elapsed_s + t;
  CaseSpec next = c;
  State ego = sim.state();
  next.obstacle.gap_m = c.obstacle.gap_m + obstacle_travel_m(c.obstacle, t) - ego.x_m;
  next.obstacle.speed_mps = obstacle_speed_mps(c.obstacle, t);
  if (next.obstacle.speed_mps <= 0.0) next.obstacle.decel_mps2 = 0.0;
  ego.x_m = 0.0;
  next.start = StartState{{ego, sim.applied()}, accrued_metrics(so_far, elapsed)};
  return next;
}

double predicted_collision_time_s(const CaseSpec& c) {
  const Obstacle& o = c.obstacle;
  const double v = c.current_speed_mps();
  if (o.gap_m <= 0.0) return 0.0;
  if (o.decel_mps2 <= 0.0) return v > o.speed_mps ? o.gap_m / (v - o.speed_mps) : INFINITY;
  // gap + v_o t - a t^2 / 2 = v t while the obstacle moves, then it stands.
  const double t_stop = o.speed_mps / o.decel_mps2;
  const double rel = v - o.speed_mps;  // closing speed at t = 0
  // a/2 t^2 + rel t - gap = 0
  const double t = (-rel + std::sqrt(rel * rel + 2.0 * o.decel_mps2 * o.gap_m)) / o.decel_mps2;
  if (t <= t_stop) return t;
  return (o.gap_m + obstacle_travel_m(o, t_stop)) / v;
}

double passing_time_s(const CaseSpec& c, const VehicleConfig& cfg) {
  const double closing =
      std::max(1.0, c.current_speed_mps() - obstacle_speed_mps(c.obstacle, predicted_collision_time_s(c)));
  return (cfg.vehicle.body_length_m() + c.obstacle.length_m) / closing;
}

double estimate_horizon_s(const CaseSpec& c, const VehicleConfig& cfg) {
  const TyreParams tyre = cfg.surfaces.tyre(c.surface, cfg.switches);
  const double mu = tyre.D, g = cfg.vehicle.gravity_mps2;
  const double t_reach = predicted_collision_time_s(c);
  const double t_pass = passing_time_s(c, cfg);
  // Back across a lane width at half the friction limit: the lateral speed
  // of the swerve must be reversed and then brought to zero, two half lane
  // changes of 2 sqrt(w / a) each.
  const double t_return = 4.0 * std::sqrt(Road{}.lane_width_m / (0.5 * mu * g));
  const double t_settle = std::max(1.5, lateral_time_constants_s(4.0, c.current_speed_mps(), tyre, g));
  // The lags delay every response by about their time constant.
  const ActuatorLimits& a = cfg.actuators;
  return std::clamp(
      t_reach + t_pass + t_return + t_settle + a.delay_s + a.brake_time_constant_s + a.steer_time_constant_s, 3.0,
      40.0);
}

PassingShift passing_shift(const CaseSpec& c, const VehicleConfig& cfg, double clearance_margin_m) {
  const Road road = c.scenario().road;
  const double car_w = cfg.vehicle.body_width_m;
  const double start_y = ego_lane_centre_y_m(road);
  const double centre_y = start_y + c.obstacle.lateral_offset_m;
  // Car centre positions that just clear the obstacle by the margin on each side.
  const double half = 0.5 * car_w + 0.5 * c.obstacle.width_m + clearance_margin_m;
  const double left_y = centre_y + half, right_y = centre_y - half;
  const PassingShift left{PassSide::left, std::max(0.0, left_y - start_y)};
  const PassingShift right{PassSide::right, std::max(0.0, start_y - right_y)};
  // A zero shift keeps the car where it starts, on the road.
  const bool left_fits = left.shift_m == 0.0 || left_y + 0.5 * car_w <= road.left_edge_y_m;
  const bool right_fits = right.shift_m == 0.0 || right_y - 0.5 * car_w >= road.right_edge_y_m;
  if (left_fits != right_fits) return left_fits ? left : right;
  return right.shift_m < left.shift_m ? right : left;
}

Limits case_limits(const CaseSpec& c, const VehicleConfig& cfg, double clearance_margin_m) {
  LimitInputs in;
  in.v0_mps = c.current_speed_mps();
  in.v_obj_mps = c.obstacle.speed_mps;
  in.a_obj_mps2 = c.obstacle.decel_mps2;
  in.mu = cfg.surfaces.tyre(c.surface, cfg.switches).D;
  in.gravity_mps2 = cfg.vehicle.gravity_mps2;
  in.s_m = passing_shift(c, cfg, clearance_margin_m).shift_m;
  in.delay_s = cfg.actuators.delay_s;
  return limits_for(in);
}

std::uint64_t case_seed(std::uint64_t base_seed, const CaseSpec& c) {
  const double values[] = {
      c.speed_mps,        static_cast<double>(c.surface), c.obstacle.gap_m,     c.obstacle.length_m,
      c.obstacle.width_m, c.obstacle.lateral_offset_m,    c.obstacle.speed_mps, c.obstacle.decel_mps2};
  if (!c.start) return derive_seed(base_seed, values);
  const State& x = c.start->vehicle.state;
  const Input& u = c.start->vehicle.applied;
  const AccruedMetrics& a = c.start->accrued;
  const double start[] = {x.y_m,
                          x.psi_rad,
                          x.vx_mps,
                          x.vy_mps,
                          x.r_radps,
                          u.steer_rad,
                          u.brake_n,
                          a.elapsed_s,
                          a.min_clearance_m,
                          a.max_overlap_area_m2,
                          a.max_road_excess_m,
                          a.peak_ay_mps2,
                          a.peak_beta_rad,
                          a.time_other_lane_s};
  return derive_seed(derive_seed(base_seed, values), start);
}

}  // namespace swerve
