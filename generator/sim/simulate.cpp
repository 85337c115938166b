#include "generator/sim/simulate.hpp"

#include <algorithm>
#include <cmath>

#include "generator/geometry/contact.hpp"

namespace swerve {

Sample sample_of(const Simulator& sim, const Scenario& sc, const VehicleParams& v) {
  State d;
  const Forces f = sim.forces(&d);
  const State& s = sim.state();
  Sample o;
  o.t_s = sim.time_s();
  o.x_m = s.x_m;
  o.y_m = s.y_m;
  o.psi_rad = s.psi_rad;
  o.vx_mps = s.vx_mps;
  o.vy_mps = s.vy_mps;
  // The point model carries no yaw-rate state: its heading rate is the derivative of psi.
  o.r_radps = d.psi_rad;
  o.steer_rad = sim.applied().steer_rad;
  o.brake_n = sim.applied().brake_n;
  o.alpha_f_rad = f.alpha_f_rad;
  o.alpha_r_rad = f.alpha_r_rad;
  o.fx_f_n = f.fx_f_n;
  o.fx_r_n = f.fx_r_n;
  o.fy_f_n = f.fy_f_n;
  o.fy_r_n = f.fy_r_n;
  o.fz_f_n = f.fz_f_n;
  o.fz_r_n = f.fz_r_n;
  o.ax_mps2 = f.ax_mps2;
  o.ay_mps2 = f.ay_mps2;
  o.beta_rad = s.vx_mps > 0.0 ? std::atan2(s.vy_mps, s.vx_mps) : 0.0;
  const Rect car = car_rect(s, v);
  o.road_excess_m = road_excess_m(car, sc.road);
  if (sc.obstacle) {
    const Rect obs = obstacle_rect(*sc.obstacle, v, sc.road, o.t_s);
    const Contact c = contact(car, obs, std::numeric_limits<double>::infinity());
    o.obstacle_x_m = obs.centre_x_m;
    o.clearance_m = c.clearance_m;
    o.overlap_area_m2 = c.overlap_area_m2;
  }
  return o;
}

Trajectory simulate(Model model, const VehicleConfig& cfg, const Scenario& sc, const SimSettings& settings,
                    const std::function<Input(double)>& command,
                    const std::function<void(const Simulator&)>& each_step) {
  Simulator sim(model, cfg, sc.surface, sc.speed_mps, settings.step_s, sc.start);
  const auto steps = static_cast<std::size_t>(std::llround(settings.duration_s / settings.step_s));
  const auto every = std::max<std::size_t>(1, std::llround(settings.output_interval_s / settings.step_s));
  Trajectory out;
  out.has_obstacle = sc.obstacle.has_value();
  out.samples.reserve(steps / every + 2);
  out.samples.push_back(sample_of(sim, sc, cfg.vehicle));
  for (std::size_t k = 1; k <= steps; ++k) {
    if (each_step) each_step(sim);
    sim.step(command(static_cast<double>(k) * settings.step_s));
    if (k % every == 0 || k == steps) out.samples.push_back(sample_of(sim, sc, cfg.vehicle));
  }
  out.stopped = sim.stopped();
  out.stop_time_s = sim.stop_time_s();
  return out;
}

Trajectory simulate_open_road(Model model, const VehicleConfig& cfg, Surface surface, double speed_mps,
                              double duration_s, double step_s, const std::function<Input(double)>& command) {
  Scenario sc;
  sc.speed_mps = speed_mps;
  sc.surface = surface;
  SimSettings st;
  st.step_s = step_s;
  st.duration_s = duration_s;
  return simulate(model, cfg, sc, st, command);
}

}  // namespace swerve
