#pragma once
// Options shared by several subcommands, with units in every name.
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "generator/sim/model.hpp"
#include "generator/sim/scenario.hpp"
#include "generator/sweep/grid.hpp"

namespace swerve::cli {

// The case a command runs: ego speed, surface, and an optional obstacle.
struct CaseOptions {
  double speed_kmh = 0.0;
  std::string surface = "dry";
  std::string model = "single-track";
  std::optional<double> gap_m;
  double obstacle_speed_kmh = 0.0;
  double obstacle_decel_mps2 = 0.0;
  double obstacle_offset_m = 0.0;
  double obstacle_length_m = 4.5;
  double obstacle_width_m = 1.8;
  std::string vehicle_file;
  bool thesis_physics = false;

  // `obstacle_required` makes --gap-m mandatory (solve) instead of optional (simulate).
  void add_to(CLI::App& cmd, bool obstacle_required);
  // Validates ranges; throws InputError naming the flag.
  Scenario scenario() const;
  Model parsed_model() const;
  VehicleConfig vehicle() const;
};

// `--model` over a grid's [solve] model: the same scenarios on another model
// of the car (generate, fit, replay). Empty: the grid's own.
struct GridModelOption {
  std::string model;
  void add_to(CLI::App& cmd, std::string_view what);
  void apply(Grid& grid) const;  // throws InputError naming --model
};

}  // namespace swerve::cli
