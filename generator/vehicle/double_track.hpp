#pragma once
// The double-track model (docs/double-track.md): the single-track model's
// rigid body on four wheels. Quasi-static load transfer, longitudinal
// (m a_x h / L, estimated as the single-track model does) and lateral
// (m a_y h / t, split between the axles by the roll stiffnesses); a degressive
// peak friction D(Fz) per wheel; the ideal-ABS brake cap, the friction ellipse
// and the magic formula per wheel; Ackermann steering. It has the single-track
// model's state and input, so every integrator, the batch path and the
// optimiser take it as they are. With a zero track, no load sensitivity and
// no lateral transfer it is the single-track model (tests/test_double_track.cpp).
#include "generator/vehicle/single_track.hpp"

namespace swerve {

namespace detail {

// D (1 + s (Fz - Fz0) / Fz0), never below zero: the peak friction of a wheel under load fz.
template <class T>
T wheel_peak_friction(const T& fz_n, const ModelParams& p) {
  const T relative = (fz_n - p.nominal_wheel_load_n) / p.nominal_wheel_load_n;
  return p.tyre.D * lane::max(T(0.0), 1.0 + p.tyre_load_sensitivity * relative);
}

// One wheel's forces in its own frame, at load fz_n, from its share of the
// drive and of the brake demand and its magic-formula shape.
template <class T>
struct WheelForces {
  T fz_n, fx_n, fy_n;
};

template <class T>
WheelForces<T> wheel_forces(const T& fz_n, const T& drive_n, const T& brake_demand_n, const T& shape,
                            const T& rolling_coefficient, const ModelParams& p) {
  const T peak_n = wheel_peak_friction(fz_n, p) * fz_n;
  const T roll_n = rolling_coefficient * fz_n;
  const T fx_n = drive_n - capped_brake_n(brake_demand_n, peak_n, roll_n, p) - roll_n;
  const T scale = ellipse_scale(fx_n, peak_n, p);
  return {fz_n, fx_n, peak_n * shape * scale};
}

// The left wheel's share of an axle load after a lateral transfer `transfer_n`
// towards the right (positive when the car accelerates to the left); the
// right wheel carries the rest, so the axle keeps its load when a wheel lifts.
template <class T>
T left_wheel_load_n(const T& axle_n, const T& transfer_n) {
  return lane::min(axle_n, lane::max(T(0.0), 0.5 * axle_n - transfer_n));
}

}  // namespace detail

template <class T>
BasicState<T> double_track_derivative(const BasicState<T>& s, const BasicInput<T>& u, const ModelParams& p,
                                      BasicForces<T>* forces = nullptr) {
  const double L = p.a_m + p.b_m, ht = p.half_track_m;
  const T vx = s.vx_mps, vy = s.vy_mps, r = s.r_radps, delta = u.steer_rad;
  const T brake = lane::max(u.brake_n, T(0.0));
  const T f_aero = p.aero_n_per_mps2 * vx * vx;
  const T f_roll = rolling_coefficient(vx, p);
  const T drive = p.switches.drive_release ? lane::max(T(0.0), p.drive_force_n - brake) : T(p.drive_force_n);
  // Per wheel: half an axle's brake demand; the rear wheels share the drive (an open differential).
  const T demand_f = 0.5 * (p.brake_front_share * brake), demand_r = 0.5 * ((1.0 - p.brake_front_share) * brake);
  const T drive_w = 0.5 * drive;

  // Ackermann steering: both front wheels turn about one point on the rear
  // axle's line, tan d_left = L tan d / (L - t/2 tan d); written with atan2's
  // arguments so that no angle up to full lock is singular.
  T sd, cd;
  lane::sincos(delta, sd, cd);
  const T along_l = L * cd - ht * sd, along_r = L * cd + ht * sd, across = L * sd;
  const T norm_l = lane::sqrt(along_l * along_l + across * across);
  const T norm_r = lane::sqrt(along_r * along_r + across * across);
  const T cos_l = along_l / norm_l, sin_l = across / norm_l, cos_r = along_r / norm_r, sin_r = across / norm_r;

  // Slip angles: the wheel's heading less its velocity's, (vx - r y, vy + r x) at the wheel.
  const T vy_front = vy + p.a_m * r, vy_rear = vy - p.b_m * r;
  const T alpha_fl = lane::atan2(across, along_l) - lane::atan2(vy_front, vx - ht * r);
  const T alpha_fr = lane::atan2(across, along_r) - lane::atan2(vy_front, vx + ht * r);
  const T alpha_rl = -lane::atan2(vy_rear, vx - ht * r);
  const T alpha_rr = -lane::atan2(vy_rear, vx + ht * r);
  const T shape_fl = magic_formula_shape(alpha_fl, p.tyre), shape_fr = magic_formula_shape(alpha_fr, p.tyre);
  const T shape_rl = magic_formula_shape(alpha_rl, p.tyre), shape_rr = magic_formula_shape(alpha_rr, p.tyre);

  struct Wheels {
    detail::WheelForces<T> fl, fr, rl, rr;
  };
  // The four wheels' forces at the loads that accelerations (ax, ay) transfer.
  auto wheels_at = [&](const T& front_axle_n, const T& rear_axle_n, const T& ay_mps2) {
    T transfer_f = T(0.0), transfer_r = T(0.0);
    if (p.switches.lateral_load_transfer) {
      const T roll_moment = p.mass_kg * ay_mps2 * p.cg_height_m / (2.0 * ht);
      transfer_f = p.roll_stiffness_front_share * roll_moment;
      transfer_r = (1.0 - p.roll_stiffness_front_share) * roll_moment;
    }
    const T fz_fl = detail::left_wheel_load_n(front_axle_n, transfer_f);
    const T fz_rl = detail::left_wheel_load_n(rear_axle_n, transfer_r);
    return Wheels{detail::wheel_forces(fz_fl, T(0.0), demand_f, shape_fl, f_roll, p),
                  detail::wheel_forces(front_axle_n - fz_fl, T(0.0), demand_f, shape_fr, f_roll, p),
                  detail::wheel_forces(fz_rl, drive_w, demand_r, shape_rl, f_roll, p),
                  detail::wheel_forces(rear_axle_n - fz_rl, drive_w, demand_r, shape_rr, f_roll, p)};
  };
  // Body-frame force sums: longitudinal, lateral, and the yaw moment about the CG.
  struct Body {
    T fx_n, fy_n, mz_nm;
  };
  auto body_of = [&](const Wheels& w) {
    const T fxb_fl = w.fl.fx_n * cos_l - w.fl.fy_n * sin_l, fyb_fl = w.fl.fx_n * sin_l + w.fl.fy_n * cos_l;
    const T fxb_fr = w.fr.fx_n * cos_r - w.fr.fy_n * sin_r, fyb_fr = w.fr.fx_n * sin_r + w.fr.fy_n * cos_r;
    const T fy_front = fyb_fl + fyb_fr, fy_rear = w.rl.fy_n + w.rr.fy_n;
    return Body{fxb_fl + fxb_fr + w.rl.fx_n + w.rr.fx_n, fy_front + fy_rear,
                p.a_m * fy_front - p.b_m * fy_rear + ht * (fxb_fr - fxb_fl + w.rr.fx_n - w.rl.fx_n)};
  };
  // Summed by axle first: with one track the axle sums are exact, so the load
  // estimate keeps the single-track model's bits (the friction ellipse's
  // sqrt(1 - u^2) turns one ulp at u = 1 into 1e-8).
  auto wheel_fx_sum = [](const Wheels& w) { return (w.fl.fx_n + w.fr.fx_n) + (w.rl.fx_n + w.rr.fx_n); };

  // The loads depend on the accelerations, which depend on the forces, which
  // depend on the loads: one fixed-point pass from the static loads and the
  // steady-state a_y = vx r. The shapes above do not depend on the loads, so
  // the pass repeats only the cheap part.
  T fz_f = T(p.static_loads.front_n), fz_r = T(p.static_loads.rear_n);
  Wheels w = wheels_at(fz_f, fz_r, vx * r);
  const T ay_est = body_of(w).fy_n / p.mass_kg;
  if (p.switches.load_transfer) {
    // The single-track model's estimate of a_x: the wheels' own longitudinal forces.
    const T ax_est = (wheel_fx_sum(w) - f_aero) / p.mass_kg;
    const T transfer = -p.mass_kg * ax_est * (p.cg_height_m / L);
    fz_f = lane::max(T(0.0), fz_f + transfer);
    fz_r = lane::max(T(0.0), fz_r - transfer);
  }
  w = wheels_at(fz_f, fz_r, ay_est);
  const Body body = body_of(w);

  const T ax_body = (body.fx_n - f_aero) / p.mass_kg;  // = dvx/dt - r vy
  const T ay_body = body.fy_n / p.mass_kg;             // = dvy/dt + r vx
  const T yaw_acc = body.mz_nm / p.yaw_inertia_kgm2;

  // Below walking pace, the single-track model's kinematic blend.
  const T ax_kin = (wheel_fx_sum(w) - f_aero) / p.mass_kg;
  const detail::Blended<T> b = detail::blend_kinematic(s, delta, sd, cd, {ax_body, ay_body, yaw_acc, ax_kin}, p);
  if (forces) {
    *forces = {0.5 * (alpha_fl + alpha_fr),
               0.5 * (alpha_rl + alpha_rr),
               w.fl.fz_n + w.fr.fz_n,
               w.rl.fz_n + w.rr.fz_n,
               w.fl.fx_n + w.fr.fx_n,
               w.rl.fx_n + w.rr.fx_n,
               w.fl.fy_n + w.fr.fy_n,
               w.rl.fy_n + w.rr.fy_n,
               b.ax_mps2,
               b.ay_mps2};
  }
  return b.d;
}

}  // namespace swerve
