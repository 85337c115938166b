#pragma once
// The settings sections of a grid file, read strictly into SolveSettings.
// Anything not given keeps the SolveSettings / DeSettings / ObjectiveSettings
// default; angles are given in degrees (the name says so) and stored in radians.
//
//   [solve]      model, horizon_s (absent: estimated per case), steer_points, steer_shape, steer_knots, steer_balance,
//                brake_release_s, steer_amplitude_factor, search_step_s, step_s,
//                output_interval_s, reference_candidates, warm_start, restarts, seed,
//                search_clearance_margin_m, search_road_margin_m, search_settle_fraction,
//                polish (none, bobyqa, cobyla, sbplx), polish_evaluations, polish_initial_step, polish_step_s
//   [objective]  kind, lateral_term, weight_time, weight_lateral, weight_position,
//                body_slip_reference_deg, clearance_margin_m, settle_offset_m,
//                settle_lateral_speed_mps, settle_heading_deg, thesis_small_overlap_m2,
//                thesis_far_off_road_m, thesis_penalties = [flag1, flag2, flag3]
//   [optimiser]  population, generations, weight_f, dither, weight_f_lo, weight_f_hi,
//                crossover_rate, mutation_rate, death_replacement, stall_generations,
//                stall_tolerance, stall_violation_fraction, max_evaluations
//   [vehicle] [tyres.*] [switches] [actuators]   as in vehicle files (generator/io/vehicle_toml.hpp)
//   [sensing]    obstacle_noise, obstacle_latency_s, friction_bias, nominal_tyres,
//                estimate_lead_decel, decel_filter_time_constant_s (replay only)
#include "generator/io/toml_reader.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/replay/sensing.hpp"

namespace swerve {

// Reads the sections above from `root` (marking them known) into `s`, then
// checks the cross-field rules (validate(SolveSettings)); an error there names the file.
void read_settings_sections(TomlSection& root, SolveSettings& s);

// The [sensing] section, if any, into `s`.
void read_sensing_section(TomlSection& root, SensingSettings& s);

}  // namespace swerve
