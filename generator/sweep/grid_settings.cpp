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
  read_vehicle_sections(root, s.vehicle);
  try {  // what spans rows (the weights, output_interval_s against step_s, ...), at the key's line
    validate(s);
  } catch (const SettingError& e) {
    if (TomlSection* at = reader.section(e.section)) at->fail(e.key, e.problem);
    throw InputError(fmt::format("{}: {}", root.file(), e.what()));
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
