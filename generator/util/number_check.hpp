#pragma once
// A range check on a number, and the words that say what was expected: one
// wording for settings files and command-line options alike.
#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>

namespace swerve {

struct NumberCheck {
  double min = -1e300, max = 1e300;
  bool min_exclusive = false, max_exclusive = false;
  static NumberCheck positive() { return {0.0, 1e300, true}; }
  static NumberCheck non_negative() { return {0.0, 1e300, false}; }
  static NumberCheck between(double lo, double hi) { return {lo, hi, false}; }

  // "must be between 1 and 20 (got 30)", "must be in (0, 2] (got 0)", or nothing when `v` passes.
  std::optional<std::string> problem(double v) const {
    const bool low = min_exclusive ? v <= min : v < min;
    const bool high = max_exclusive ? v >= max : v > max;
    if (!std::isnan(v) && !low && !high) return std::nullopt;
    const std::string want = max >= 1e300                     ? fmt::format("{} {}", min_exclusive ? ">" : ">=", min)
                             : min_exclusive || max_exclusive ? fmt::format("in {}{}, {}{}", min_exclusive ? "(" : "[",
                                                                            min, max, max_exclusive ? ")" : "]")
                                                              : fmt::format("between {} and {}", min, max);
    return fmt::format("must be {} (got {})", want, v);
  }
};

}  // namespace swerve
