#pragma once
// Open-loop runs: a command profile in, a sampled trajectory out.
#include <functional>

#include "generator/sim/scenario.hpp"
#include "generator/sim/simulator.hpp"
#include "generator/sim/trajectory.hpp"

namespace swerve {

struct SimSettings {
  double step_s = default_step_s;
  double duration_s = 10.0;
  double output_interval_s = 0.01;  // rounded to a whole number of steps
};

// The instant's sample: state, wheel inputs, tyre forces and the geometry of the scenario.
Sample sample_of(const Simulator& sim, const Scenario& sc, const VehicleParams& v);

// `command(t)` is the driver's steer and brake wish at time t; `each_step`,
// when given, sees the simulator at the start of every integration step.
Trajectory simulate(Model model, const VehicleConfig& cfg, const Scenario& sc, const SimSettings& settings,
                    const std::function<Input(double)>& command,
                    const std::function<void(const Simulator&)>& each_step = {});

// An open-loop run from `speed_mps` on a straight road with no obstacle.
Trajectory simulate_open_road(Model model, const VehicleConfig& cfg, Surface surface, double speed_mps,
                              double duration_s, double step_s, const std::function<Input(double)>& command);

}  // namespace swerve
