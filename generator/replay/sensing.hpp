#pragma once
// What a controller knows of the world, as a car's sensors and estimators
// would give it, against the simulator's truth:
//  - the obstacle track (radar/camera): position and speed with white
//    Gaussian noise, reported `latency` late, and the lead's deceleration
//    either given or estimated from the sensed speeds;
//  - the car's belief about its tyres: the surface's peak friction with a
//    relative bias (mu_hat = (1 + bias) mu), and the tyre shape (Pacejka B,
//    C, E) from a nominal table (swerve's default car) instead of the
//    simulated car's own.
// The defaults are exact sensing.
#include <cstdint>

#include "generator/sim/scenario.hpp"
#include "generator/util/random.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

// The obstacle as a sensor reports it at one instant (ground frame).
struct SensedObstacle {
  bool present = false;
  double rear_x_m = 0.0;    // rear face position along the road
  double centre_y_m = 0.0;  // centre across the road
  double width_m = 0.0;
  double length_m = 0.0;
  double speed_mps = 0.0;   // along +x
  double decel_mps2 = 0.0;  // >= 0 while it brakes (a radar's range-rate derivative), 0 once stopped
};

// Where the scenario's obstacle truly is at time t (obstacle_rect, obstacle_speed_mps).
SensedObstacle sense_obstacle(const Scenario& scenario, const VehicleParams& vehicle, double t_s);

// Standard deviations of the obstacle track's errors at obstacle_noise = 1:
// roughly an automotive radar's range and range-rate accuracy and a camera's
// lateral position.
struct ObstacleNoiseSigmas {
  double x_m = 0.25, y_m = 0.1, speed_mps = 0.1;
};

struct SensingSettings {
  double obstacle_noise = 0.0;  // multiple of ObstacleNoiseSigmas; 0 = exact
  ObstacleNoiseSigmas obstacle_sigmas;
  double obstacle_latency_s = 0.0;   // the track reports the obstacle as it was this long ago
  double friction_bias = 0.0;        // the controller's mu starts at (1 + bias) times the surface's, bias in (-1, 1)
  bool nominal_tyres = false;        // the controller assumes the default car's tyre shape on each surface
  bool estimate_lead_decel = false;  // the lead's deceleration from the sensed speeds, not given
  // The estimate's low-pass filter on the differentiated speed.
  double decel_filter_time_constant_s = 0.3;
};

// Throws InputError naming the setting (sensing.obstacle_noise, ...).
void validate(const SensingSettings& s);

// The vehicle configuration the controller is given: the truth with every
// surface's peak friction biased and, with nominal_tyres, the tyre shapes
// replaced by the default car's.
VehicleConfig believed_vehicle(const VehicleConfig& truth, const SensingSettings& s);

// Domain randomisation for training (DAgger's replays): each scenario drawn
// its own sensing, uniformly up to these bounds, so that the states a
// controller learns from include those its sensing errors lead to. All 0:
// off (the base settings as given).
struct SensingRandomisation {
  double friction_bias_max = 0.0;  // bias ~ U(-max, max)
  double noise_max = 0.0;          // ego and obstacle noise multiples ~ U(0, max)
  double latency_max_s = 0.0;      // obstacle latency ~ U(0, max)
  double lead_decel_share = 0.0;   // the share of scenarios that estimate the lead's deceleration
  bool active() const {
    return friction_bias_max > 0.0 || noise_max > 0.0 || latency_max_s > 0.0 || lead_decel_share > 0.0;
  }
};
// Throws InputError naming the option (--dagger-friction-bias-max, ...).
void validate(const SensingRandomisation& r);

// One scenario's obstacle track, sampled at the control instants in order.
class ObstacleSensor {
 public:
  ObstacleSensor(const SensingSettings& s, std::uint64_t seed) : s_(s), gaussian_(seed) {}
  SensedObstacle sense(const Scenario& sc, const VehicleParams& v, double t_s);

 private:
  SensingSettings s_;
  Gaussian gaussian_;
  double last_t_s_ = 0.0, last_speed_mps_ = 0.0, decel_mps2_ = 0.0;
  bool started_ = false;
};

}  // namespace swerve
