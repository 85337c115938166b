#include "generator/sim/batch_runner.hpp"

namespace swerve {

BatchRunner::BatchRunner(Model model, const VehicleConfig& cfg, Surface surface, double cruise_speed_mps, double step_s,
                         const std::optional<VehicleStart>& start, StepLanesFn kernel)
    : model_(model),
      params_(resolve_model_params(cfg, surface, cruise_speed_mps)),
      step_s_(step_s),
      start_(start.value_or(lane_start(cruise_speed_mps))),
      actuator_model_(actuator_model(cfg, params_.tyre.D, step_s)),
      kernel_(kernel) {}

void BatchRunner::reset(std::size_t count) {
  const std::size_t n = (count + lane_padding - 1) / lane_padding * lane_padding;
  // Padding lanes start like real ones, so they never produce NaN.
  const State& s = start_.state;
  x_.assign(n, s.x_m);
  y_.assign(n, s.y_m);
  psi_.assign(n, s.psi_rad);
  vx_.assign(n, s.vx_mps);
  vy_.assign(n, s.vy_mps);
  r_.assign(n, s.r_radps);
  steer0_.assign(n, start_.applied.steer_rad);
  brake0_.assign(n, start_.applied.brake_n);
  for (auto* v : {&steer1_, &brake1_, &ay_}) v->assign(n, 0.0);
  actuators_.assign(count, Actuator(actuator_model_, start_.applied));
  stopped_.assign(count, 0);
  active_.assign(count, 1);
}

LaneSample BatchRunner::sample(std::size_t i, double t_s, double ay) const {
  return {t_s, {x_[i], y_[i], psi_[i], vx_[i], vy_[i], r_[i]}, {steer0_[i], brake0_[i]}, ay, stopped_[i] != 0};
}

}  // namespace swerve
