#include "fuzzy/tracking_law.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "fuzzy/number_format.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {

namespace {

bool braking_suffices(double phase, double brake_ratio) { return phase < 0.5 && brake_ratio < 1.0; }

// Solves the k x k system A g = b (k <= 3) by Gaussian elimination with
// partial pivoting; false if it is singular to working precision.
bool solve(double a[3][3], double b[3], std::size_t k, double g[3]) {
  double scale = 0.0;
  for (std::size_t i = 0; i < k; ++i) scale = std::max(scale, std::fabs(a[i][i]));
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < k; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[p][c])) p = r;
    if (!(std::fabs(a[p][c]) > 1e-12 * std::max(1.0, scale))) return false;
    std::swap(a[p], a[c]);
    std::swap(b[p], b[c]);
    for (std::size_t r = c + 1; r < k; ++r) {
      const double f = a[r][c] / a[c][c];
      for (std::size_t j = c; j < k; ++j) a[r][j] -= f * a[c][j];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = k; c-- > 0;) {
    double s = b[c];
    for (std::size_t j = c + 1; j < k; ++j) s -= a[c][j] * g[j];
    g[c] = s / a[c][c];
  }
  return true;
}

}  // namespace

TrackingLaw fit_tracking_law(std::span<const double> in, std::span<const double> out, bool heading) {
  const std::size_t w = tracking_input_count(heading), n = in.size() / w, k = heading ? 3 : 2;
  if (out.size() != 2 * n) throw InputError("tracking law: inputs and outputs differ in count");
  // Normal equations of steer = kp e - kd v [- kh psi] on the evasion samples; means of the brake per regime.
  double a[3][3] = {}, b[3] = {};
  double brake_sum[3] = {0.0, 0.0, 0.0};
  std::size_t count[3] = {0, 0, 0}, evasion = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double* row = in.data() + w * i;
    const double phase = row[0], ratio = row[1];
    const double steer = out[2 * i], brake = out[2 * i + 1];
    const std::size_t regime = braking_suffices(phase, ratio) ? 0 : phase < 1.5 ? 1 : 2;
    brake_sum[regime] += brake;
    ++count[regime];
    if (regime == 1 && phase < 0.5) {
      const double r[3] = {row[2], -row[3], heading ? -row[4] : 0.0};
      for (std::size_t p = 0; p < k; ++p) {
        for (std::size_t q = 0; q < k; ++q) a[p][q] += r[p] * r[q];
        b[p] += r[p] * steer;
      }
      ++evasion;
    }
  }
  double g[3] = {0.0, 0.0, 0.0};
  if (evasion < k || !solve(a, b, k, g))
    throw InputError("tracking law: the training split has too few evasion samples (before the obstacle, braking "
                     "not enough) to fit the steer gains");
  TrackingLaw law;
  law.kp_per_m = g[0];
  law.kd_s_per_m = g[1];
  law.kh_per_rad = g[2];
  const auto mean = [&](std::size_t r, double fallback) { return count[r] > 0 ? brake_sum[r] / count[r] : fallback; };
  law.brake_stop = mean(0, 1.0);
  law.brake_evade = mean(1, 0.0);
  law.brake_past = mean(2, 0.0);
  return law;
}

TrackingLaw parse_tracking_law(std::string_view text, std::string_view option) {
  const auto v = parse_number_list(text, 6, "six numbers kp,kd,kh,stop,evade,past", option);
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

std::array<double, 2> tracking_command(const TrackingLaw& law, double phase, double brake_ratio, double e, double v,
                                       double psi) {
  if (braking_suffices(phase, brake_ratio)) return {0.0, law.brake_stop};
  return {law.kp_per_m * e - law.kd_s_per_m * v - law.kh_per_rad * psi, phase < 1.5 ? law.brake_evade : law.brake_past};
}

void tracking_cell_samples(const TrackingLaw& law, const std::vector<Axis>& axes, std::vector<double>& x,
                           std::vector<double>& y) {
  if (axes.size() != 4 && axes.size() != 5) throw InputError("tracking law: needs one axis per tracking input");
  const std::vector<double> centres = cell_centres(axes);
  for (std::size_t i = 0; i < centres.size(); i += axes.size()) {
    const double* p = centres.data() + i;
    const auto cmd = tracking_command(law, p[0], p[1], p[2], p[3], axes.size() == 5 ? p[4] : 0.0);
    y.insert(y.end(), cmd.begin(), cmd.end());
  }
  x.insert(x.end(), centres.begin(), centres.end());
}

}  // namespace swerve::fuzzy
