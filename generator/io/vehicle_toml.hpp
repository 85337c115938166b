#pragma once
// Vehicle parameter files: any field of VehicleConfig can be overridden; what
// is not given keeps the built-in Audi TT default. The same sections appear in
// grid files, so the reader works on a section of a larger document too.
//
//   [vehicle]      mass_kg, yaw_inertia_kgm2, cg_to_front_axle_m, ... (VehicleParams names)
//   [tyres.dry]    B, C, D, E   (likewise wet, snow, ice; [tyres] wet_thesis_c)
//   [switches]     corrected_static_loads, load_transfer, friction_ellipse, drive_release, wet_published_c,
//                  lateral_load_transfer
//   [actuators]    steer_max_deg, steer_rate_max_degps, brake_max_n, delay_s,
//                  brake_time_constant_s, steer_time_constant_s
//
// Every value must lie in the range of road vehicles (vehicle_toml.cpp lists
// them): far outside, the model is too stiff for any step swerve integrates at.
#include <string>
#include <string_view>

#include "generator/io/toml_reader.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

// Reads the [vehicle], [tyres], [switches] and [actuators] sections of `root`.
void read_vehicle_sections(TomlSection& root, VehicleConfig& cfg);

// A whole file holding only those sections, applied on top of `cfg`.
void apply_vehicle_file(const std::string& path, VehicleConfig& cfg);
// The same on a file's text already read; `file` names it in messages.
void apply_vehicle_text(std::string_view text, const std::string& file, VehicleConfig& cfg);
// The same on top of the defaults.
VehicleConfig load_vehicle_file(const std::string& path);

}  // namespace swerve
