#pragma once
// One scenario driven by a closed-loop controller, or by the plain AEB answer
// (full braking from t = 0), on the same model, actuators and step as the
// optimiser's reference run, measured by the same MetricsAccumulator and
// judged by the same assess() (docs/method.md §10 success).
#include <cstdint>
#include <string>
#include <vector>

#include "generator/manoeuvre/solve.hpp"
#include "generator/replay/controller.hpp"
#include "generator/replay/sensing.hpp"

namespace swerve {

// Standard deviations of the sensing errors at sensor_noise = 1: white
// Gaussian noise added to the ego state the controller sees at each control
// instant (the x error moves the sensed gap). Roughly a good GNSS/IMU fusion
// with lane-camera position; scale them with the option.
// The motion sensors' (an ESC cluster's accelerometers, the steering-angle
// sensor taken to the road wheels) draw from a stream of their own.
struct SensorNoiseSigmas {
  double x_m = 0.1, y_m = 0.05, psi_rad = 0.2 * 3.14159265358979323846 / 180.0;
  double vx_mps = 0.1, vy_mps = 0.05, r_radps = 0.5 * 3.14159265358979323846 / 180.0;
  double ax_mps2 = 0.1, ay_mps2 = 0.1, steer_rad = 0.1 * 3.14159265358979323846 / 180.0;
};

struct ClosedLoopSettings {
  double control_rate_hz = 100.0;  // the controller runs every 1/rate s; commands are held between
  double delay_s = 0.0;            // added pure delay on the controller's commands (reaction time)
  double sensor_noise = 0.0;       // multiple of SensorNoiseSigmas; 0 = exact sensing
  SensorNoiseSigmas sigmas;
  SensingSettings sensing;  // the obstacle track and the controller's beliefs
  std::uint64_t seed = 1;   // noise seed; each scenario derives its own (case_seed)
};

// Throws InputError naming the option: the control period must be a whole
// number (>= 1) of integration steps, the delay in [0, 2] s, the noise in
// [0, 100], and the sensing settings as sensing.hpp's validate() says.
void validate(const ClosedLoopSettings& s, double step_s);

// `base` with one scenario's sensing drawn from `r` by `seed` (the same seed,
// the same draw); `base` itself when r is not active().
ClosedLoopSettings randomised(const ClosedLoopSettings& base, const SensingRandomisation& r, std::uint64_t seed);

// What the controller commanded at its control instants.
struct ControlLog {
  std::vector<std::string> names;  // the controller's log_names()
  std::vector<double> t_s, steer_rad, brake_n;
  std::vector<double> values;  // row-major t_s.size() x names.size()
};

struct DriverRun {
  Trajectory trajectory;
  RunMetrics metrics;
  Assessment assessment;
  ControlLog controls;  // only for a controller
};

// The run's assessment under the settings' objective (wraps assess()).
Assessment assess_run(const RunMetrics& m, const SolveSettings& s);

// `visit`, when given, sees every step's state before the controller does
// (DAgger samples the states the controller visits there).
DriverRun run_closed_loop(const CaseSpec& c, const SolveSettings& s, double horizon_s, Controller& controller,
                          const ClosedLoopSettings& loop, const StepObserver& visit = {});

// Full braking (the actuators' brake_max_n) and no steer from t = 0.
DriverRun run_brake_only(const CaseSpec& c, const SolveSettings& s, double horizon_s);

}  // namespace swerve
