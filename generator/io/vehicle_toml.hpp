#pragma once
// Vehicle parameter files: any field of VehicleConfig can be overridden; what
// is not given keeps the built-in Audi TT default. The same sections appear in
// grid files, so the reader works on a section of a larger document too.
//
//   [vehicle] [tyres.dry] [tyres.wet] [tyres.snow] [tyres.ice] [tyres] [switches] [actuators]
//       every key in the vehicle table (generator/vehicle/vehicle_table.hpp;
//       `swerve settings` lists them with their defaults, units and ranges)
#include <string>
#include <string_view>

#include "generator/io/toml_reader.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

// Reads the [vehicle], [tyres], [switches] and [actuators] sections of `root`.
void read_vehicle_sections(TomlSection& root, VehicleConfig& cfg);

// Those sections of `cfg` as TOML, each key after a comment with its meaning
// and unit: what read_vehicle_sections reads back into the same settings.
std::string vehicle_sections_toml(const VehicleConfig& cfg);

// A whole file holding only those sections, applied on top of `cfg`.
void apply_vehicle_file(const std::string& path, VehicleConfig& cfg);
// The same on a file's text already read; `file` names it in messages.
void apply_vehicle_text(std::string_view text, const std::string& file, VehicleConfig& cfg);
// The same on top of the defaults.
VehicleConfig load_vehicle_file(const std::string& path);

}  // namespace swerve
