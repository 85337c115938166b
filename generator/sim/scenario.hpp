#pragma once
// A case's world: the road, the obstacle and how it moves (docs/method.md §2).
#include <algorithm>
#include <optional>

#include "generator/geometry/rect.hpp"
#include "generator/geometry/road.hpp"
#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"

namespace swerve {

// An axis-aligned obstacle ahead in the ego lane: a stopped car by default, or
// one moving along +x at constant speed, or a lead car braking to a stop.
struct Obstacle {
  double gap_m = 50.0;  // ego front bumper to obstacle rear at t = 0
  double length_m = 4.5;
  double width_m = 1.8;
  double lateral_offset_m = 0.0;  // centre's offset from the ego lane centre, + to the left
  double speed_mps = 0.0;
  double decel_mps2 = 0.0;  // >= 0; the obstacle brakes at this rate until it stops
};

// Distance the obstacle has moved by time t.
inline double obstacle_travel_m(const Obstacle& o, double t_s) {
  if (o.decel_mps2 <= 0.0) return o.speed_mps * t_s;
  const double t_stop = o.speed_mps / o.decel_mps2, t = std::min(t_s, t_stop);
  return o.speed_mps * t - 0.5 * o.decel_mps2 * t * t;
}

inline double obstacle_speed_mps(const Obstacle& o, double t_s) {
  return o.decel_mps2 <= 0.0 ? o.speed_mps : std::max(0.0, o.speed_mps - o.decel_mps2 * t_s);
}

// The ego CG starts at x = 0 in the middle of its lane.
inline Rect obstacle_rect(const Obstacle& o, const VehicleParams& v, const Road& road, double t_s) {
  const double rear_x = v.cg_to_front_bumper_m() + o.gap_m + obstacle_travel_m(o, t_s);
  return {rear_x + 0.5 * o.length_m, ego_lane_centre_y_m(road) + o.lateral_offset_m, 0.5 * o.length_m, 0.5 * o.width_m,
          0.0};
}

// `yaw` holds the heading's cosine and sine.
inline Rect car_rect(const State& s, const HeadingTrig& yaw, const VehicleParams& v) {
  return body_rect(s.x_m, s.y_m, s.psi_rad, yaw, v.cg_to_front_bumper_m(), v.cg_to_rear_bumper_m(), v.body_width_m);
}
inline Rect car_rect(const State& s, const VehicleParams& v) { return car_rect(s, heading_trig(s.psi_rad), v); }

// A car that does not start straight in the middle of its lane at the
// scenario's speed: mid-manoeuvre, with what its actuators hold at the road
// wheels. Its x_m is 0 (the obstacle's gap is measured from there), its y_m
// from the ego lane centre.
struct VehicleStart {
  State state;
  Input applied;
};

// Where a car starts unless told otherwise: straight in its lane centre at
// `speed_mps`, nothing on the steer or the brake.
inline VehicleStart lane_start(double speed_mps) { return {State{0.0, 0.0, 0.0, speed_mps, 0.0, 0.0}, Input{}}; }

struct Scenario {
  // The speed the car cruises at (its drive force holds it) and starts at,
  // unless `start` says otherwise.
  double speed_mps = 50.0 / 3.6;
  Surface surface = Surface::dry;
  std::optional<Obstacle> obstacle;
  Road road;
  std::optional<VehicleStart> start;
};

}  // namespace swerve
