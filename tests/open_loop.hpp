#pragma once
// An open-loop run for the vehicle-model tests: a command profile from a
// speed on a straight road, no obstacle.
#include <functional>

#include "generator/sim/simulate.hpp"

namespace swerve::test {

inline Trajectory run(const std::function<Input(double)>& cmd, double speed_mps, double duration_s,
                      Surface surface = Surface::dry, const VehicleConfig& cfg = {}, Model model = Model::single_track,
                      double step_s = default_step_s) {
  return simulate_open_road(model, cfg, surface, speed_mps, duration_s, step_s, cmd);
}

}  // namespace swerve::test
