#include "cli/options.hpp"

#include <fmt/format.h>

#include "generator/io/vehicle_toml.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

void CaseOptions::add_to(CLI::App& cmd, bool obstacle_required) {
  cmd.add_option("--speed-kmh", speed_kmh, "initial ego speed [km/h], 1-250")->required();
  cmd.add_option("--surface", surface, "road surface: dry, wet, snow or ice")->capture_default_str();
  cmd.add_option("--model", model, "vehicle model: " + model_choices())->capture_default_str();
  auto* gap = cmd.add_option("--gap-m", gap_m,
                             "ego front bumper to obstacle rear at t = 0 [m]; "
                             "without it there is no obstacle");
  if (obstacle_required) gap->required();
  cmd.add_option("--obstacle-speed-kmh", obstacle_speed_kmh, "obstacle speed along the road [km/h], >= 0")
      ->capture_default_str();
  cmd.add_option("--obstacle-decel-mps2", obstacle_decel_mps2,
                 "obstacle deceleration [m/s^2], >= 0: a lead car braking to a stop")
      ->capture_default_str();
  cmd.add_option("--obstacle-offset-m", obstacle_offset_m,
                 "obstacle centre offset from the ego lane centre [m], + left")
      ->capture_default_str();
  cmd.add_option("--obstacle-length-m", obstacle_length_m, "obstacle length [m]")->capture_default_str();
  cmd.add_option("--obstacle-width-m", obstacle_width_m, "obstacle width [m]")->capture_default_str();
  cmd.add_option("--vehicle", vehicle_file, "TOML file overriding vehicle, tyre, switch and actuator parameters");
  cmd.add_flag("--thesis-physics", thesis_physics,
               "turn every correction to the thesis off (the thesis's own model), before --vehicle overrides");
}

Scenario CaseOptions::scenario() const {
  auto bad = [](std::string_view flag, std::string_view problem) {
    throw InputError(fmt::format("{}: {}", flag, problem));
  };
  if (!(speed_kmh >= 1.0 && speed_kmh <= 250.0))
    bad("--speed-kmh", fmt::format("must be between 1 and 250 km/h (got {})", speed_kmh));
  Scenario sc;
  sc.speed_mps = speed_kmh / 3.6;
  sc.surface = parse_surface(surface, "--surface");
  if (gap_m) {
    if (!(*gap_m > 0.0) || *gap_m > 10000.0) bad("--gap-m", fmt::format("must be in (0, 10000] m (got {})", *gap_m));
    if (!(obstacle_speed_kmh >= 0.0 && obstacle_speed_kmh <= 250.0))
      bad("--obstacle-speed-kmh", fmt::format("must be between 0 and 250 km/h (got {})", obstacle_speed_kmh));
    if (!(obstacle_decel_mps2 >= 0.0 && obstacle_decel_mps2 <= 15.0))
      bad("--obstacle-decel-mps2", fmt::format("must be between 0 and 15 m/s^2 (got {})", obstacle_decel_mps2));
    if (!(std::fabs(obstacle_offset_m) <= 5.0))
      bad("--obstacle-offset-m", fmt::format("must be within +-5 m (got {})", obstacle_offset_m));
    if (!(obstacle_length_m > 0.0 && obstacle_length_m <= 30.0))
      bad("--obstacle-length-m", fmt::format("must be in (0, 30] m (got {})", obstacle_length_m));
    if (!(obstacle_width_m > 0.0 && obstacle_width_m <= 5.0))
      bad("--obstacle-width-m", fmt::format("must be in (0, 5] m (got {})", obstacle_width_m));
    sc.obstacle = Obstacle{
        *gap_m, obstacle_length_m, obstacle_width_m, obstacle_offset_m, obstacle_speed_kmh / 3.6, obstacle_decel_mps2};
  }
  return sc;
}

Model CaseOptions::parsed_model() const { return parse_model(model, "--model"); }

VehicleConfig CaseOptions::vehicle() const {
  VehicleConfig cfg;
  if (thesis_physics) cfg.switches = ModelSwitches::thesis();
  // The file overrides only what it names, on top of the flag's choice.
  if (!vehicle_file.empty()) apply_vehicle_file(vehicle_file, cfg);
  return cfg;
}

void GridModelOption::add_to(CLI::App& cmd, std::string_view what) {
  cmd.add_option("--model", model,
                 fmt::format("vehicle model {}, over the grid's [solve] model: {}", what, model_choices()));
}

void GridModelOption::apply(Grid& grid) const {
  if (!model.empty()) grid.settings.model = parse_model(model, "--model");
}

}  // namespace swerve::cli
