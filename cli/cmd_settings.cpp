// swerve settings: every key of the settings and vehicle sections with its default.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "generator/io/vehicle_toml.hpp"
#include "generator/sweep/grid_settings.hpp"

namespace swerve::cli {

void add_settings(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "settings",
      "Print every key of a grid's settings sections ([solve], [objective], [optimiser]) and of a vehicle file's "
      "([vehicle], [tyres.*], [switches], [actuators]) and the replay's [sensing] with its default, unit and meaning, "
      "as TOML either file can take");
  cmd->callback([] {
    const SolveSettings defaults;
    fmt::print("{}{}{}", settings_sections_toml(defaults), vehicle_sections_toml(defaults.vehicle),
               sensing_section_toml(SensingSettings{}));
  });
}

}  // namespace swerve::cli
