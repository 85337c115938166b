#pragma once
// The outputs of a run: one Sample per output instant, and the one table of
// column names, units and meanings that every writer (CSV, HDF5, datasets) uses.
#include <array>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

namespace swerve {

struct Sample {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double t_s = 0, x_m = 0, y_m = 0, psi_rad = 0, vx_mps = 0, vy_mps = 0, r_radps = 0;
  double steer_rad = 0, brake_n = 0;
  double alpha_f_rad = 0, alpha_r_rad = 0;
  double fx_f_n = 0, fx_r_n = 0, fy_f_n = 0, fy_r_n = 0, fz_f_n = 0, fz_r_n = 0;
  double ax_mps2 = 0, ay_mps2 = 0, beta_rad = 0;
  double road_excess_m = 0;
  // Only with an obstacle (NaN otherwise).
  double obstacle_x_m = nan, clearance_m = nan, overlap_area_m2 = nan;
};

struct SampleColumn {
  std::string_view name;
  std::string_view unit;
  std::string_view description;
  double Sample::*member;
  bool obstacle_only = false;
};

inline constexpr std::array<SampleColumn, 24> sample_columns{{
    {"t_s", "s", "time", &Sample::t_s},
    {"x_m", "m", "CG position along the road", &Sample::x_m},
    {"y_m", "m", "CG position across the road, + left, 0 = ego lane centre", &Sample::y_m},
    {"psi_rad", "rad", "yaw angle", &Sample::psi_rad},
    {"vx_mps", "m/s", "body-frame longitudinal speed", &Sample::vx_mps},
    {"vy_mps", "m/s", "body-frame lateral speed", &Sample::vy_mps},
    {"r_radps", "rad/s", "yaw rate", &Sample::r_radps},
    {"steer_rad", "rad", "road-wheel steer angle after actuator limits", &Sample::steer_rad},
    {"brake_n", "N", "total brake force demand after actuator limits", &Sample::brake_n},
    {"alpha_f_rad", "rad", "front slip angle", &Sample::alpha_f_rad},
    {"alpha_r_rad", "rad", "rear slip angle", &Sample::alpha_r_rad},
    {"fx_f_n", "N", "front axle longitudinal force", &Sample::fx_f_n},
    {"fx_r_n", "N", "rear axle longitudinal force", &Sample::fx_r_n},
    {"fy_f_n", "N", "front axle lateral force", &Sample::fy_f_n},
    {"fy_r_n", "N", "rear axle lateral force", &Sample::fy_r_n},
    {"fz_f_n", "N", "front axle load", &Sample::fz_f_n},
    {"fz_r_n", "N", "rear axle load", &Sample::fz_r_n},
    {"ax_mps2", "m/s^2", "body-frame longitudinal acceleration", &Sample::ax_mps2},
    {"ay_mps2", "m/s^2", "body-frame lateral acceleration", &Sample::ay_mps2},
    {"beta_rad", "rad", "body slip angle atan2(vy, vx)", &Sample::beta_rad},
    {"road_excess_m", "m", "largest distance of a body corner beyond a road edge (< 0: inside)",
     &Sample::road_excess_m},
    {"obstacle_x_m", "m", "obstacle centre position along the road", &Sample::obstacle_x_m, true},
    {"clearance_m", "m", "signed distance car-obstacle (< 0: penetration depth)", &Sample::clearance_m, true},
    {"overlap_area_m2", "m^2", "overlap area of car and obstacle", &Sample::overlap_area_m2, true},
}};

struct Trajectory {
  std::vector<Sample> samples;
  bool stopped = false;
  double stop_time_s = std::numeric_limits<double>::quiet_NaN();
  bool has_obstacle = false;
};

}  // namespace swerve
