#pragma once
// What an optimal plan says at each instant: the labels the labels structure
// (fuzzy/label_surface.hpp) learns.
//
// An optimal manoeuvre is an open-loop plan. It often brakes first and
// steers later, and its steer rises over a few tenths of a second; its
// command at an instant is only the start of what it is about to do. A state
// feedback that copies those first commands steers too little, too late
// (docs/studies/2026-12-18-demand.md: 35 of 112 training scenarios against
// the prior's 73). What the plan is about to do is better said by what it
// achieves over its next push.
//
// The next push of instant i runs from i to the end of the first stretch,
// at or after i, over which turn_ratio (v r / mu g, side-normalised: the
// lateral acceleration the yaw rate means, over mu g) exceeds
// `push_threshold` in magnitude and keeps its sign: it ends where turn_ratio
// changes sign. At instant i the labels are
//  - the demand: the extremum of turn_ratio over that push, signed as the
//    push, within [-1, 1];
//  - the brake: the plan's mean brake over that push, from i on.
// A plan with no push left (it goes straight, or brakes to a stop) says its
// own turn_ratio and brake at i.
//
// Why the brake over the push and not at i: a plan re-solved from a state
// off its course brakes hard at first and less after; its brake at the
// instant, beside its demand over the push, made a car that half-braked
// through its return and did not settle (docs/studies/2026-12-18-next-push.md).
#include <span>
#include <vector>

namespace swerve::fuzzy {

// A push starts where the yaw means a tenth of the friction limit.
inline constexpr double push_threshold = 0.1;

struct PushLabels {
  std::vector<double> demand;   // over mu g
  std::vector<double> brake_n;  // in the unit of the brake given
};

// One label pair per instant of a run's turn_ratio and brake series, equally
// spaced in time (O(n)). InputError if the two differ in length.
PushLabels next_push_labels(std::span<const double> turn_ratio, std::span<const double> brake_n);

}  // namespace swerve::fuzzy
