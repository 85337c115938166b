#pragma once
// A controller structure with a physical meaning (`swerve fit --structure
// tracking`), instead of Wang–Mendel's one rule per visited cell: the rule
// grid over (phase, brake_ratio, lateral_error_m, lateral_speed_mps) says a
// PD tracking law of the free corridor's middle, in fractions of what the
// tyres allow (fuzzy/features.hpp):
//   before the obstacle while braking suffices (brake_ratio low): steer 0,
//     brake brake_stop;
//   otherwise: steer = kp e - kd v (clamped to the output's terms), e the
//     lateral error to the target (the corridor beside the obstacle until
//     past it, then the ego lane), v the lateral speed; brake brake_evade
//     until past, brake_past after.
// The optimiser's open-loop steer is not a function of these inputs (it
// swerves bang-bang at the friction limit), so the law is fitted where it can
// be: kp, kd by least squares on the training samples of the evasion (before
// the obstacle, braking not enough), the brake fractions as the samples' means
// in each regime. The closed-loop tuning then shapes the surface (it moves
// the term centres: gains, saturation, where braking stops sufficing).
// Every cell gets a rule: Wang–Mendel is given one sample at each cell's
// centre, whose conclusion is the law there (the nearest output term).
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzy/term_layout.hpp"

namespace swerve::fuzzy {

// The inputs of the structure, in the rulebase's order.
inline constexpr std::array<std::string_view, 4> tracking_inputs{"phase", "brake_ratio", "lateral_error_m",
                                                                 "lateral_speed_mps"};
// Fixed axes of the first two: phase 0/1/2, and brake_ratio's two terms
// crossing at 1 (braking alone just suffices).
inline constexpr double tracking_ratio_low = 0.8, tracking_ratio_high = 1.2;

struct TrackingLaw {
  double kp_per_m = 0.0;      // steer fraction per metre of lateral error
  double kd_s_per_m = 0.0;    // steer fraction per m/s of lateral speed (subtracted)
  double brake_stop = 1.0;    // brake fraction while braking suffices
  double brake_evade = 0.0;   // before and alongside the obstacle, braking not enough
  double brake_past = 0.0;    // past it
};

// From samples row-major count x 4 (tracking_inputs' order) and count x 2
// (steer, brake fractions). InputError if no sample is of the evasion.
TrackingLaw fit_tracking_law(std::span<const double> inputs, std::span<const double> outputs);

// The law at one point: {steer fraction, brake fraction}.
std::array<double, 2> tracking_command(const TrackingLaw& law, double phase, double brake_ratio, double lateral_error_m,
                                       double lateral_speed_mps);

// One sample at the centre of every cell of `axes` (4, tracking_inputs'
// order; the first slowest), concluding the law there: appended to x, y.
void tracking_cell_samples(const TrackingLaw& law, const std::vector<Axis>& axes, std::vector<double>& x,
                           std::vector<double>& y);

}  // namespace swerve::fuzzy
