#pragma once
// One case of a grid: the ego speed, the surface and the obstacle, and the
// quantities derived from them before any search (collision time, horizon,
// physical limits, seed).
#include <cstdint>
#include <optional>

#include "generator/manoeuvre/limits.hpp"
#include "generator/manoeuvre/objective.hpp"
#include "generator/sim/scenario.hpp"

namespace swerve {

struct CaseSpec {
  double speed_mps = 0.0;
  Surface surface = Surface::dry;
  Obstacle obstacle;

  Scenario scenario() const { return {speed_mps, surface, obstacle, Road{}}; }
};

// Throws InputError for a case no search can mean anything for: speed outside
// 1-250 km/h, gap <= 0, negative obstacle speed or deceleration, an obstacle
// faster than the car whose gap never closes.
void validate(const CaseSpec& c);

// When the ego, holding its speed, would reach the obstacle (+inf: never).
double predicted_collision_time_s(const CaseSpec& c);

// How long the car, holding its speed, takes from touching the obstacle's
// rear to clearing its front (the two lengths at the closing speed there).
double passing_time_s(const CaseSpec& c, const VehicleConfig& cfg);

// The horizon T from the case: reach the obstacle, pass it, return to the
// lane with a lateral acceleration of half the friction limit, and settle:
// at least 1.5 s, or four time constants of the car's yaw and side-slip
// response, v / (g B C D) (the tyre's cornering stiffness per unit load is
// B C D): on snow that is six times dry's, and at 130 km/h a 1.5 s settle
// ended most snow searches still swinging back (README, "Optimiser figures").
double estimate_horizon_s(const CaseSpec& c, const VehicleConfig& cfg);

// The side of the obstacle the car passes on, and the lateral shift of its
// centre that clears the obstacle by the margin there. A side counts only if
// the car, so shifted, still fits on the road: with the obstacle 0.6 m left of
// the lane centre the shift to the right is the smaller, but it puts the car
// beyond the right edge. Of the sides that fit, the smaller shift (left on a
// tie); if neither fits, the smaller shift anyway, so the limits built on it
// stay lower bounds (no success can beat them: every success is on the road).
enum class PassSide { left, right };
struct PassingShift {
  PassSide side = PassSide::left;
  double shift_m = 0.0;  // >= 0; 0 when the obstacle is clear of the car's path
};
PassingShift passing_shift(const CaseSpec& c, const VehicleConfig& cfg, double clearance_margin_m);
inline double side_sign(PassSide s) { return s == PassSide::left ? 1.0 : -1.0; }  // + left, as y

// SPEC §8's limits for the case, with the lateral shift of passing_shift().
Limits case_limits(const CaseSpec& c, const VehicleConfig& cfg, double clearance_margin_m);

// The case's own seed: derived from the base seed and every case parameter,
// so it does not depend on the grid it is part of or the order of the sweep.
std::uint64_t case_seed(std::uint64_t base_seed, const CaseSpec& c);

}  // namespace swerve
