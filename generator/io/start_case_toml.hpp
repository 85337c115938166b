#pragma once
// A case that starts mid-manoeuvre as a TOML file (swerve solve --from-state),
// read strictly and written back in the same layout:
//
//   speed_kmh = 90.0        # the speed the car cruised at (its drive force holds it)
//   surface = "dry"
//   [obstacle]              # as of now: gap from the car's front bumper, along the road
//   gap_m = 14.2            # negative once the bumper is past the obstacle's rear
//   speed_kmh = 0.0
//   decel_mps2 = 0.0
//   offset_m = 0.0
//   length_m = 4.5
//   width_m = 1.8
//   [ego]                   # the car now (x is 0); the actuators at the road wheels
//   y_m = 0.4
//   psi_rad = 0.05
//   vx_mps = 24.1
//   vy_mps = -0.2
//   r_radps = 0.1
//   steer_rad = 0.02
//   brake_n = 0.0
//   [accrued]               # the manoeuvre so far (all optional: a fresh start)
//   elapsed_s = 0.4
//   min_clearance_m = 12.0
//   max_overlap_area_m2 = 0.0
//   max_road_excess_m = -1.5
//   peak_ay_mps2 = 3.1
//   peak_beta_rad = 0.01
//   time_other_lane_s = 0.0
//
// [ego]'s vx_mps is required; every other key defaults to a car straight in
// its lane centre with nothing accrued.
#include <string>

#include "generator/manoeuvre/case.hpp"

namespace swerve {

// Throws InputError "FILE:LINE: key 'section.key': PROBLEM" on the first
// unknown key, wrong type or value out of range (then validate()'s ranges).
CaseSpec read_start_case(const std::string& path);
CaseSpec parse_start_case(std::string_view text, const std::string& name);

// The file read_start_case() reads back to the same case (numbers in full precision).
std::string start_case_toml(const CaseSpec& c);

}  // namespace swerve
