#pragma once
#include <limits>

#include "generator/vehicle/lane_math.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

// The shape of Pacejka's magic formula, no shifts: the lateral force per unit
// peak, sin(C atan(B a - E (B a - atan(B a)))), slip angle a in radians.
template <class T>
T magic_formula_shape(const T& slip_rad, const TyreParams& t) {
  const T ba = t.B * slip_rad;
  return lane::sin(t.C * lane::atan(ba - t.E * (ba - lane::atan(ba))));
}

// The lateral force of an axle or a wheel: Fy = D Fz shape(a).
template <class T>
T magic_formula_lateral_n(const T& slip_rad, const T& fz_n, const TyreParams& t) {
  return t.D * fz_n * magic_formula_shape(slip_rad, t);
}

// The smallest slip angle at which the lateral force reaches `fraction` of
// its peak D Fz (bisection on the rising branch; +inf if it never does, as
// for the thesis's wet curve with C = 1.3 and E = 1 above ~0.965).
inline double slip_at_force_fraction_rad(const TyreParams& t, double fraction) {
  double lo = 0.0, hi = 1.5;
  if (magic_formula_lateral_n(hi, 1.0, t) < fraction * t.D) {
    // Beyond the peak the curve falls again: search only up to the peak.
    double peak_alpha = 0.0, peak = 0.0;
    for (double a = 0.0; a <= 1.5; a += 1e-3) {
      const double f = magic_formula_lateral_n(a, 1.0, t);
      if (f > peak) peak = f, peak_alpha = a;
    }
    if (peak < fraction * t.D) return std::numeric_limits<double>::infinity();
    hi = peak_alpha;
  }
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (magic_formula_lateral_n(mid, 1.0, t) < fraction * t.D ? lo : hi) = mid;
  }
  return hi;
}

// `count` time constants of the car's yaw and side-slip response to steer,
// count v / (g B C D) (B C D is the tyre's cornering stiffness per unit
// load): on snow six times dry's. One expression, so the horizon keeps its bits.
inline double lateral_time_constants_s(double count, double speed_mps, const TyreParams& t, double gravity_mps2) {
  return count * speed_mps / (gravity_mps2 * t.B * t.C * t.D);
}

}  // namespace swerve
