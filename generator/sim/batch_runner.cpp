#include "generator/sim/batch_runner.hpp"

namespace swerve {

BatchRunner::BatchRunner(Model model, const VehicleConfig& cfg, Surface surface, double cruise_speed_mps, double step_s,
                         const std::optional<VehicleStart>& start, LaneKernel kernel)
    : model_(model),
      params_(resolve_model_params(cfg, surface, cruise_speed_mps)),
      step_s_(step_s),
      start_(start.value_or(lane_start(cruise_speed_mps))),
      actuator_model_(actuator_model(cfg, params_.tyre.D, step_s)),
      kernel_(kernel) {}

void BatchRunner::reset(std::size_t lanes) {
  for (auto* v : {&x_, &y_, &psi_, &vx_, &vy_, &r_, &steer0_, &brake0_, &steer1_, &brake1_, &ay_})
    v->assign(lanes, 0.0);
  actuators_.assign(lanes, Actuator(actuator_model_, start_.applied));
  stopped_.assign(lanes, 0);
}

// An empty lane starts like a real one, so it never produces NaN.
void BatchRunner::start_lane(std::size_t l) {
  const State& s = start_.state;
  x_[l] = s.x_m, y_[l] = s.y_m, psi_[l] = s.psi_rad;
  vx_[l] = s.vx_mps, vy_[l] = s.vy_mps, r_[l] = s.r_radps;
  steer0_[l] = start_.applied.steer_rad;
  brake0_[l] = start_.applied.brake_n;
  steer1_[l] = brake1_[l] = ay_[l] = 0.0;
  actuators_[l] = Actuator(actuator_model_, start_.applied);
  stopped_[l] = 0;
}

LaneSample BatchRunner::sample(std::size_t i, double t_s, double ay) const {
  return {t_s, {x_[i], y_[i], psi_[i], vx_[i], vy_[i], r_[i]}, {steer0_[i], brake0_[i]}, ay, stopped_[i] != 0};
}

}  // namespace swerve
