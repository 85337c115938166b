#pragma once
// The lateral-acceleration demand an optimal plan says at each instant: the
// label the labels structure (fuzzy/label_surface.hpp) learns.
//
// An optimal manoeuvre is an open-loop plan. It often brakes first and
// steers later, and its steer rises over a few tenths of a second; its
// command at an instant is only the start of what it is about to do. A state
// feedback that copies those first commands steers too little, too late
// (docs/studies/2026-12-18-demand.md: 35 of 112 training scenarios against
// the prior's 73). What the plan is about to do is better said by what it
// achieves: the lateral acceleration its next push reaches.
//
// The label at instant i is therefore the extremum of turn_ratio (v r / mu g,
// side-normalised: the lateral acceleration the yaw rate means, over mu g)
// over the plan's next push: from the first instant j >= i at which
// |turn_ratio| exceeds `push_threshold`, until turn_ratio changes sign;
// signed as that push, within [-1, 1]. A plan with no push left (it goes
// straight, or brakes to a stop) says its own turn_ratio.
#include <span>
#include <vector>

namespace swerve::fuzzy {

// A push starts where the yaw means a tenth of the friction limit.
inline constexpr double push_threshold = 0.1;

// One label per instant of a run's turn_ratio series (O(n)).
std::vector<double> next_push_demand(std::span<const double> turn_ratio);

}  // namespace swerve::fuzzy
