#pragma once
// What the fuzzy controller sees and commands: the features an on-board
// system senses at one instant (ego state from its own sensors, the obstacle
// from its radar/camera, the surface friction from an estimator) and the two
// actuator demands. Shared by `swerve fit` (training samples from solved
// trajectories) and `swerve replay` (closed loop), so both compute the inputs
// the same way.
//
// No feature is the time since the start of a case: the time enters only
// through where the obstacle is and how fast it moves at that instant
// (sense_obstacle), which a sensor measures.
//
// Side symmetry: an evasion can go left or right, and averaging both would
// steer into the obstacle. Every sample is therefore normalised to a LEFT
// evasion: for a right evasion, y, heading, lateral speed, the obstacle's
// offset and the steer are mirrored (negated) about the ego lane centre. The
// rulebase only ever learns left evasions. In closed loop the side is chosen
// once, at t = 0, by evasion_side(): the side with the wider free corridor
// between the obstacle and the road edge, left on a tie (on this project's
// road, with the other lane on the left, that is always left unless the
// obstacle sits far to the left); the engine's outputs are mapped back by
// to_input(). Training takes a case's side from its solution instead
// (solution_side in fuzzy/training_set.hpp).
#include <array>
#include <cstddef>
#include <string_view>

#include "generator/geometry/road.hpp"
#include "generator/sim/scenario.hpp"
#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"

namespace swerve::fuzzy {

enum class Side { left, right };
std::string_view to_string(Side side) noexcept;

// The obstacle as a sensor reports it at one instant (ground frame).
struct SensedObstacle {
  bool present = false;
  double rear_x_m = 0.0;    // rear face position along the road
  double centre_y_m = 0.0;  // centre across the road
  double width_m = 0.0;
  double speed_mps = 0.0;   // along +x
};

// Where the scenario's obstacle is at time t (obstacle_rect, obstacle_speed_mps).
SensedObstacle sense_obstacle(const Scenario& scenario, const VehicleParams& vehicle, double t_s);

// The inputs of the rulebase, in this order (the FLL input variable names).
inline constexpr std::size_t feature_count = 8;
inline constexpr std::array<std::string_view, feature_count> feature_names{
    "gap_m",              // obstacle rear minus ego front bumper along the road; < 0 once alongside/past
    "closing_speed_mps",  // ego dX/dt minus obstacle speed (> 0: closing)
    "lateral_offset_m",   // ego CG y from the ego lane centre, side-normalised (+ towards the evasion side)
    "heading_rad",        // yaw relative to the road, side-normalised
    "lateral_speed_mps",  // dY/dt in the road frame, side-normalised
    "speed_mps",          // ego body-frame forward speed vx
    "friction",           // peak friction coefficient of the surface (Pacejka D)
    "obstacle_offset_m",  // obstacle centre y from the ego lane centre, side-normalised
};
inline constexpr std::array<std::string_view, feature_count> feature_units{"m", "m/s", "m", "rad", "m/s", "m/s", "1", "m"};

// The outputs, in this order: road-wheel steer towards the evasion side
// (side-normalised: > 0 steers towards it), total brake force demand.
inline constexpr std::size_t output_count = 2;
inline constexpr std::array<std::string_view, output_count> output_names{"steer_rad", "brake_n"};
inline constexpr std::array<std::string_view, output_count> output_units{"rad", "N"};

// Gap reported when there is no obstacle: far beyond any rule's range.
inline constexpr double no_obstacle_gap_m = 1000.0;

using Features = std::array<double, feature_count>;

// The features of one instant for an evasion to `side`.
Features features(const State& ego, const SensedObstacle& obstacle, const Road& road, const VehicleParams& vehicle,
                  double friction, Side side);

// The closed-loop side rule, decided once at t = 0 from the scenario: the
// side with the wider corridor between the obstacle and the road edge, left
// on ties; left when there is no obstacle.
Side evasion_side(const Scenario& scenario, const VehicleParams& vehicle);

// Engine outputs (side-normalised steer, brake) back to what the actuators
// get: steer un-mirrored for a right evasion, brake clamped at >= 0.
Input to_input(double steer_normalised_rad, double brake_n, Side side);

// Mirror factor of a side: +1 left, -1 right.
constexpr double side_sign(Side side) { return side == Side::left ? 1.0 : -1.0; }

}  // namespace swerve::fuzzy
