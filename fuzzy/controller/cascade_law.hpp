#pragma once
// A controller structure built on the physical features (`swerve fit
// --structure cascade`): the rule grid over (brake_ratio, clear_ratio,
// stopping_error_m, turn_ratio) says a cascade of two loops, in fractions of
// what the tyres allow (fuzzy/controller/features.hpp):
//   while braking suffices (brake_ratio low): steer 0, brake brake_stop;
//   otherwise the outer loop asks for a lateral acceleration (over mu g)
//     a = max(clearance, stopping), where
//       clearance = clear_gain * clear_ratio (clear_ratio / clear_gain when
//         < 0: the car may take back less than it could), at most clear_limit:
//         what still clears the obstacle in time, with a margin;
//       stopping = stopping_error_m / stop_band_m within +-track_limit: move
//         towards the target (the free corridor, then the ego lane) and take
//         the lateral speed out in time, as a time-optimal double integrator
//         would, smoothed over stop_band_m;
//   and the inner loop steers for it against the yaw the car already has:
//     steer = a + yaw_gain (a - turn_ratio), within +-1; no braking.
// Why a cascade: steering for a lateral position alone, through the yaw
// dynamics, overshoots and spins the car on snow (docs/studies/2026-12-22-controller-figures.md, "Closed-loop
// attempts (issue 6)"); the yaw-rate loop keeps the car under what the tyres
// can hold, and the stopping error already allows for the car's lag.
//
// Fitted from the dataset (when it has a swerve): track_limit, the median over the training split's
// swerve cases (braking not enough at the start) of the optimiser's peak
// lateral acceleration over mu g (the lateral speed's change between
// successive samples): how hard it chose to swerve. The other numbers
// are the structure's design (given with --cascade-law; the defaults come
// from closed-loop trials on grids/train_swerve.toml); the closed-loop tuning
// then moves the term centres. Every cell of the fixed axes gets a rule whose
// conclusion is the law at the cell's centre (Wang–Mendel on one sample per
// cell).
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "fuzzy/learn/term_layout.hpp"
#include "fuzzy/learn/training_set.hpp"

namespace swerve::fuzzy {

// The structure's inputs, in the rulebase's order.
inline constexpr std::array<std::string_view, 4> cascade_inputs{"brake_ratio", "clear_ratio", "stopping_error_m",
                                                                "turn_ratio"};

struct CascadeLaw {
  double clear_gain = 1.3;   // lateral acceleration fraction per unit clear_ratio (> 1: a margin)
  double clear_limit = 1.0;  // the most the clearance may ask for (the friction limit)
  double track_limit = 0.7;  // the most the stopping loop may ask for (fitted)
  double stop_band_m = 2.0;  // stopping error at which the stopping loop saturates
  double yaw_gain = 2.0;     // steer fraction per unit of (demand - turn_ratio)
  double brake_stop = 1.5;   // brake fraction while braking suffices (above 1: the actuator's limit decides)
};

// The fixed axes, in cascade_inputs' order, and the outputs' (steer, brake fractions).
std::vector<Axis> cascade_input_axes();
std::vector<Axis> cascade_output_axes();

// The law at one point: {steer fraction, brake fraction}.
std::array<double, 2> cascade_command(const CascadeLaw& law, double brake_ratio, double clear_ratio,
                                      double stopping_error_m, double turn_ratio);

// track_limit fitted on the training split of `set` (samples with heldout
// 0): the median, over the cases whose first sample has brake_ratio >= 1, of
// the peak |d lateral_speed / dt| / (friction g) between successive samples;
// nothing when no case of the split needs a swerve (the default then stays).
std::optional<double> fit_track_limit(const TrainingSet& set, double gravity_mps2);

// "clear_gain,clear_limit,track_limit,stop_band,yaw_gain,brake_stop"; InputError naming `option`.
CascadeLaw parse_cascade_law(std::string_view text, std::string_view option);

// One sample at every cell centre of `axes` (cascade_input_axes()), concluding the law there.
void cascade_cell_samples(const CascadeLaw& law, const std::vector<Axis>& axes, std::vector<double>& x,
                          std::vector<double>& y);

}  // namespace swerve::fuzzy
