#pragma once
#include "generator/vehicle/lane_math.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

// Pacejka's magic formula for the lateral force of an axle, no shifts:
// Fy = D Fz sin(C atan(B a - E (B a - atan(B a)))), slip angle a in radians.
template <class T>
T magic_formula_lateral_n(const T& slip_rad, const T& fz_n, const TyreParams& t) {
  const T ba = t.B * slip_rad;
  return t.D * fz_n * lane::sin(t.C * lane::atan(ba - t.E * (ba - lane::atan(ba))));
}

}  // namespace swerve
