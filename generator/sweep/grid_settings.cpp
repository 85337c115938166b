#include "generator/sweep/grid_settings.hpp"

#include <fmt/format.h>

#include "generator/io/settings_io.hpp"
#include "generator/io/vehicle_toml.hpp"
#include "generator/manoeuvre/settings_table.hpp"
#include "generator/replay/sensing_table.hpp"
#include "generator/util/error.hpp"

namespace swerve {

void read_settings_sections(TomlSection& root, SolveSettings& s) {
  SettingsTomlReader reader(root);
  visit_solve_settings(s, reader);
  reader.finish();
  const ObjectiveSettings& o = s.objective;
  if (!(o.weight_time + o.weight_lateral + o.weight_position > 0.0))
    reader.section("objective")->fail("weight_position", "the three weights must not all be 0");
  if (s.de.weight_f_lo > s.de.weight_f_hi)
    reader.section("optimiser")->fail("weight_f_lo", "must not exceed weight_f_hi");
  if (s.de.max_evaluations != 0 && s.de.max_evaluations < s.de.population)
    reader.section("optimiser")
        ->fail("max_evaluations", fmt::format("must be 0 (no budget) or at least the population {}", s.de.population));
  read_vehicle_sections(root, s.vehicle);
  if (s.output_interval_s < s.step_s)
    root.fail("solve",
              fmt::format("output_interval_s ({:g}) must not be below step_s ({:g})", s.output_interval_s, s.step_s));
  try {
    validate(s);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", root.file(), e.what()));
  }
}

std::string settings_sections_toml(const SolveSettings& s) {
  SolveSettings copy = s;
  SettingsTomlWriter writer;
  visit_solve_settings(copy, writer);
  return writer.text();
}

void read_sensing_section(TomlSection& root, SensingSettings& s) {
  SettingsTomlReader reader(root);
  visit_sensing_settings(s, reader);
  reader.finish();
}

std::string sensing_section_toml(const SensingSettings& s) {
  SensingSettings copy = s;
  SettingsTomlWriter writer;
  visit_sensing_settings(copy, writer);
  return writer.text();
}

}  // namespace swerve
