#include "fuzzy/demand_label.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace swerve::fuzzy {

std::vector<double> next_push_demand(std::span<const double> r) {
  const std::size_t n = r.size();
  std::vector<double> out(n);
  // Backwards: the signed extremum of the run of one sign from k on, and
  // the signed extremum of the next push from k on.
  double run = 0.0, push = 0.0;
  bool have_push = false;
  for (std::size_t k = n; k-- > 0;) {
    const bool same_sign = k + 1 < n && (r[k] > 0.0) == (r[k + 1] > 0.0) && r[k] != 0.0 && r[k + 1] != 0.0;
    run = same_sign ? (r[k] > 0.0 ? std::max(run, r[k]) : std::min(run, r[k])) : r[k];
    if (std::fabs(r[k]) > push_threshold) {
      push = run;
      have_push = true;
    }
    out[k] = std::clamp(have_push ? push : r[k], -1.0, 1.0);
  }
  return out;
}

}  // namespace swerve::fuzzy
