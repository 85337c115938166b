#include "fuzzy/controller/cascade_law.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fuzzy/engine/number_format.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {

namespace {

// brake_ratio's two terms cross at 1 (braking alone just suffices) over a
// narrow band: near 1 a blend of braking and swerving does neither well.
constexpr double ratio_low = 0.98, ratio_high = 1.02;

// turn_ratio reaches beyond +-1 when the yaw outruns the tyres, the very
// state the inner loop must answer: an axis ending at 1 saturates it there,
// and on snow and ice the car yaws back with the wheels nearly straight and
// slides off. The axis runs to 1.5, its terms 0.5 apart
// (docs/studies/2026-12-22-controller-figures.md, "The cascade controller").
constexpr double turn_span = 1.5;

}  // namespace

std::vector<Axis> cascade_input_axes() {
  return {{ratio_low, ratio_high, 2}, {-1.0, 2.0, 7}, {-3.0, 3.0, 7}, {-turn_span, turn_span, 7}};
}

std::vector<Axis> cascade_output_axes() { return {{-1.0, 1.0, 17}, {0.0, 1.5, 7}}; }

std::array<double, 2> cascade_command(const CascadeLaw& law, double brake_ratio, double clear_ratio,
                                      double stopping_error_m, double turn_ratio) {
  if (brake_ratio < 1.0) return {0.0, law.brake_stop};
  const double clearance = clear_ratio >= 0.0 ? law.clear_gain * clear_ratio : clear_ratio / law.clear_gain;
  const double stopping = std::clamp(stopping_error_m / law.stop_band_m, -law.track_limit, law.track_limit);
  const double demand = std::max(std::clamp(clearance, -law.clear_limit, law.clear_limit), stopping);
  return {std::clamp(demand + law.yaw_gain * (demand - turn_ratio), -1.0, 1.0), 0.0};
}

std::optional<double> fit_track_limit(const TrainingSet& set, double gravity_mps2) {
  constexpr std::size_t ratio = feature_index("brake_ratio"), speed = feature_index("lateral_speed_mps"),
                        mu = feature_index("friction");
  const auto at = [&](std::size_t i, std::size_t k) { return set.features[i * feature_count + k]; };
  std::vector<double> peaks;
  for (std::size_t i = 0; i < set.count();) {
    std::size_t end = i + 1;
    while (end < set.count() && set.case_index[end] == set.case_index[i]) ++end;
    const bool trajectory = set.source[i] == static_cast<std::uint8_t>(SampleSource::trajectory);
    if (!set.heldout[i] && trajectory && at(i, ratio) >= 1.0) {
      double peak = 0.0;
      for (std::size_t k = i + 1; k < end; ++k) {
        const double dt = set.time_s[k] - set.time_s[k - 1];
        if (dt > 0.0)
          peak = std::max(peak, std::fabs(at(k, speed) - at(k - 1, speed)) / (dt * at(k, mu) * gravity_mps2));
      }
      peaks.push_back(peak);
    }
    i = end;
  }
  if (peaks.empty()) return std::nullopt;
  std::nth_element(peaks.begin(), peaks.begin() + peaks.size() / 2, peaks.end());
  return peaks[peaks.size() / 2];
}

CascadeLaw parse_cascade_law(std::string_view text, std::string_view option) {
  const auto v = parse_number_list(
      text, 6, "six numbers clear_gain,clear_limit,track_limit,stop_band,yaw_gain,brake_stop", option);
  if (!(v[3] > 0.0)) throw InputError(fmt::format("{}: stop_band must be > 0 (got '{}')", option, text));
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

void cascade_cell_samples(const CascadeLaw& law, const std::vector<Axis>& axes, std::vector<double>& x,
                          std::vector<double>& y) {
  if (axes.size() != cascade_inputs.size()) throw InputError("cascade law: needs one axis per cascade input");
  const std::vector<double> centres = cell_centres(axes);
  for (std::size_t i = 0; i < centres.size(); i += axes.size()) {
    const double* p = centres.data() + i;
    const auto cmd = cascade_command(law, p[0], p[1], p[2], p[3]);
    y.insert(y.end(), cmd.begin(), cmd.end());
  }
  x.insert(x.end(), centres.begin(), centres.end());
}

}  // namespace swerve::fuzzy
