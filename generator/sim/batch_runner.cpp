#include "generator/sim/batch_runner.hpp"

namespace swerve {

BatchRunner::BatchRunner(Model model, const VehicleConfig& cfg, Surface surface, double initial_speed_mps,
                         double step_s, StepLanesFn kernel)
    : model_(model),
      params_(resolve_single_track(cfg, surface, initial_speed_mps)),
      step_s_(step_s),
      steer_max_rad_(cfg.actuators.steer_max_rad),
      steer_step_rad_(cfg.actuators.steer_rate_max_radps * step_s),
      brake_max_n_(resolved_brake_max_n(cfg.actuators, cfg.vehicle, cfg.switches, params_.tyre.D)),
      initial_speed_mps_(initial_speed_mps),
      delay_steps_(static_cast<std::size_t>(std::lround(cfg.actuators.delay_s / step_s))),
      kernel_(kernel) {}

void BatchRunner::reset(std::size_t count) {
  const std::size_t n = (count + lane_padding - 1) / lane_padding * lane_padding;
  for (auto* v : {&x_, &y_, &psi_, &vy_, &r_, &steer0_, &brake0_, &steer1_, &brake1_, &ay_}) v->assign(n, 0.0);
  // Padding lanes drive straight on like real ones, so they never produce NaN.
  vx_.assign(n, initial_speed_mps_);
  delay_.assign(count, DelayLine(delay_steps_));
  stopped_.assign(count, 0);
  active_.assign(count, 1);
}

LaneSample BatchRunner::sample(std::size_t i, double t_s, double ay) const {
  return {t_s, {x_[i], y_[i], psi_[i], vx_[i], vy_[i], r_[i]}, {steer0_[i], brake0_[i]}, ay, stopped_[i] != 0};
}

}  // namespace swerve
