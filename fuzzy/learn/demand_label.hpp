#pragma once
// What an optimal plan says at each instant: the labels the labels structure
// (fuzzy/controller/label_surface.hpp) learns.
//
// An optimal manoeuvre is an open-loop plan. It often brakes first and
// steers later, and its steer rises over a few tenths of a second; its
// command at an instant is only the start of what it is about to do. A state
// feedback that copies those first commands steers too little, too late, and
// drives fewer training scenarios than the prior (docs/studies/2026-12-18-demand.md).
// What the plan is about to do is better said by what it achieves over its
// next push.
//
// The next push of instant i runs from i to the end of the first stretch,
// at or after i, over which turn_ratio (v r / mu g, side-normalised: the
// lateral acceleration the yaw rate means, over mu g) exceeds
// `push_threshold` in magnitude and keeps its sign: it ends where turn_ratio
// changes sign. At instant i the labels are
//  - the demand: the extremum of turn_ratio over that push, signed as the
//    push, within +-demand_limit(friction);
//  - the brake: the plan's mean brake over that push, from i on.
// A plan with no push left (it goes straight, or brakes to a stop) says its
// own turn_ratio and brake at i.
//
// Why the brake over the push and not at i: a plan re-solved from a state
// off its course brakes hard at first and less after; its brake at the
// instant, beside its demand over the push, makes a car that half-brakes
// through its return and does not settle (docs/studies/2026-12-18-next-push.md).
#include <span>
#include <vector>

namespace swerve::fuzzy {

// A push starts where the yaw means a tenth of the friction limit.
inline constexpr double push_threshold = 0.1;

// How far a demand label may go. On dry and wet the optimiser's swerves peak
// at a turn_ratio near 1, the friction limit. On snow and ice they peak far
// beyond it while their lateral acceleration stays well under mu g: the car
// is yawed beyond its path so that the rear tyres slide to the large slip
// angles these surfaces need for their force. Labels held to 1 there leave
// the rulebase yawing too little on ice; up to 1.25 it drives more ice
// scenarios, and further out the yaw loop overshoots and dry and wet suffer
// through the cells they share (docs/studies/2026-12-22-low-friction.md).
inline constexpr double low_friction_below = 0.5;  // snow (0.3) and ice (0.1) lie below it
inline constexpr double demand_limit_high_friction = 1.0;
inline constexpr double demand_limit_low_friction = 1.25;
constexpr double demand_limit(double friction) {
  return friction < low_friction_below ? demand_limit_low_friction : demand_limit_high_friction;
}

struct PushLabels {
  std::vector<double> demand;   // over mu g
  std::vector<double> brake_n;  // in the unit of the brake given
};

// One label pair per instant of a run's turn_ratio and brake series, equally
// spaced in time (O(n)), the demand within +-limit (demand_limit of the
// surface's friction). InputError if the two differ in length.
PushLabels next_push_labels(std::span<const double> turn_ratio, std::span<const double> brake_n, double limit);

}  // namespace swerve::fuzzy
