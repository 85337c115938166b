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
// (solution_side in fuzzy/learn/training_set.hpp).
#include <array>
#include <cstddef>
#include <string_view>

#include "generator/geometry/road.hpp"
#include "generator/replay/sensing.hpp"
#include "generator/sim/scenario.hpp"
#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve::fuzzy {

enum class Side { left, right };
std::string_view to_string(Side side) noexcept;

// The obstacle as the car senses it: SensedObstacle and the true
// sense_obstacle() are in generator/replay/sensing.hpp.

// The inputs a rulebase may use, in this order (the FLL input variable
// names; a rulebase uses any subset, `swerve fit --inputs` picks it). The
// first eight are the raw sensed state; the last five fold the physics of
// the decision into one number each, so that few rules can say it:
//  - brake_ratio: the deceleration needed to stop (or fall back to the
//    obstacle's speed) short of the obstacle by the clearance margin, over
//    the tyres' mu g: below 1 braking alone suffices, above it the car must
//    steer. Against a braking obstacle the larger of the relative-speed
//    answer and the "both stop" answer (the obstacle's stopping distance
//    added to the gap). Capped at brake_ratio_cap once the front is within
//    the margin of the obstacle's rear (braking can no longer help). With a
//    brake that builds up with a time constant tau from a share s of full
//    braking, the room is taken less what the build-up costs full braking
//    (build_up_loss_m: the closing over L = (1 - s) tau, less a L (tau - L/2)
//    for what the brake already does meanwhile; with the ego's own speed where
//    the obstacle stops).
//  - time_to_collision_s: gap over closing speed, 0 once alongside, capped.
//  - clearance_needed_m: how far the car's body must still move towards the
//    evasion side for its near side to clear the obstacle's far edge by the
//    margin (< 0: it is clear).
//  - phase: 0 before the obstacle (front behind its rear), 1 alongside, 2
//    past (rear ahead of its front by the margin): the moment the target
//    lane switches back.
//  - lateral_error_m: target minus CG y, side-normalised; the target is the
//    middle of the free corridor between the obstacle and the road edge on
//    the evasion side until the car is past, then the ego lane centre.
//  - clear_ratio: the constant lateral acceleration, over mu g, that still
//    brings the body's near side, at the front axle, to the obstacle's far
//    edge + margin by the time the front reaches the obstacle, given the
//    lateral speed the car already has: 2 (c - u t) / (t^2 mu g), t the time
//    to collision, c = clearance_needed_m - l_f sin(psi) + (w/2)(cos(psi) - 1)
//    (the heading carries the axle's side out ahead of the CG's). The sideways twin of
//    brake_ratio, and signed: < 0 the car may even drift back that hard and
//    still clear, so a controller knows how much of its swerve it may already
//    take back. Before the obstacle only; alongside it brake_ratio_cap while not clear, and -brake_ratio_cap
//    (no constraint) once clear or past.
//  - stopping_error_m: the lateral error left if the car stopped its
//    sideways motion from now on: e - u (t_r + |u| / (2 a)), e the lateral
//    error, u the lateral speed (side-normalised), a = stopping_friction_share
//    of mu g, and t_r the time the car takes to answer the steer,
//    stopping_reaction_s plus stopping_time_constants of its yaw and
//    side-slip time constant v / (g B C D) (lateral_time_constants_s: 0.15 s
//    on dry at 100 km/h, 0.9 s on snow): the switching line of a
//    time-optimal double integrator, with the car's lag. > 0: keep moving
//    towards the target; < 0: start taking the lateral speed out now, or
//    overshoot it (towards the road edge, or across the lane on the return).
//  - turn_ratio: v r / (mu g), side-normalised: the lateral acceleration the
//    yaw rate r means at speed v, over mu g. What the car is doing now against
//    what the other two ask of it (the inner loop of a steer law); beyond 1
//    the yaw outruns what the tyres can hold, the start of a spin.
inline constexpr std::size_t feature_count = 16;
inline constexpr std::array<std::string_view, feature_count> feature_names{
    "gap_m",                // obstacle rear minus ego front bumper along the road; < 0 once alongside/past
    "closing_speed_mps",    // ego dX/dt minus obstacle speed (> 0: closing)
    "lateral_offset_m",     // ego CG y from the ego lane centre, side-normalised (+ towards the evasion side)
    "heading_rad",          // yaw relative to the road, side-normalised
    "lateral_speed_mps",    // dY/dt in the road frame, side-normalised
    "speed_mps",            // ego body-frame forward speed vx
    "friction",             // peak friction coefficient of the surface (Pacejka D)
    "obstacle_offset_m",    // obstacle centre y from the ego lane centre, side-normalised
    "brake_ratio",          // needed deceleration / (mu g)
    "time_to_collision_s",  // gap / closing speed
    "clearance_needed_m",   // lateral distance still to move to clear the obstacle's edge + margin
    "phase",                // 0 before, 1 alongside, 2 past the obstacle
    "lateral_error_m",      // target y minus y: free corridor's middle until past, then the ego lane
    "clear_ratio",          // lateral acceleration needed to clear the obstacle's edge in time / (mu g)
    "stopping_error_m",     // lateral error left after stopping the sideways motion at a share of mu g
    "turn_ratio",           // v r / (mu g), side-normalised
};
inline constexpr std::array<std::string_view, feature_count> feature_units{
    "m", "m/s", "m", "rad", "m/s", "m/s", "1", "m", "1", "s", "m", "1", "m", "1", "m", "1"};

