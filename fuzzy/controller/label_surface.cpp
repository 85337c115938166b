#include "fuzzy/controller/label_surface.hpp"

#include <algorithm>
#include <cmath>

#include "generator/util/error.hpp"

namespace swerve::fuzzy {

std::vector<Axis> label_input_axes() {
  return {
      {brake_ratio_full, brake_ratio_full + 0.04, 2}, {-1.0, 2.0, 5}, {-3.0, 3.0, 5}, {-0.1, 0.1, 3}, {0.3, 0.82, 2},
      {-1.5, 1.5, 5}};
}

namespace {

// The two terms of a uniform partition with shoulders that x fires, and
// their memberships (which sum to 1).
struct Pair {
  std::size_t k;
  double w0, w1;  // memberships of terms k and k + 1 (k + 1 == n: none)
};
Pair fire(const Axis& a, double x) {
  if (!(x > a.lo)) return {0, 1.0, 0.0};
  if (!(x < a.hi)) return {a.n - 1, 1.0, 0.0};
  const double u = (x - a.lo) / a.spacing();
  const std::size_t k = std::min(static_cast<std::size_t>(u), a.n - 2);
  const double f = u - static_cast<double>(k);
  return {k, 1.0 - f, f};
}

}  // namespace

LabelCells label_cells(const std::vector<Axis>& axes, std::span<const double> x, std::span<const double> demand,
                       std::span<const double> brake, std::span<const double> w_sample, const CascadeLaw& prior,
                       double min_weight) {
  const std::size_t ni = axes.size();
  if (ni != label_inputs.size()) throw InputError("label surface: needs one axis per input");
  const std::size_t samples = x.size() / ni;
  if (x.size() % ni != 0 || demand.size() != samples || brake.size() != samples ||
      (!w_sample.empty() && w_sample.size() != samples))
    throw InputError("label surface: inconsistent samples");
  constexpr std::size_t nd = label_inputs.size() - 1;  // the demand's inputs: all but turn_ratio
  const double g = prior.yaw_gain;
  LabelCells out;
  out.centres = cell_centres(axes);
  const std::size_t cells = out.centres.size() / ni;
  const std::size_t turn_terms = axes[nd].n, demand_cells = cells / turn_terms;
  std::vector<double> sum(demand_cells * 2, 0.0), weight(demand_cells, 0.0);
  std::vector<std::size_t> stride(nd, 1);
  for (std::size_t j = nd - 1; j-- > 0;) stride[j] = stride[j + 1] * axes[j + 1].n;
  std::vector<Pair> p(nd);
  for (std::size_t s = 0; s < samples; ++s) {
    for (std::size_t j = 0; j < nd; ++j) p[j] = fire(axes[j], x[s * ni + j]);
    for (std::size_t corner = 0; corner < (std::size_t{1} << nd); ++corner) {
      double w = w_sample.empty() ? 1.0 : w_sample[s];
      std::size_t cell = 0;
      for (std::size_t j = 0; j < nd && w > 0.0; ++j) {
        const bool up = (corner >> j) & 1;
        w *= up ? p[j].w1 : p[j].w0;
        cell += (p[j].k + (up ? 1 : 0)) * stride[j];
      }
      if (!(w > 0.0)) continue;
      weight[cell] += w;
      sum[cell * 2] += w * demand[s];
      sum[cell * 2 + 1] += w * brake[s];
    }
  }
  // The friction terms of a cell share its labels, the brake past the
  // obstacle (clear_ratio's lowest term) excepted (the header says why).
  // friction is the last demand input: its terms are neighbours (stride 1).
  {
    constexpr std::size_t friction = nd - 1;
    const std::size_t terms = axes[friction].n;
    for (std::size_t d = 0; d < demand_cells; d += terms) {
      const bool past = (d / stride[1]) % axes[1].n == 0;
      double w = 0.0, demand_sum = 0.0, brake_sum = 0.0;
      for (std::size_t k = d; k < d + terms; ++k) w += weight[k], demand_sum += sum[k * 2], brake_sum += sum[k * 2 + 1];
      for (std::size_t k = d; k < d + terms; ++k) {
        // The pooled weight with the cell's own mean brake (the pooled mean where its own labels weigh too little).
        sum[k * 2 + 1] = past && weight[k] >= min_weight ? sum[k * 2 + 1] / weight[k] * w : brake_sum;
        sum[k * 2] = demand_sum;
        weight[k] = w;
      }
    }
  }
  // Where a demand cell's labels weigh too little, the nearest cell that has
  // enough, among those of its brake_ratio term (whether braking suffices is
  // the one decision no neighbour may cross), by grid distance over
  // clear_ratio, stopping_error_m, heading_rad and friction; the first such cell on a tie; none if
  // the term has no labelled cell.
  const auto labelled = [&](std::size_t d) { return weight[d] >= min_weight; };
  std::vector<std::size_t> source(demand_cells);
  for (std::size_t d = 0; d < demand_cells; ++d) {
    source[d] = labelled(d) ? d : demand_cells;
    if (labelled(d)) continue;
    double best = 0.0;
    for (std::size_t e = 0; e < demand_cells; ++e) {
      if (!labelled(e) || e / stride[0] != d / stride[0]) continue;
      double dist = 0.0;
      for (std::size_t j = 1; j < nd; ++j) {
        const double k =
            static_cast<double>((d / stride[j]) % axes[j].n) - static_cast<double>((e / stride[j]) % axes[j].n);
        dist += k * k;
      }
      if (source[d] == demand_cells || dist < best) {
        best = dist;
        source[d] = e;
      }
    }
  }
  out.values.resize(cells * 2);
  out.weight.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const std::size_t own = c / turn_terms, d = source[own];
    const double* m = &out.centres[c * ni];
    out.weight[c] = weight[own];
    if (d < demand_cells) {
      const double a = sum[d * 2] / weight[d];
      const double yaw_gain = m[0] <= axes[0].lo ? 0.0 : g;  // no yaw loop where braking suffices (the header says why)
      out.values[c * 2] = std::clamp(a + yaw_gain * (a - m[nd]), -1.0, 1.0);
      out.values[c * 2 + 1] = sum[d * 2 + 1] / weight[d];
      ++(d == own ? out.from_labels : out.from_nearest);
    } else {
      const auto law = cascade_command(prior, m[0], m[1], m[2], m[nd]);
      out.values[c * 2] = law[0];
      out.values[c * 2 + 1] = law[1];
      ++out.from_prior;
    }
  }
  return out;
}

}  // namespace swerve::fuzzy
