#pragma once
// A controller structure with a physical meaning (`swerve fit --structure
// tracking`, or `tracking-heading`), instead of Wang–Mendel's one rule per
// visited cell: the rule grid over (phase, brake_ratio, lateral_error_m,
// lateral_speed_mps[, heading_rad]) says a PD tracking law of the free
// corridor's middle, in fractions of what the tyres allow (fuzzy/features.hpp):
//   before the obstacle while braking suffices (brake_ratio low): steer 0,
//     brake brake_stop;
//   otherwise: steer = kp e - kd v - kh psi (clamped to the output's terms),
//     e the lateral error to the target (the corridor beside the obstacle
//     until past it, then the ego lane), v the lateral speed, psi the heading
//     (with tracking-heading: it damps the yaw, which the lateral speed does
//     not once the car slides); brake brake_evade until past, brake_past after.
// The optimiser's open-loop steer is not a function of these inputs (it
// swerves bang-bang at the friction limit), so the law is fitted where it can
// be: the gains by least squares on the training samples of the evasion
// (before the obstacle, braking not enough), the brake fractions as the
// samples' means in each regime; or given (`--tracking-law`). The closed-loop
// tuning then shapes the surface (it moves the term centres: gains,
// saturation, where braking stops sufficing). Every cell gets a rule:
// Wang–Mendel is given one sample at each cell's centre, whose conclusion is
// the law there (the nearest output term).
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzy/term_layout.hpp"

namespace swerve::fuzzy {

// The inputs of the structure, in the rulebase's order; without heading the first four.
inline constexpr std::array<std::string_view, 5> tracking_inputs{"phase", "brake_ratio", "lateral_error_m",
                                                                 "lateral_speed_mps", "heading_rad"};
constexpr std::size_t tracking_input_count(bool heading) { return heading ? 5 : 4; }
// Fixed axes of the first two: phase 0/1/2, and brake_ratio's two terms
// crossing at 1 (braking alone just suffices).
inline constexpr double tracking_ratio_low = 0.8, tracking_ratio_high = 1.2;

struct TrackingLaw {
  double kp_per_m = 0.0;      // steer fraction per metre of lateral error
  double kd_s_per_m = 0.0;    // steer fraction per m/s of lateral speed (subtracted)
  double kh_per_rad = 0.0;    // steer fraction per radian of heading (subtracted; 0 without heading)
  double brake_stop = 1.0;    // brake fraction while braking suffices
  double brake_evade = 0.0;   // before and alongside the obstacle, braking not enough
  double brake_past = 0.0;    // past it
};

// From samples row-major count x tracking_input_count(heading) (tracking_inputs'
// order) and count x 2 (steer, brake fractions). InputError if the evasion
// samples cannot determine the gains.
TrackingLaw fit_tracking_law(std::span<const double> inputs, std::span<const double> outputs, bool heading);

// "kp,kd,kh,stop,evade,past" (six numbers); InputError naming `option`.
TrackingLaw parse_tracking_law(std::string_view text, std::string_view option);

// The law at one point: {steer fraction, brake fraction}.
std::array<double, 2> tracking_command(const TrackingLaw& law, double phase, double brake_ratio, double lateral_error_m,
                                       double lateral_speed_mps, double heading_rad = 0.0);

// One sample at the centre of every cell of `axes` (4 or 5, tracking_inputs'
// order; the first slowest), concluding the law there: appended to x, y.
void tracking_cell_samples(const TrackingLaw& law, const std::vector<Axis>& axes, std::vector<double>& x,
                           std::vector<double>& y);

}  // namespace swerve::fuzzy
