#pragma once
// The model half of a Smith predictor: what a controller with a known
// actuator dead time sees instead of the sensed state. A command given now
// reaches the wheels only after the dead time, so a state feedback that reads
// the state of now answers a car that will have moved on; with the stiff
// tyres of dry and wet roads and 100 ms of dead time, an inner yaw loop that
// reads the yaw rate of now swings at about 2 Hz
// (docs/studies/2026-12-24-dead-time.md). The predictor runs the car as the
// controller believes it (its single-track model, the friction estimate it
// started from, its nominal tyre shape, its actuators) from the sensed state
// over the dead time, under the commands already given and not yet at the
// wheels, which the controller knows because it gave them; the controller then
// decides for the state its command will meet. With no dead time it is the identity on the
// state, and it still follows the actuators (a brake that builds up).
#include "generator/replay/sensing.hpp"
#include "generator/sim/scenario.hpp"
#include "generator/sim/simulator.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

class DeadTimePredictor {
 public:
  // `believed`: the car as the controller believes it; `sc`: the scenario as
  // sensed at t = 0 (its speed, surface and start).
  DeadTimePredictor(const Scenario& sc, const VehicleConfig& believed);
  double horizon_s() const { return horizon_s_; }
  // The state the car will be in when a command given at t_s reaches the
  // wheels. `held`: the command given at the previous call and held since
  // (what the actuators were fed up to t_s). Calls come in time order.
  State predict(double t_s, const State& sensed, const Input& held);
  // After predict(): the brake at the wheels at t_s, and the time the brake's
  // build-up still costs when the command arrives, (1 - s) tau with s the
  // share of full braking (the believed car's cap) the wheels will have then
  // (features.hpp, brake_ratio).
  double brake_now_n() const { return brake_now_n_; }
  double brake_build_up_left_s() const { return brake_build_up_left_s_; }
  double brake_time_constant_s() const { return brake_time_constant_s_; }  // the believed car's

 private:
  double horizon_s_;
  std::size_t horizon_steps_;
  double brake_max_n_;            // the believed car's full braking
  double brake_time_constant_s_;  // its brake build-up
  Simulator shadow_;              // fed the same commands as the car; its state reset to what is sensed at each call
  double brake_now_n_ = 0.0, brake_build_up_left_s_ = 0.0;
};

// The obstacle after `dt_s` more at its sensed speed and deceleration (it
// stops and stays stopped).
SensedObstacle obstacle_ahead(const SensedObstacle& o, double dt_s);

}  // namespace swerve
