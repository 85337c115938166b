#pragma once
// The single-track ("bicycle") model of docs/method.md §3.3 with Pacejka lateral tyre
// forces: a pure function derivative(state, input, params). Written once as a
// template so the scalar reference and the SIMD batch path are the same code.
#include "generator/vehicle/lane_math.hpp"
#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve {

// Everything a model's derivative needs for one run, resolved from a
// VehicleConfig, a surface and the initial speed (which fixes the drive force).
struct ModelParams {
  double mass_kg, yaw_inertia_kgm2, a_m, b_m, cg_height_m, gravity_mps2;
  // The double-track model's: half the track, the front share of the roll
  // stiffness, the tyre load sensitivity and the load Fz0 it is relative to.
  double half_track_m, roll_stiffness_front_share, tyre_load_sensitivity, nominal_wheel_load_n;
  double aero_n_per_mps2;  // 1/2 rho A Cw
  double fr0, fr1, fr4;
  double brake_front_share;
  AxleLoads static_loads;
  TyreParams tyre;
  ModelSwitches switches;
  // Holds the initial speed (thesis eq. 2.21). With drive_release the brake
  // first cancels it (the driver lifts off as the brake comes on): a switch
  // at the first newton of brake would be a force step that makes every
  // fixed-step integrator first-order accurate.
  double drive_force_n;
  // Below kinematic_below_mps the slip-angle formulas are stiff and, at rest,
  // singular: the lateral dynamics blend into a kinematic single-track model
  // between the two speeds (CommonRoad does the same below 0.1 m/s).
  double kinematic_below_mps = 1.0;
  double dynamic_above_mps = 2.0;
  double kinematic_time_constant_s = 0.02;
};

ModelParams resolve_model_params(const VehicleConfig& cfg, Surface surface, double initial_speed_mps);

// f_R(V), V the forward speed (the thesis's fit takes km/h).
template <class T>
T rolling_coefficient(const T& vx_mps, const ModelParams& p) {
  const T v100 = vx_mps * (3.6 / 100.0);
  const T v2 = v100 * v100;
  return p.fr0 + p.fr1 * v100 + p.fr4 * (v2 * v2);
}

namespace detail {
// Brake force an axle or a wheel can transmit on top of its rolling resistance
// before it reaches its friction cap, the peak force mu Fz (ideal ABS);
// uncapped without the friction ellipse.
template <class T>
T capped_brake_n(const T& demand_n, const T& peak_n, const T& rolling_n, const ModelParams& p) {
  if (!p.switches.friction_ellipse) return demand_n;
  return lane::max(T(0.0), lane::min(demand_n, peak_n - rolling_n));
}
// The friction ellipse: the share of the lateral peak a longitudinal force fx leaves.
template <class T>
T ellipse_scale(const T& fx_n, const T& peak_n, const ModelParams& p) {
  if (!p.switches.friction_ellipse) return T(1.0);
  const T u = fx_n / lane::max(peak_n, T(1e-9));
  return lane::sqrt(lane::max(T(0.0), T(1.0) - u * u));
}

// The body's derivative from its accelerations, blended at low speed into the
// kinematic single-track model (no tyre slip, so the yaw rate and lateral
// speed follow the steer and the dynamics relax onto them): every planar model
// with tyres ends so.
template <class T>
struct BodyAccelerations {
  T ax_body, ay_body;  // body frame: dvx/dt - r vy and dvy/dt + r vx
  T yaw_acc;
  T ax_kin;  // the kinematic model's dvx/dt
};
template <class T>
struct Blended {
  BasicState<T> d;
  T ax_mps2, ay_mps2;  // the CG's body-frame accelerations, blended alike
};
template <class T>
Blended<T> blend_kinematic(const BasicState<T>& s, const T& delta, const T& sin_delta, const T& cos_delta,
                           const BodyAccelerations<T>& a, const ModelParams& p) {
  const double L = p.a_m + p.b_m;
  const T vx = s.vx_mps, vy = s.vy_mps, r = s.r_radps;
  const T r_kin = vx * lane::tan(delta, sin_delta, cos_delta) / L;
  const T vy_kin = p.b_m * r_kin;
  const T tau = T(p.kinematic_time_constant_s);
  const T w = lane::min(
      T(1.0), lane::max(T(0.0), (vx - p.kinematic_below_mps) / (p.dynamic_above_mps - p.kinematic_below_mps)));
  Blended<T> out;
  T sp, cp;
  lane::sincos(s.psi_rad, sp, cp);
  out.d.x_m = vx * cp - vy * sp;
  out.d.y_m = vx * sp + vy * cp;
  out.d.psi_rad = r;
  out.d.vx_mps = w * (a.ax_body + r * vy) + (1.0 - w) * a.ax_kin;
  out.d.vy_mps = w * (a.ay_body - r * vx) + (1.0 - w) * (vy_kin - vy) / tau;
  out.d.r_radps = w * a.yaw_acc + (1.0 - w) * (r_kin - r) / tau;
  out.ax_mps2 = w * a.ax_body + (1.0 - w) * a.ax_kin;
  out.ay_mps2 = w * a.ay_body + (1.0 - w) * (vx * r_kin);
  return out;
}
}  // namespace detail

