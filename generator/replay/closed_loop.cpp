#include "generator/replay/closed_loop.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "generator/geometry/road.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"

namespace swerve {

namespace {

std::size_t control_period_steps(double rate_hz, double step_s) {
  return static_cast<std::size_t>(std::llround(1.0 / (rate_hz * step_s)));
}

}  // namespace

void validate(const ClosedLoopSettings& s, double step_s) {
  if (!(s.control_rate_hz > 0.0 && s.control_rate_hz <= 1.0 / step_s))
    throw InputError(fmt::format("--control-rate-hz: must be in (0, {:g}] Hz, the integration rate (got {:g})",
                                 1.0 / step_s, s.control_rate_hz));
  const double steps = 1.0 / (s.control_rate_hz * step_s);
  if (std::fabs(steps - std::round(steps)) > 1e-6 * steps)
    throw InputError(
        fmt::format("--control-rate-hz: the control period 1/{:g} s must be a whole number of "
                    "integration steps of {:g} s",
                    s.control_rate_hz, step_s));
  if (!(s.delay_s >= 0.0 && s.delay_s <= 2.0))
    throw InputError(fmt::format("--delay-s: must be between 0 and 2 s (got {:g})", s.delay_s));
  if (!(s.sensor_noise >= 0.0 && s.sensor_noise <= 100.0))
    throw InputError(fmt::format("--sensor-noise: must be between 0 and 100 (got {:g})", s.sensor_noise));
  validate(s.sensing);
}

ClosedLoopSettings randomised(const ClosedLoopSettings& base, const SensingRandomisation& r, std::uint64_t seed) {
  if (!r.active()) return base;
  Rng rng(seed);
  ClosedLoopSettings l = base;
  l.sensing.friction_bias = rng.uniform(-r.friction_bias_max, r.friction_bias_max);
  const double noise = rng.uniform(0.0, r.noise_max);
  l.sensor_noise = noise;
  l.sensing.obstacle_noise = noise;
  l.sensing.obstacle_latency_s = rng.uniform(0.0, r.latency_max_s);
  l.sensing.estimate_lead_decel = rng.uniform() < r.lead_decel_share;
  l.seed = rng.next();
  return l;
}

Assessment assess_run(const RunMetrics& m, const SolveSettings& s) {
  return assess(m, s.objective, s.vehicle.vehicle.gravity_mps2, Road{}.lane_width_m);
}

DriverRun run_closed_loop(const CaseSpec& c, const SolveSettings& s, double horizon_s, Controller& controller,
                          const ClosedLoopSettings& loop, const StepObserver& visit) {
  validate(loop, s.step_s);
  SolveSettings driven = s;
  driven.vehicle.actuators.delay_s += loop.delay_s;
  const std::size_t every = control_period_steps(loop.control_rate_hz, s.step_s);
  const Scenario sc = c.scenario();
  controller.start(sc, believed_vehicle(driven.vehicle, loop.sensing));

  DriverRun out;
  ControlLog& log = out.controls;
  log.names = controller.log_names();
  std::vector<double> row(log.names.size());
  Gaussian noise(case_seed(loop.seed, c));
  // The obstacle track draws from a stream of its own, so adding obstacle
  // noise leaves the ego noise of a seed as it was.
  ObstacleSensor sensor(loop.sensing, case_seed(loop.seed ^ 0x6f62737461636c65ull, c));
  Gaussian motion_noise(case_seed(loop.seed ^ 0x6d6f74696f6e0000ull, c));
  const SensorNoiseSigmas& sd = loop.sigmas;
  const double k = loop.sensor_noise;
  Input held{};
  ReferenceRun run = run_driver(
      c, driven, horizon_s, [&](double) { return held; },
      [&](const Simulator& sim, const RunMetrics& so_far) {
        if (visit) visit(sim, so_far);
        if (sim.steps() % every != 0) return;
        State seen = sim.state();
        if (k > 0.0) {
          seen.x_m += k * sd.x_m * noise();
          seen.y_m += k * sd.y_m * noise();
          seen.psi_rad += k * sd.psi_rad * noise();
          seen.vx_mps += k * sd.vx_mps * noise();
          seen.vy_mps += k * sd.vy_mps * noise();
          seen.r_radps += k * sd.r_radps * noise();
        }
        const Forces f = sim.forces();
        SensedMotion motion{f.ax_mps2, f.ay_mps2, sim.applied().steer_rad};
        if (k > 0.0) {
          motion.ax_mps2 += k * sd.ax_mps2 * motion_noise();
          motion.ay_mps2 += k * sd.ay_mps2 * motion_noise();
          motion.steer_rad += k * sd.steer_rad * motion_noise();
        }
        const SensedObstacle obstacle = sensor.sense(sc, driven.vehicle.vehicle, sim.time_s());
        held = controller.command(sim.time_s(), seen, motion, obstacle, row.empty() ? nullptr : row.data());
        log.t_s.push_back(sim.time_s());
        log.steer_rad.push_back(held.steer_rad);
        log.brake_n.push_back(held.brake_n);
        log.values.insert(log.values.end(), row.begin(), row.end());
      });
  out.trajectory = std::move(run.trajectory);
  out.metrics = run.metrics;
  out.assessment = assess_run(out.metrics, s);
  return out;
}

DriverRun run_brake_only(const CaseSpec& c, const SolveSettings& s, double horizon_s) {
  const double mu = s.vehicle.surfaces.tyre(c.surface, s.vehicle.switches).D;
  const Input full{0.0, resolved_brake_max_n(s.vehicle.actuators, s.vehicle.vehicle, s.vehicle.switches, mu)};
  ReferenceRun run = run_driver(c, s, horizon_s, [&](double) { return full; });
  DriverRun out;
  out.trajectory = std::move(run.trajectory);
  out.metrics = run.metrics;
  out.assessment = assess_run(out.metrics, s);
  return out;
}

}  // namespace swerve