// The index of a feature by name; feature_count if there is none.
constexpr std::size_t feature_index(std::string_view name) {
  std::size_t k = 0;
  while (k < feature_count && feature_names[k] != name) ++k;
  return k;
}

// The eight raw features (the first eight of feature_names), without the
// physical ones (the tests fit rulebases on them).
inline constexpr std::size_t raw_feature_count = 8;

// Success needs this clearance (ObjectiveSettings' default margin); the
// physical features measure distances to the obstacle grown by it.
inline constexpr double feature_clearance_margin_m = 0.2;
inline constexpr double brake_ratio_cap = 3.0;
inline constexpr double time_to_collision_cap_s = 10.0;
// stopping_error_m's stop: at a fifth of mu g, after the car's reaction. So
// cautious because the stop must also turn the car back straight, and on
// snow and ice a sliding car answers late (docs/studies/2026-12-22-controller-figures.md, "Closed-loop attempts").
inline constexpr double stopping_friction_share = 0.2;
inline constexpr double stopping_reaction_s = 0.2;
inline constexpr double stopping_time_constants = 3.0;

// The outputs, in this order: road-wheel steer towards the evasion side
// (side-normalised: > 0 steers towards it), total brake force demand.
inline constexpr std::size_t output_count = 2;
inline constexpr std::array<std::string_view, output_count> output_names{"steer_rad", "brake_n"};
inline constexpr std::array<std::string_view, output_count> output_units{"rad", "N"};

// The same outputs normalised by what the physics allows at this speed and
// surface (output_scales), so one rule means the same manoeuvre at 50 and at
// 130 km/h, on dry and on snow. A steer fraction of 1 is the road-wheel angle
// of a neutral-steer car cornering at the friction limit, L mu g / v^2, plus
// the slip angle at which the tyre gives 90% of its peak force, capped at
// steer_scale_cap_rad, the default actuator's 15 degrees: on snow and ice
// the slip angle is most of the steer. That is the friction-limit angle
// times 1, not the span the optimiser searches, which takes it times
// SolveSettings::steer_amplitude_factor (1.5 by default). A brake fraction
// of 1 is the force that decelerates the car at mu g.
inline constexpr std::array<std::string_view, output_count> fraction_output_names{"steer_fraction", "brake_fraction"};
inline constexpr double steer_scale_cap_rad = 15.0 * 3.14159265358979323846 / 180.0;

struct OutputScales {
  double steer_rad = 1.0;  // steer_rad = steer_fraction * steer_rad scale
  double brake_n = 1.0;
};
// `slip_90_rad`: slip_at_force_fraction_rad(tyre, 0.9) of the surface (once per scenario: it is a search).
OutputScales output_scales(double speed_mps, double friction, double slip_90_rad, const VehicleParams& vehicle);

// Gap reported when there is no obstacle: far beyond any rule's range.
inline constexpr double no_obstacle_gap_m = 1000.0;

using Features = std::array<double, feature_count>;

// A brake whose force builds up towards full braking with a first-order time
// constant tau: the build-up it still owes when a command arrives, left_s =
// (1 - s) tau with s the share of full braking at the wheels then, and tau.
struct BrakeBuildUp {
  double left_s = 0.0;
  double time_constant_s = 0.0;
};
// How much further full braking from `speed_mps` at `decel_mps2` runs than
// instant full braking would: with the deceleration a (1 - (L / tau) e^{-t/tau}),
// L = left_s, the car stops L later and L (v - a (tau - L / 2)) further, exact
// once the stop takes longer than a few tau; never below 0.
double build_up_loss_m(double speed_mps, double decel_mps2, const BrakeBuildUp& brake);

// The features of one instant for an evasion to `side`, on a surface whose
// tyre curve the car knows (friction = tyre.D; an estimator's job on a car),
// for a car whose brake builds up as `brake` says. The fit reads its labels'
// features as the ideal car's (no build-up), and the controller makes up for
// its car's actuators when it drives, as the dead-time predictor does
// (docs/studies/2026-12-25-brake-lag.md).
Features features(const State& ego, const SensedObstacle& obstacle, const Road& road, const VehicleParams& vehicle,
                  const TyreParams& tyre, Side side, const BrakeBuildUp& brake = {});

// turn_ratio alone, from the forward speed and the yaw rate (what the labels
// of a re-solved plan are read from; features() gives the same).
double turn_ratio(double vx_mps, double r_radps, double friction, double gravity_mps2, Side side);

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