// Body-frame Newton-Euler equations; `forces`, when given, receives the tyre
// quantities behind the derivative.
template <class T>
BasicState<T> derivative(const BasicState<T>& s, const BasicInput<T>& u, const ModelParams& p,
                         BasicForces<T>* forces = nullptr) {
  const double L = p.a_m + p.b_m;
  const T vx = s.vx_mps, vy = s.vy_mps, r = s.r_radps, delta = u.steer_rad;
  const T brake = lane::max(u.brake_n, T(0.0));
  const T f_aero = p.aero_n_per_mps2 * vx * vx;
  const T f_roll = rolling_coefficient(vx, p);
  const T drive = p.switches.drive_release ? lane::max(T(0.0), p.drive_force_n - brake) : T(p.drive_force_n);
  const T demand_f = p.brake_front_share * brake, demand_r = (1.0 - p.brake_front_share) * brake;

  auto longitudinal = [&](const T& fz_f, const T& fz_r, T& fx_f, T& fx_r) {
    const T roll_f = f_roll * fz_f, roll_r = f_roll * fz_r;
    fx_f = -detail::capped_brake_n(demand_f, p.tyre.D * fz_f, roll_f, p) - roll_f;
    fx_r = drive - detail::capped_brake_n(demand_r, p.tyre.D * fz_r, roll_r, p) - roll_r;
  };

  T fz_f = T(p.static_loads.front_n), fz_r = T(p.static_loads.rear_n), fx_f, fx_r;
  longitudinal(fz_f, fz_r, fx_f, fx_r);
  if (p.switches.load_transfer) {
    // One fixed-point pass on a_x: the loads depend on the deceleration, which
    // depends on the capped brake forces, which depend on the loads.
    const T ax_est = (fx_f + fx_r - f_aero) / p.mass_kg;
    const T transfer = -p.mass_kg * ax_est * (p.cg_height_m / L);
    fz_f = lane::max(T(0.0), fz_f + transfer);
    fz_r = lane::max(T(0.0), fz_r - transfer);
    longitudinal(fz_f, fz_r, fx_f, fx_r);
  }

  const T alpha_f = delta - lane::atan2(vy + p.a_m * r, vx);
  const T alpha_r = -lane::atan2(vy - p.b_m * r, vx);
  const T fy_f = magic_formula_lateral_n(alpha_f, fz_f, p.tyre) * detail::ellipse_scale(fx_f, p.tyre.D * fz_f, p);
  const T fy_r = magic_formula_lateral_n(alpha_r, fz_r, p.tyre) * detail::ellipse_scale(fx_r, p.tyre.D * fz_r, p);

  T sd, cd;
  lane::sincos(delta, sd, cd);
  const T ax_body = (fx_r + fx_f * cd - fy_f * sd - f_aero) / p.mass_kg;  // = dvx/dt - r vy
  const T ay_body = (fy_r + fx_f * sd + fy_f * cd) / p.mass_kg;           // = dvy/dt + r vx
  const T yaw_acc = (p.a_m * (fy_f * cd + fx_f * sd) - p.b_m * fy_r) / p.yaw_inertia_kgm2;

  const T ax_kin = (fx_f + fx_r - f_aero) / p.mass_kg;
  const detail::Blended<T> b = detail::blend_kinematic(s, delta, sd, cd, {ax_body, ay_body, yaw_acc, ax_kin}, p);
  if (forces) *forces = {alpha_f, alpha_r, fz_f, fz_r, fx_f, fx_r, fy_f, fy_r, b.ax_mps2, b.ay_mps2};
  return b.d;
}

}  // namespace swerve
