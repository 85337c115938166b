#include "generator/sim/batch_runner.hpp"

namespace swerve {

BatchRunner::BatchRunner(Model model, const VehicleConfig& cfg, Surface surface, double initial_speed_mps,
                         double step_s, StepLanesFn kernel)
    : model_(model),
      params_(resolve_single_track(cfg, surface, initial_speed_mps)),
      step_s_(step_s),
      initial_speed_mps_(initial_speed_mps),
      actuator_model_(actuator_model(cfg, params_.tyre.D, step_s)),
      kernel_(kernel) {}

void BatchRunner::reset(std::size_t count) {
  const std::size_t n = (count + lane_padding - 1) / lane_padding * lane_padding;
  for (auto* v : {&x_, &y_, &psi_, &vy_, &r_, &steer0_, &brake0_, &steer1_, &brake1_, &ay_}) v->assign(n, 0.0);
  // Padding lanes drive straight on like real ones, so they never produce NaN.
  vx_.assign(n, initial_speed_mps_);
  actuators_.assign(count, Actuator(actuator_model_));
  stopped_.assign(count, 0);
  active_.assign(count, 1);
}

LaneSample BatchRunner::sample(std::size_t i, double t_s, double ay) const {
  return {t_s, {x_[i], y_[i], psi_[i], vx_[i], vy_[i], r_[i]}, {steer0_[i], brake0_[i]}, ay, stopped_[i] != 0};
}

}  // namespace swerve
