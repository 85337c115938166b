#include "fuzzy/tracking_law.hpp"

#include <algorithm>
#include <cmath>

#include "generator/util/error.hpp"

namespace swerve::fuzzy {

namespace {

bool braking_suffices(double phase, double brake_ratio) { return phase < 0.5 && brake_ratio < 1.0; }

}  // namespace

TrackingLaw fit_tracking_law(std::span<const double> in, std::span<const double> out) {
  const std::size_t n = in.size() / tracking_inputs.size();
  if (out.size() != 2 * n) throw InputError("tracking law: inputs and outputs differ in count");
  // Normal equations of steer = kp e - kd v on the evasion samples; means of the brake per regime.
  double ee = 0.0, ev = 0.0, vv = 0.0, es = 0.0, vs = 0.0;
  double brake_sum[3] = {0.0, 0.0, 0.0};
  std::size_t count[3] = {0, 0, 0}, evasion = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double phase = in[4 * i], ratio = in[4 * i + 1], e = in[4 * i + 2], v = in[4 * i + 3];
    const double steer = out[2 * i], brake = out[2 * i + 1];
    const std::size_t regime = braking_suffices(phase, ratio) ? 0 : phase < 1.5 ? 1 : 2;
    brake_sum[regime] += brake;
    ++count[regime];
    if (regime == 1 && phase < 0.5) {
      ee += e * e;
      ev += e * v;
      vv += v * v;
      es += e * steer;
      vs += v * steer;
      ++evasion;
    }
  }
  const double det = ee * vv - ev * ev;
  if (evasion < 2 || !(std::fabs(det) > 1e-12 * std::max(1.0, ee * vv)))
    throw InputError("tracking law: the training split has too few evasion samples (before the obstacle, braking "
                     "not enough) to fit the steer gains");
  TrackingLaw law;
  law.kp_per_m = (es * vv - vs * ev) / det;
  law.kd_s_per_m = -(vs * ee - es * ev) / det;
  const auto mean = [&](std::size_t r, double fallback) { return count[r] > 0 ? brake_sum[r] / count[r] : fallback; };
  law.brake_stop = mean(0, 1.0);
  law.brake_evade = mean(1, 0.0);
  law.brake_past = mean(2, 0.0);
  return law;
}

std::array<double, 2> tracking_command(const TrackingLaw& law, double phase, double brake_ratio, double e, double v) {
  if (braking_suffices(phase, brake_ratio)) return {0.0, law.brake_stop};
  return {law.kp_per_m * e - law.kd_s_per_m * v, phase < 1.5 ? law.brake_evade : law.brake_past};
}

void tracking_cell_samples(const TrackingLaw& law, const std::vector<Axis>& axes, std::vector<double>& x,
                           std::vector<double>& y) {
  if (axes.size() != tracking_inputs.size()) throw InputError("tracking law: needs one axis per tracking input");
  for (std::size_t a = 0; a < axes[0].n; ++a)
    for (std::size_t b = 0; b < axes[1].n; ++b)
      for (std::size_t c = 0; c < axes[2].n; ++c)
        for (std::size_t d = 0; d < axes[3].n; ++d) {
          const double p[4] = {axes[0].base(a), axes[1].base(b), axes[2].base(c), axes[3].base(d)};
          const auto cmd = tracking_command(law, p[0], p[1], p[2], p[3]);
          x.insert(x.end(), p, p + 4);
          y.insert(y.end(), cmd.begin(), cmd.end());
        }
}

}  // namespace swerve::fuzzy
