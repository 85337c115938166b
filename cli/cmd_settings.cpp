// swerve settings: every key of a grid's settings sections with its default.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "generator/sweep/grid_settings.hpp"

namespace swerve::cli {

void add_settings(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "settings",
      "Print every key of a grid's [solve], [objective] and [optimiser] sections with its default, unit and "
      "meaning, as TOML a grid file can take");
  cmd->callback([] { fmt::print("{}", settings_sections_toml(SolveSettings{})); });
}

}  // namespace swerve::cli
