#pragma once
// Unit conversions that settings files need (they give angles in degrees; the
// code holds radians). Defaults are written through the same factor, so a
// default written out in degrees reads back to the same bits.
#include <numbers>

namespace swerve {

inline constexpr double rad_per_deg = std::numbers::pi / 180.0;

}  // namespace swerve
