#include "generator/manoeuvre/case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "generator/util/error.hpp"
#include "generator/util/random.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve {

void validate(const CaseSpec& c) {
  const double kmh = c.speed_mps * 3.6;
  if (!(kmh >= 1.0 - 1e-9 && kmh <= 250.0 + 1e-9))
    throw InputError(fmt::format("speed_kmh: must be between 1 and 250 (got {:g})", kmh));
  const Obstacle& o = c.obstacle;
  if (!(o.gap_m > 0.0)) throw InputError(fmt::format("gap_m: must be > 0 (got {:g})", o.gap_m));
  if (!(o.speed_mps >= 0.0))
    throw InputError(fmt::format("obstacle_speed_kmh: must be >= 0 (got {:g})", o.speed_mps * 3.6));
  if (!(o.decel_mps2 >= 0.0))
    throw InputError(fmt::format("obstacle_decel_mps2: must be >= 0 (got {:g})", o.decel_mps2));
  if (!(o.length_m > 0.0 && o.width_m > 0.0))
    throw InputError(fmt::format("obstacle size must be > 0 (got {:g} m x {:g} m)", o.length_m, o.width_m));
  if (!std::isfinite(predicted_collision_time_s(c)))
    throw InputError(fmt::format("obstacle_speed_kmh: the obstacle ({:g} km/h) is not slower than the car ({:g} km/h) "
                                 "and does not brake, so the gap never closes",
                                 o.speed_mps * 3.6, kmh));
}

double predicted_collision_time_s(const CaseSpec& c) {
  const Obstacle& o = c.obstacle;
  const double v = c.speed_mps;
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
  const double closing = std::max(1.0, c.speed_mps - obstacle_speed_mps(c.obstacle, predicted_collision_time_s(c)));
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
  const double t_settle = std::max(1.5, lateral_time_constants_s(4.0, c.speed_mps, tyre, g));
  return std::clamp(t_reach + t_pass + t_return + t_settle + cfg.actuators.delay_s, 3.0, 40.0);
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
  in.v0_mps = c.speed_mps;
  in.v_obj_mps = c.obstacle.speed_mps;
  in.a_obj_mps2 = c.obstacle.decel_mps2;
  in.mu = cfg.surfaces.tyre(c.surface, cfg.switches).D;
  in.gravity_mps2 = cfg.vehicle.gravity_mps2;
  in.s_m = passing_shift(c, cfg, clearance_margin_m).shift_m;
  in.delay_s = cfg.actuators.delay_s;
  return limits_for(in);
}

std::uint64_t case_seed(std::uint64_t base_seed, const CaseSpec& c) {
  const double values[] = {c.speed_mps,           static_cast<double>(c.surface), c.obstacle.gap_m,
                           c.obstacle.length_m,   c.obstacle.width_m,             c.obstacle.lateral_offset_m,
                           c.obstacle.speed_mps,  c.obstacle.decel_mps2};
  return derive_seed(base_seed, values);
}

}  // namespace swerve
