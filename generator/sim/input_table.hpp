#pragma once
// A recorded command profile: rows of (t, steer, brake), interpolated linearly
// between rows and held after the last one (and before the first).
#include <algorithm>
#include <vector>

#include "generator/vehicle/state.hpp"

namespace swerve {

struct InputTable {
  std::vector<double> t_s, steer_rad, brake_n;  // t_s strictly increasing

  Input at(double t) const {
    if (t_s.empty()) return {};
    if (t <= t_s.front()) return {steer_rad.front(), brake_n.front()};
    if (t >= t_s.back()) return {steer_rad.back(), brake_n.back()};
    const auto hi = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
    const std::size_t lo = hi - 1;
    const double w = (t - t_s[lo]) / (t_s[hi] - t_s[lo]);
    return {steer_rad[lo] + w * (steer_rad[hi] - steer_rad[lo]), brake_n[lo] + w * (brake_n[hi] - brake_n[lo])};
  }
};

}  // namespace swerve
