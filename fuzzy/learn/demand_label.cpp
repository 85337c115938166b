#include "fuzzy/learn/demand_label.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "generator/util/error.hpp"

namespace swerve::fuzzy {

PushLabels next_push_labels(std::span<const double> r, std::span<const double> brake, double limit) {
  const std::size_t n = r.size();
  if (brake.size() != n) throw InputError("next_push_labels: turn_ratio and brake differ in length");
  PushLabels out{std::vector<double>(n), std::vector<double>(n)};
  std::vector<double> brake_sum(n + 1, 0.0);  // brake_sum[k]: the sum of brake[0 .. k)
  for (std::size_t k = 0; k < n; ++k) brake_sum[k + 1] = brake_sum[k] + brake[k];
  // Backwards: the signed extremum and the end of the run of one sign from
  // k on, and the same of the next push from k on.
  double run = 0.0, push = 0.0;
  std::size_t run_end = n, push_end = n;
  bool have_push = false;
  for (std::size_t k = n; k-- > 0;) {
    const bool same_sign = k + 1 < n && (r[k] > 0.0) == (r[k + 1] > 0.0) && r[k] != 0.0 && r[k + 1] != 0.0;
    if (same_sign) {
      run = r[k] > 0.0 ? std::max(run, r[k]) : std::min(run, r[k]);
    } else {
      run = r[k];
      run_end = k + 1;
    }
    if (std::fabs(r[k]) > push_threshold) {
      push = run;
      push_end = run_end;
      have_push = true;
    }
    const std::size_t end = have_push ? push_end : k + 1;
    out.demand[k] = std::clamp(have_push ? push : r[k], -limit, limit);
    out.brake_n[k] = (brake_sum[end] - brake_sum[k]) / static_cast<double>(end - k);
  }
  return out;
}

}  // namespace swerve::fuzzy
