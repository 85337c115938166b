#include "fuzzy/features.hpp"

#include <algorithm>
#include <cmath>

namespace swerve::fuzzy {

std::string_view to_string(Side side) noexcept { return side == Side::left ? "left" : "right"; }

SensedObstacle sense_obstacle(const Scenario& scenario, const VehicleParams& vehicle, double t_s) {
  if (!scenario.obstacle) return {};
  const Obstacle& o = *scenario.obstacle;
  const Rect r = obstacle_rect(o, vehicle, scenario.road, t_s);
  return {true, r.centre_x_m - r.half_length_m, r.centre_y_m, 2.0 * r.half_width_m, obstacle_speed_mps(o, t_s)};
}

Features features(const State& ego, const SensedObstacle& obstacle, const Road& road, const VehicleParams& vehicle,
                  double friction, Side side) {
  const double sign = side_sign(side), lane_y = ego_lane_centre_y_m(road);
  const double c = std::cos(ego.psi_rad), s = std::sin(ego.psi_rad);
  const double dx_dt = ego.vx_mps * c - ego.vy_mps * s, dy_dt = ego.vx_mps * s + ego.vy_mps * c;
  Features f{};
  f[0] = obstacle.present ? obstacle.rear_x_m - (ego.x_m + vehicle.cg_to_front_bumper_m()) : no_obstacle_gap_m;
  f[1] = dx_dt - (obstacle.present ? obstacle.speed_mps : 0.0);
  f[2] = sign * (ego.y_m - lane_y);
  f[3] = sign * ego.psi_rad;
  f[4] = sign * dy_dt;
  f[5] = ego.vx_mps;
  f[6] = friction;
  f[7] = obstacle.present ? sign * (obstacle.centre_y_m - lane_y) : 0.0;
  return f;
}

Side evasion_side(const Scenario& scenario, const VehicleParams& vehicle) {
  const SensedObstacle o = sense_obstacle(scenario, vehicle, 0.0);
  if (!o.present) return Side::left;
  const double left_m = scenario.road.left_edge_y_m - (o.centre_y_m + 0.5 * o.width_m);
  const double right_m = (o.centre_y_m - 0.5 * o.width_m) - scenario.road.right_edge_y_m;
  return left_m >= right_m ? Side::left : Side::right;
}

Input to_input(double steer_normalised_rad, double brake_n, Side side) {
  return {side_sign(side) * steer_normalised_rad, std::max(0.0, brake_n)};
}

}  // namespace swerve::fuzzy
