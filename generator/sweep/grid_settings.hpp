#pragma once
// The settings sections of a grid file, read strictly into SolveSettings.
// Anything not given keeps its default.
//
//   [solve] [objective] [optimiser]   every key in the settings table
//                                     (generator/manoeuvre/settings_table.hpp;
//                                     `swerve settings` lists them with their defaults)
//   [vehicle] [tyres.*] [switches] [actuators]   as in vehicle files (generator/io/vehicle_toml.hpp)
//   [sensing]    every key in the sensing table (generator/replay/sensing_table.hpp; replay only)
#include "generator/io/toml_reader.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/replay/sensing.hpp"

namespace swerve {

// Reads the sections above from `root` (marking them known) into `s`, then
// checks the cross-field rules (validate(SolveSettings)); an error there names the file.
void read_settings_sections(TomlSection& root, SolveSettings& s);

// The [solve], [objective] and [optimiser] sections of `s` as TOML, each key
// after a comment with its meaning and unit: what read_settings_sections reads
// back into the same settings.
std::string settings_sections_toml(const SolveSettings& s);

// The [sensing] section, if any, into `s`.
void read_sensing_section(TomlSection& root, SensingSettings& s);
// The [sensing] section of `s` as TOML, as settings_sections_toml writes the others.
std::string sensing_section_toml(const SensingSettings& s);

}  // namespace swerve
