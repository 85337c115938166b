#pragma once
// A closed-loop driver as replay sees it: at each control instant it is told
// what the car senses and answers with a steer and brake wish, which is held
// until the next instant. The fuzzy controller (fuzzy/controller/closed_loop.hpp) is one;
// the tests build others. One instance drives one scenario (it may keep state,
// e.g. the side it chose at t = 0); a factory makes one per scenario so runs
// in parallel share nothing.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "generator/replay/sensing.hpp"
#include "generator/sim/scenario.hpp"
#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"

namespace swerve {

// What the car's inertial sensor and steering-angle sensor report at a
// control instant: the body-frame accelerations of the CG and the angle at
// the road wheels (after the actuators' limits and lag).
struct SensedMotion {
  double ax_mps2 = 0.0, ay_mps2 = 0.0;
  double steer_rad = 0.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Once, before the first command, with the scenario as sensed at t = 0 and
  // the vehicle as the controller believes it to be (sensing.hpp's
  // believed_vehicle: the friction estimate it starts from and its nominal
  // tyre shape).
  virtual void start(const Scenario& sc, const VehicleConfig& believed) = 0;
  // The wish for the coming control period, from the sensed ego state, its
  // motion sensors and the obstacle track at time t. `log`, when given,
  // receives log_names().size() values (the features).
  virtual Input command(double t_s, const State& sensed, const SensedMotion& motion, const SensedObstacle& obstacle,
                        double* log) = 0;
  // Names (with units) of the values command() logs.
  virtual std::vector<std::string> log_names() const { return {}; }
};

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

}  // namespace swerve
