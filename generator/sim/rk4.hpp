#pragma once
// Classic fixed-step Runge-Kutta 4 over the vehicle state, with the input
// varying linearly across the step (so a ramping steer keeps 4th-order accuracy
// in the state and 2nd-order in the input instead of dropping to 1st).
#include "generator/vehicle/state.hpp"

namespace swerve {

template <class T>
BasicState<T> add_scaled(const BasicState<T>& s, const BasicState<T>& d, double h) {
  return {s.x_m + h * d.x_m,       s.y_m + h * d.y_m,       s.psi_rad + h * d.psi_rad,
          s.vx_mps + h * d.vx_mps, s.vy_mps + h * d.vy_mps, s.r_radps + h * d.r_radps};
}

template <class T>
BasicInput<T> midpoint(const BasicInput<T>& a, const BasicInput<T>& b) {
  return {0.5 * (a.steer_rad + b.steer_rad), 0.5 * (a.brake_n + b.brake_n)};
}

// `f(state, input, forces*)` is the model's derivative with its parameters
// bound; `begin_forces`, when given, receives the forces at the start of the
// step. Returns the step's change of the state.
template <class T, class Derivative>
BasicState<T> rk4_increment(const BasicState<T>& s, const BasicInput<T>& u_begin, const BasicInput<T>& u_end, double dt,
                            Derivative&& f, BasicForces<T>* begin_forces = nullptr) {
  const BasicInput<T> u_mid = midpoint(u_begin, u_end);
  const BasicState<T> k1 = f(s, u_begin, begin_forces);
  const BasicState<T> k2 = f(add_scaled(s, k1, 0.5 * dt), u_mid, nullptr);
  const BasicState<T> k3 = f(add_scaled(s, k2, 0.5 * dt), u_mid, nullptr);
  const BasicState<T> k4 = f(add_scaled(s, k3, dt), u_end, nullptr);
  const double w = dt / 6.0;
  BasicState<T> n;
  n.x_m = w * (k1.x_m + 2.0 * (k2.x_m + k3.x_m) + k4.x_m);
  n.y_m = w * (k1.y_m + 2.0 * (k2.y_m + k3.y_m) + k4.y_m);
  n.psi_rad = w * (k1.psi_rad + 2.0 * (k2.psi_rad + k3.psi_rad) + k4.psi_rad);
  n.vx_mps = w * (k1.vx_mps + 2.0 * (k2.vx_mps + k3.vx_mps) + k4.vx_mps);
  n.vy_mps = w * (k1.vy_mps + 2.0 * (k2.vy_mps + k3.vy_mps) + k4.vy_mps);
  n.r_radps = w * (k1.r_radps + 2.0 * (k2.r_radps + k3.r_radps) + k4.r_radps);
  return n;
}

// One step: the state plus rk4_increment.
template <class T, class Derivative>
BasicState<T> rk4_step(const BasicState<T>& s, const BasicInput<T>& u_begin, const BasicInput<T>& u_end, double dt,
                       Derivative&& f, BasicForces<T>* begin_forces = nullptr) {
  const BasicState<T> d = rk4_increment(s, u_begin, u_end, dt, f, begin_forces);
  return {s.x_m + d.x_m,       s.y_m + d.y_m,       s.psi_rad + d.psi_rad,
          s.vx_mps + d.vx_mps, s.vy_mps + d.vy_mps, s.r_radps + d.r_radps};
}

}  // namespace swerve
