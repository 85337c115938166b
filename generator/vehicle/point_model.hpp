#pragma once
// The point model of docs/method.md §3.2 (thesis §2.1): all mass at the CG, the car
// points where it goes. It exists to tune and test the optimiser quickly.
//
// The thesis leaves the lateral-force constant A of F_lat = A delta open. We
// take A = m v^2 / L: then the small-angle lateral acceleration v^2 delta / L
// equals the single-track model's steady state, which for this car is exactly
// neutral steer (identical tyres, cornering stiffness proportional to load).
// The force saturates at the friction ellipse D m g sqrt(1 - (F_long / D m g)^2).
#include "generator/vehicle/single_track.hpp"

namespace swerve {

// The state reuses the single-track layout: vx is the speed along the heading
// psi, vy stays 0, and r holds the heading rate of the last derivative.
template <class T>
BasicState<T> point_derivative(const BasicState<T>& s, const BasicInput<T>& u, const ModelParams& p,
                               BasicForces<T>* forces = nullptr) {
  const double L = p.a_m + p.b_m, weight = p.mass_kg * p.gravity_mps2, grip = p.tyre.D * weight;
  const T v = s.vx_mps;
  const T brake_demand = lane::max(u.brake_n, T(0.0));
  const T roll = rolling_coefficient(v, p) * weight;
  const T brake = p.switches.friction_ellipse ? lane::min(brake_demand, T(grip) - roll) : brake_demand;
  const T drive = p.switches.drive_release ? lane::max(T(0.0), p.drive_force_n - brake_demand) : T(p.drive_force_n);
  const T f_long = drive - brake - roll - p.aero_n_per_mps2 * v * v;
  const T u_long = f_long / grip;
  const T lat_cap =
      p.switches.friction_ellipse ? grip * lane::sqrt(lane::max(T(0.0), T(1.0) - u_long * u_long)) : T(grip);
  // Heading rate v delta / L, limited so that m v psi_dot stays within the cap.
  const T rate_cap = lat_cap / (p.mass_kg * lane::max(v, T(1e-3)));
  const T heading_rate = lane::max(-rate_cap, lane::min(rate_cap, v * u.steer_rad / L));

  BasicState<T> d;
  T sp, cp;
  lane::sincos(s.psi_rad, sp, cp);
  d.x_m = v * cp;
  d.y_m = v * sp;
  d.psi_rad = heading_rate;
  d.vx_mps = f_long / p.mass_kg;
  d.vy_mps = T(0.0);
  d.r_radps = T(0.0);
  if (forces) {
    const T f_lat = p.mass_kg * v * heading_rate;
    *forces = {T(0.0), T(0.0), T(weight), T(0.0), f_long, T(0.0), f_lat, T(0.0), d.vx_mps, f_lat / p.mass_kg};
  }
  return d;
}

}  // namespace swerve
