#pragma once
// One case for the solver tests: a stopped, centred, car-sized obstacle.
#include "generator/manoeuvre/case.hpp"

namespace swerve::test {

inline CaseSpec static_case(double kmh, double gap_m, Surface s = Surface::dry) {
  CaseSpec c;
  c.speed_mps = kmh / 3.6;
  c.surface = s;
  c.obstacle.gap_m = gap_m;
  return c;
}

// `c` with its gap at `multiple` times the combined limit (docs/method.md §8).
inline CaseSpec at_multiple(CaseSpec c, double multiple) {
  c.obstacle.gap_m = multiple * case_limits(c, {}, ObjectiveSettings{}.clearance_margin_m).combined_gap_m;
  return c;
}

}  // namespace swerve::test
