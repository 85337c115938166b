#include "fuzzy/controller/features.hpp"

#include <algorithm>
#include <cmath>

namespace swerve::fuzzy {

namespace {

// What clear_ratio asks to clear: the body's near side at the front axle
// rather than abreast of the CG. A car already heading away from the obstacle
// carries that point sideways ahead of its CG (l_f sin psi), and it meets the
// obstacle's rear before the CG does; counting the CG alone over-clears by
// about l_f psi and passes with more lateral speed than the road's width can
// take out, so a tight swerve leaves the road on the far side. The front axle
// and not the bumper, because the car keeps moving sideways while the rest of
// its side passes the corner: aimed at the bumper, the rear swings into the
// obstacle (docs/studies/2026-12-22-controller-figures.md, "The cascade controller").
double near_side_clearance_m(double clearance_needed_m, double heading_rad, const VehicleParams& v) {
  return clearance_needed_m - v.cg_to_front_axle_m * std::sin(heading_rad) +
         0.5 * v.body_width_m * (std::cos(heading_rad) - 1.0);
}

}  // namespace

std::string_view to_string(Side side) noexcept { return side == Side::left ? "left" : "right"; }

Features features(const State& ego, const SensedObstacle& obstacle, const Road& road, const VehicleParams& vehicle,
                  const TyreParams& tyre, Side side, const BrakeBuildUp& brake) {
  const double friction = tyre.D;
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

  const double margin = feature_clearance_margin_m, gap = f[0], closing = f[1];
  const double mu_g = std::max(friction, 1e-3) * vehicle.gravity_mps2;
  // Braking: needed deceleration over mu g.
  const double no_room_mps2 = brake_ratio_cap * friction * vehicle.gravity_mps2;
  // Shedding `speed` within `room`, less what the brake's build-up costs: at the cap where nothing is left.
  const auto stop_within = [&](double speed, double room) {
    const double lagged = room - build_up_loss_m(speed, mu_g, brake);
    return lagged > 0.0 ? speed * speed / (2.0 * lagged) : no_room_mps2;
  };
  double need_mps2 = 0.0;
  if (obstacle.present && gap <= margin) {
    need_mps2 = no_room_mps2;
  } else if (obstacle.present && closing > 0.0) {
    const double room = gap - margin;
    need_mps2 = stop_within(closing, room);
    if (obstacle.decel_mps2 > 0.0) {  // the obstacle stops too: the ego must stop within its stopping point
      const double v = std::max(0.0, dx_dt);
      const double ob_stop_m = obstacle.speed_mps * obstacle.speed_mps / (2.0 * obstacle.decel_mps2);
      need_mps2 = std::max(need_mps2, stop_within(v, room + ob_stop_m));
    }
  }
  f[8] = std::min(brake_ratio_cap, need_mps2 / mu_g);
  f[9] = !obstacle.present || closing <= 0.0 ? time_to_collision_cap_s
                                             : std::clamp(gap / closing, 0.0, time_to_collision_cap_s);
  // Across the road, side-normalised (+ towards the evasion side).
  const double half_w = 0.5 * vehicle.body_width_m;
  const double y_n = f[2];
  const double ob_far_edge = f[7] + 0.5 * obstacle.width_m;  // the obstacle's edge on the evasion side
  f[10] = obstacle.present ? ob_far_edge + margin + half_w - y_n : -y_n;
  double phase = 2.0;
  if (obstacle.present) {
    const double rear_gap = obstacle.rear_x_m + obstacle.length_m + margin - (ego.x_m - vehicle.cg_to_rear_bumper_m());
    phase = gap > 0.0 ? 0.0 : rear_gap > 0.0 ? 1.0 : 2.0;
  }
  f[11] = phase;
  // The evasion side's road edge, side-normalised, and the free corridor's middle.
  const double edge_n = side == Side::left ? road.left_edge_y_m - lane_y : lane_y - road.right_edge_y_m;
  const double target = phase < 2.0 ? 0.5 * (ob_far_edge + edge_n) : 0.0;
  f[12] = target - y_n;
  const double u = f[4];
  double clear = -brake_ratio_cap;
  if (obstacle.present && phase == 1.0 && f[10] > 0.0) {
    clear = brake_ratio_cap;
  } else if (obstacle.present && phase == 0.0 && closing > 0.0) {
    const double t = gap / closing;
    clear = 2.0 * (near_side_clearance_m(f[10], f[3], vehicle) - u * t) / (t * t * mu_g);
  }
  f[13] = std::clamp(clear, -brake_ratio_cap, brake_ratio_cap);
  const double reaction_s =
      stopping_reaction_s + lateral_time_constants_s(stopping_time_constants, ego.vx_mps, tyre, vehicle.gravity_mps2);
  f[14] = f[12] - u * (reaction_s + std::fabs(u) / (2.0 * stopping_friction_share * mu_g));
  f[15] = turn_ratio(ego.vx_mps, ego.r_radps, friction, vehicle.gravity_mps2, side);
  return f;
}

double build_up_loss_m(double speed_mps, double decel_mps2, const BrakeBuildUp& brake) {
  const double L = brake.left_s;  // >= 0; 0 without a build-up
  return std::max(0.0, L * (speed_mps - decel_mps2 * (brake.time_constant_s - 0.5 * L)));
}

double turn_ratio(double vx_mps, double r_radps, double friction, double gravity_mps2, Side side) {
  return side_sign(side) * vx_mps * r_radps / (std::max(friction, 1e-3) * gravity_mps2);
}

OutputScales output_scales(double speed_mps, double friction, double slip_90_rad, const VehicleParams& v) {
  const double speed = std::max(speed_mps, 1.0);
  return {std::min(steer_scale_cap_rad, v.wheelbase_m() * friction * v.gravity_mps2 / (speed * speed) + slip_90_rad),
          friction * v.mass_kg * v.gravity_mps2};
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
