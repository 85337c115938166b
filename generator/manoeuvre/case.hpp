#pragma once
// One case of a grid: the ego speed, the surface and the obstacle, and the
// quantities derived from them before any search (collision time, horizon,
// physical limits, seed).
#include <cstdint>
#include <optional>

#include "generator/manoeuvre/limits.hpp"
#include "generator/manoeuvre/objective.hpp"
#include "generator/sim/scenario.hpp"
#include "generator/sim/simulator.hpp"

namespace swerve {

// A case that begins mid-manoeuvre (a state a controller reached, to be
// solved again from there): the car's state and actuators, and what the
// manoeuvre accrued before it. The case's obstacle is then stated as of this
// instant (its gap from the car's front bumper, along the road: negative
// once the bumper is past the obstacle's rear), and its speed_mps is still
// the speed the car cruised at (its drive force holds that speed).
struct StartState {
  VehicleStart vehicle;
  AccruedMetrics accrued;
};

struct CaseSpec {
  double speed_mps = 0.0;
  Surface surface = Surface::dry;
  Obstacle obstacle;
  std::optional<StartState> start;

  Scenario scenario() const {
    return {speed_mps, surface, obstacle, Road{}, start ? std::optional(start->vehicle) : std::nullopt};
  }
  // The car's forward speed when the case begins.
  double current_speed_mps() const { return start ? start->vehicle.state.vx_mps : speed_mps; }
  const AccruedMetrics& accrued() const {
    static const AccruedMetrics none;
    return start ? start->accrued : none;
  }
};

// Throws InputError for a case no search can mean anything for: speed outside
// 1-250 km/h, gap <= 0, negative obstacle speed or deceleration, an obstacle
// faster than the car whose gap never closes. A mid-manoeuvre start may have
// any finite gap and an obstacle that no longer closes in; its state must be
// finite, moving forward, with |heading| < 90 degrees and a brake >= 0.
void validate(const CaseSpec& c);

// The case that goes on from `sim`'s present state, `so_far` into a run of
// `c` (on `sim`'s clock, which started with `c`): the obstacle restated as of
// now, the car moved back to x = 0, the metrics carried on.
CaseSpec case_from(const CaseSpec& c, const Simulator& sim, const RunMetrics& so_far);

// When the ego, holding its speed, would reach the obstacle (+inf: never; 0
// once a mid-manoeuvre start is level with it or past it).
double predicted_collision_time_s(const CaseSpec& c);

// How long the car, holding its speed, takes from touching the obstacle's
// rear to clearing its front (the two lengths at the closing speed there).
double passing_time_s(const CaseSpec& c, const VehicleConfig& cfg);

// The horizon T from the case: reach the obstacle, pass it, return to the
// lane with a lateral acceleration of half the friction limit, and settle:
// at least 1.5 s, or four time constants of the car's yaw and side-slip
// response, v / (g B C D) (the tyre's cornering stiffness per unit load is
// B C D): on snow that is six times dry's, and at 130 km/h a 1.5 s settle
// ended most snow searches still swinging back (docs/studies/2026-12-22-optimiser-figures.md, "Optimiser figures").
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

// docs/method.md §8's limits for the case, with the lateral shift of passing_shift().
Limits case_limits(const CaseSpec& c, const VehicleConfig& cfg, double clearance_margin_m);

// The case's own seed: derived from the base seed and every case parameter,
// so it does not depend on the grid it is part of or the order of the sweep.
std::uint64_t case_seed(std::uint64_t base_seed, const CaseSpec& c);

}  // namespace swerve
