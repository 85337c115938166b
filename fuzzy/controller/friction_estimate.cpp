#include "fuzzy/controller/friction_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "generator/vehicle/tyre.hpp"

namespace swerve::fuzzy {

FrictionEstimate::FrictionEstimate(const VehicleParams& vehicle, const TyreParams& believed)
    : vehicle_(vehicle), shape_(believed), prior_(believed.D), mu_(believed.D) {
  shape_.D = 1.0;
  const double m_g = vehicle.mass_kg * vehicle.gravity_mps2, L = vehicle.wheelbase_m();
  fz_front_n_ = m_g * vehicle.cg_to_rear_axle_m / L;
  fz_rear_n_ = m_g * vehicle.cg_to_front_axle_m / L;
}

void FrictionEstimate::update(const State& s, const SensedMotion& motion, double brake_n) {
  const double m = vehicle_.mass_kg, g = vehicle_.gravity_mps2;
  if (brake_n > max_brake_share * m * g || !(s.vx_mps > min_speed_mps)) return;
  const double a = vehicle_.cg_to_front_axle_m, b = vehicle_.cg_to_rear_axle_m;
  const double alpha_f = motion.steer_rad - std::atan2(s.vy_mps + a * s.r_radps, s.vx_mps);
  const double alpha_r = -std::atan2(s.vy_mps - b * s.r_radps, s.vx_mps);
  const double S =
      magic_formula_lateral_n(alpha_f, fz_front_n_, shape_) + magic_formula_lateral_n(alpha_r, fz_rear_n_, shape_);
  if (!(std::fabs(S) >= min_excitation * m * g)) return;
  sum_fs_ += m * motion.ay_mps2 * S;
  sum_ss_ += S * S;
  if (++samples_ >= min_samples) mu_ = std::max(prior_, discount * sum_fs_ / sum_ss_);
}

}  // namespace swerve::fuzzy
