#pragma once
// Steps one vehicle through time: actuator limits and delay, RK4, and the
// low-speed stop. Open-loop runs (simulate.hpp) and closed-loop replay both
// drive it one step at a time.
#include <cstddef>
#include <optional>

#include "generator/sim/actuators.hpp"
#include "generator/sim/model.hpp"
#include "generator/sim/rk4.hpp"
#include "generator/sim/scenario.hpp"

namespace swerve {

// Default integration step, from the convergence study (docs/studies/2026-12-22-optimiser-figures.md): with
// the friction ellipse the lateral force has a square-root corner where a
// braked axle reaches its cap, which holds RK4 near second order on snow and
// ice; 1 ms is the largest step for which halving it moves the end of a
// 10 s brake-and-swerve manoeuvre by under 1 mm on every surface
// (tests/test_vehicle.cpp).
inline constexpr double default_step_s = 0.001;

// Below this forward speed a car is at rest: it stays there for the rest of
// the run (it never reverses; the drive that held the initial speed is off).
inline constexpr double stop_speed_mps = 0.05;

// The actuator limits of a configuration at a given step.
ActuatorModel actuator_model(const VehicleConfig& cfg, double peak_friction, double step_s);

class Simulator {
 public:
  // The car cruises at `cruise_speed_mps` (its drive force holds it) and
  // starts there, straight, in the lane centre, or at `start`.
  Simulator(Model model, const VehicleConfig& cfg, Surface surface, double cruise_speed_mps, double step_s,
            const std::optional<VehicleStart>& start = {});

  // Advance one step; `command` is the driver's wish for the end of the step.
  void step(const Input& command);
  // Put the body where an observer says it is, the actuators as they are (a
  // predictor's model corrected by what is sensed).
  void set_state(const State& s) { state_ = s; }

  double time_s() const { return static_cast<double>(steps_) * step_s_; }
  double step_s() const { return step_s_; }
  std::size_t steps() const { return steps_; }
  const State& state() const { return state_; }
  const Input& applied() const { return applied_; }  // at the road wheels, now
  bool stopped() const { return stopped_; }
  double stop_time_s() const { return stop_time_s_; }
  const ModelParams& params() const { return params_; }
  Model model() const { return model_; }
  // Tyre quantities and the state derivative at the current instant.
  Forces forces(State* derivative_out = nullptr) const;

 private:
  Simulator(Model model, const VehicleConfig& cfg, Surface surface, double cruise_speed_mps, double step_s,
            const VehicleStart& start);

  Model model_;
  ModelParams params_;
  double step_s_;
  ActuatorModel actuator_model_;
  Actuator actuator_;
  State state_{};
  Input applied_{};
  std::size_t steps_ = 0;
  bool stopped_ = false;
  double stop_time_s_;
};

}  // namespace swerve
