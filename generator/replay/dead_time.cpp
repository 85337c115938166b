#include "generator/replay/dead_time.hpp"

#include <algorithm>
#include <cmath>

namespace swerve {

DeadTimePredictor::DeadTimePredictor(const Scenario& sc, const VehicleConfig& believed)
    : horizon_s_(believed.actuators.delay_s),
      horizon_steps_(static_cast<std::size_t>(std::lround(believed.actuators.delay_s / default_step_s))),
      brake_max_n_(actuator_model(believed, believed.surfaces.tyre(sc.surface, believed.switches).D, default_step_s)
                       .brake_max_n),
      brake_time_constant_s_(believed.actuators.brake_time_constant_s),
      shadow_(Model::single_track, believed, sc.surface, sc.speed_mps, default_step_s, sc.start) {}

State DeadTimePredictor::predict(double t_s, const State& sensed, const Input& held) {
  // Bring the shadow's actuators to t_s under the command held since the last call.
  while (shadow_.time_s() < t_s - 0.5 * default_step_s) shadow_.step(held);
  shadow_.set_state(sensed);
  brake_now_n_ = shadow_.applied().brake_n;
  const auto build_up_left_s = [&](const Simulator& s) {
    const double share = brake_max_n_ > 0.0 ? std::clamp(s.applied().brake_n / brake_max_n_, 0.0, 1.0) : 1.0;
    return brake_time_constant_s_ * (1.0 - share);
  };
  if (horizon_steps_ == 0) {
    brake_build_up_left_s_ = build_up_left_s(shadow_);
    return sensed;
  }
  Simulator ahead = shadow_;
  // What reaches the wheels over the horizon left the controller before t_s:
  // the wish fed here only enters the delay line.
  for (std::size_t i = 0; i < horizon_steps_; ++i) ahead.step(held);
  brake_build_up_left_s_ = build_up_left_s(ahead);
  return ahead.state();
}

SensedObstacle obstacle_ahead(const SensedObstacle& o, double dt_s) {
  if (!o.present || !(dt_s > 0.0)) return o;
  Obstacle motion;  // the scenario's own law of motion, from what is sensed
  motion.speed_mps = o.speed_mps;
  motion.decel_mps2 = o.decel_mps2;
  SensedObstacle a = o;
  a.rear_x_m += obstacle_travel_m(motion, dt_s);
  a.speed_mps = obstacle_speed_mps(motion, dt_s);
  if (!(a.speed_mps > 0.0)) a.decel_mps2 = 0.0;
  return a;
}

}  // namespace swerve
