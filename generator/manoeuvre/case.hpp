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

// The horizon T from the case: reach the obstacle, pass it, return to the
// lane with a lateral acceleration of half the friction limit, and settle.
double estimate_horizon_s(const CaseSpec& c, const VehicleConfig& cfg);

// SPEC §8's limits for the case; the lateral shift uses the car's width, the
// obstacle's width and offset, and the success clearance margin.
Limits case_limits(const CaseSpec& c, const VehicleConfig& cfg, double clearance_margin_m);

// The case's own seed: derived from the base seed and every case parameter,
// so it does not depend on the grid it is part of or the order of the sweep.
std::uint64_t case_seed(std::uint64_t base_seed, const CaseSpec& c);

}  // namespace swerve
