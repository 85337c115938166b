#include "bench/anchor/single_track_anchor.hpp"

#include <algorithm>
#include <cmath>

namespace swerve::anchor {

namespace {

double lateral_force(double alpha, double fz, const TyreParams& t) {
  const double ba = t.B * alpha;
  return t.D * fz * std::sin(t.C * std::atan(ba - t.E * (ba - std::atan(ba))));
}

AnchorState derivative(const AnchorState& s, double delta, double brake, const ModelParams& p) {
  const double L = p.a_m + p.b_m, m = p.mass_kg;
  const double v100 = s.vx * 0.036, v2 = v100 * v100;
  const double f_roll = p.fr0 + p.fr1 * v100 + p.fr4 * v2 * v2;
  const double f_aero = p.aero_n_per_mps2 * s.vx * s.vx;
  const double drive = std::max(0.0, p.drive_force_n - brake);
  const double demand_f = p.brake_front_share * brake, demand_r = brake - demand_f;
  const double D = p.tyre.D;

  double fz_f = p.static_loads.front_n, fz_r = p.static_loads.rear_n;
  auto fx = [&](double& fx_f, double& fx_r) {
    const double roll_f = f_roll * fz_f, roll_r = f_roll * fz_r;
    fx_f = -std::max(0.0, std::min(demand_f, D * fz_f - roll_f)) - roll_f;
    fx_r = drive - std::max(0.0, std::min(demand_r, D * fz_r - roll_r)) - roll_r;
  };
  double fx_f, fx_r;
  fx(fx_f, fx_r);
  const double transfer = -(fx_f + fx_r - f_aero) * (p.cg_height_m / L);
  fz_f = std::max(0.0, fz_f + transfer);
  fz_r = std::max(0.0, fz_r - transfer);
  fx(fx_f, fx_r);

  const double alpha_f = delta - std::atan2(s.vy + p.a_m * s.r, s.vx);
  const double alpha_r = -std::atan2(s.vy - p.b_m * s.r, s.vx);
  const double u_f = fx_f / std::max(D * fz_f, 1e-9), u_r = fx_r / std::max(D * fz_r, 1e-9);
  const double fy_f = lateral_force(alpha_f, fz_f, p.tyre) * std::sqrt(std::max(0.0, 1.0 - u_f * u_f));
  const double fy_r = lateral_force(alpha_r, fz_r, p.tyre) * std::sqrt(std::max(0.0, 1.0 - u_r * u_r));

  const double cd = std::cos(delta), sd = std::sin(delta);
  const double ax_body = (fx_r + fx_f * cd - fy_f * sd - f_aero) / m;
  const double ay_body = (fy_r + fx_f * sd + fy_f * cd) / m;
  const double yaw_acc = (p.a_m * (fy_f * cd + fx_f * sd) - p.b_m * fy_r) / p.yaw_inertia_kgm2;

  // Kinematic blend below dynamic_above_mps (as the product does).
  const double r_kin = s.vx * std::tan(delta) / L, vy_kin = p.b_m * r_kin;
  const double tau = p.kinematic_time_constant_s;
  const double w = std::clamp((s.vx - p.kinematic_below_mps) / (p.dynamic_above_mps - p.kinematic_below_mps), 0.0, 1.0);
  const double ax_kin = (fx_f + fx_r - f_aero) / m;

  const double cp = std::cos(s.psi), sp = std::sin(s.psi);
  return {s.vx * cp - s.vy * sp,
          s.vx * sp + s.vy * cp,
          s.r,
          w * (ax_body + s.r * s.vy) + (1.0 - w) * ax_kin,
          w * (ay_body - s.r * s.vx) + (1.0 - w) * (vy_kin - s.vy) / tau,
          w * yaw_acc + (1.0 - w) * (r_kin - s.r) / tau};
}

AnchorState add(const AnchorState& s, const AnchorState& d, double h) {
  return {s.x + h * d.x, s.y + h * d.y, s.psi + h * d.psi, s.vx + h * d.vx, s.vy + h * d.vy, s.r + h * d.r};
}

}  // namespace

AnchorState rk4_step(const AnchorState& s, double steer, double brake, double dt, const ModelParams& p) {
  const AnchorState k1 = derivative(s, steer, brake, p);
  const AnchorState k2 = derivative(add(s, k1, 0.5 * dt), steer, brake, p);
  const AnchorState k3 = derivative(add(s, k2, 0.5 * dt), steer, brake, p);
  const AnchorState k4 = derivative(add(s, k3, dt), steer, brake, p);
  const double w = dt / 6.0;
  return {s.x + w * (k1.x + 2.0 * (k2.x + k3.x) + k4.x),           s.y + w * (k1.y + 2.0 * (k2.y + k3.y) + k4.y),
          s.psi + w * (k1.psi + 2.0 * (k2.psi + k3.psi) + k4.psi), s.vx + w * (k1.vx + 2.0 * (k2.vx + k3.vx) + k4.vx),
          s.vy + w * (k1.vy + 2.0 * (k2.vy + k3.vy) + k4.vy),      s.r + w * (k1.r + 2.0 * (k2.r + k3.r) + k4.r)};
}

}  // namespace swerve::anchor
