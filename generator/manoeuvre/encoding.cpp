#include "generator/manoeuvre/encoding.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "generator/util/error.hpp"
#include "generator/util/named.hpp"

namespace swerve {

namespace {

// Equispaced interpolation of degree N + 3 is numerically meaningless beyond this.
constexpr int kMaxPolynomialSteerPoints = 20;

// The message is built only on failure: validate() runs once per repair.
template <class Message>
void require(bool ok, std::string_view key, Message&& problem) {
  if (!ok) throw InputError(fmt::format("encoding setting '{}': {}", key, problem()));
}

void check_length(std::span<const double> genes, const EncodingSettings& s) {
  if (genes.size() != gene_count(s))
    throw std::invalid_argument(
        fmt::format("manoeuvre encoding: {} genes given, {} expected", genes.size(), gene_count(s)));
}

double unit_clip(double g) { return g != g ? 0.0 : std::clamp(g, 0.0, 1.0); }

// Keeps lo < hi (fraction of T) in a form that re-applies to the same values.
void order_steer_window(double& lo, double& hi, double p_fraction) {
  constexpr double m = kSteerTimeMargin;
  if (lo > hi) std::swap(lo, hi);
  if (p_fraction > m && p_fraction < 1.0 - m) {
    if (hi < p_fraction + m) hi = std::min(1.0, std::max(2.0 * p_fraction - hi, p_fraction + m));
    if (lo > p_fraction - m) lo = std::max(0.0, std::min(2.0 * p_fraction - lo, p_fraction - m));
    return;
  }
  if (hi < lo + m) {
    if (lo + m <= 1.0) {
      hi = lo + m;
    } else {
      lo = 1.0 - m;
      hi = 1.0;
    }
  }
}

// Slopes (per unit of the local variable u = (t − t_k)/h) of the clamped cubic
// spline through y_0..y_{N+1} at uniform spacing, with zero end slopes:
// M_{k−1} + 4 M_k + M_{k+1} = 3 (y_{k+1} − y_{k−1}), k = 1..N (Thomas algorithm;
// the system is strictly diagonally dominant). Linear and odd in y, so a
// mirrored steer is mirrored exactly.
std::vector<double> clamped_slopes(std::span<const double> y) {
  const std::size_t n = y.size() - 2;
  std::vector<double> slope(y.size(), 0.0);
  if (n == 0) return slope;
  std::vector<double> c(n), d(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double rhs = 3.0 * (y[k + 2] - y[k]);
    const double denom = k == 0 ? 4.0 : 4.0 - c[k - 1];
    c[k] = 1.0 / denom;
    d[k] = (k == 0 ? rhs : rhs - d[k - 1]) / denom;
  }
  slope[n] = d[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) slope[k + 1] = d[k] - c[k] * slope[k + 2];
  return slope;
}

}  // namespace

namespace {

constexpr Named<SteerShape> steer_shapes[] = {{SteerShape::clamped_spline, "spline"},
                                              {SteerShape::thesis_polynomial, "polynomial"}};
constexpr Named<SteerBalance> steer_balances[] = {{SteerBalance::none, "none"}, {SteerBalance::lane, "lane"}};

}  // namespace

std::vector<std::string_view> steer_shape_names() { return names_of(steer_shapes); }
std::string_view to_string(SteerShape s) { return name_of(steer_shapes, s); }
SteerShape parse_steer_shape(std::string_view name, std::string_view where) {
  return parse_named(steer_shapes, name, where, "shape");
}

std::vector<std::string_view> steer_balance_names() { return names_of(steer_balances); }
std::string_view to_string(SteerBalance b) { return name_of(steer_balances, b); }
SteerBalance parse_steer_balance(std::string_view name, std::string_view where) {
  return parse_named(steer_balances, name, where, "steer balance");
}

void validate(const EncodingSettings& s) {
  require(s.steer_points >= 0, "steer_points", [&] { return fmt::format("must be >= 0 (got {})", s.steer_points); });
  require(s.steer_shape != SteerShape::thesis_polynomial || s.steer_points <= kMaxPolynomialSteerPoints, "steer_points",
          [&] {
            return fmt::format("must be <= {} for the thesis polynomial (got {})", kMaxPolynomialSteerPoints,
                               s.steer_points);
          });
  require(std::isfinite(s.horizon_s) && s.horizon_s > 0.0, "horizon_s",
          [&] { return fmt::format("must be > 0 (got {})", s.horizon_s); });
  require(!std::isnan(s.collision_time_s), "collision_time_s", [] { return "is not a number"; });
  require(std::isfinite(s.steer_max_rad) && s.steer_max_rad > 0.0, "steer_max_rad",
          [&] { return fmt::format("must be > 0 (got {})", s.steer_max_rad); });
  require(std::isfinite(s.brake_max_n) && s.brake_max_n >= 0.0, "brake_max_n",
          [&] { return fmt::format("must be >= 0 (got {})", s.brake_max_n); });
  require(std::isfinite(s.brake_release_s) && s.brake_release_s >= 0.0, "brake_release_s",
          [&] { return fmt::format("must be >= 0 (got {})", s.brake_release_s); });
  require(std::isfinite(s.initial_steer_rad), "initial_steer_rad", [] { return "is not finite"; });
  require(std::isfinite(s.initial_brake_n) && s.initial_brake_n >= 0.0, "initial_brake_n",
          [&] { return fmt::format("must be >= 0 (got {})", s.initial_brake_n); });
}

GeneLayout gene_layout(const EncodingSettings& s) {
  GeneLayout g;
  g.sp_count = static_cast<std::size_t>(std::max(s.steer_points, 0));
  g.bt1 = g.sp_begin + g.sp_count;
  g.bt2 = g.bt1 + 1;
  g.bt3 = g.bt1 + 2;
  g.bp1 = g.bt1 + 3;
  g.count = g.bp1 + 1;
  g.s0 = g.b0 = g.count;
  if (s.start_genes) {
    g.s0 = g.count;
    g.b0 = g.count + 1;
    g.count += 2;
  }
  return g;
}

void hold_start_genes(std::span<double> genes, const EncodingSettings& s) {
  if (!s.start_genes) return;
  const GeneLayout g = gene_layout(s);
  genes[g.s0] = std::clamp(0.5 * (s.initial_steer_rad / s.steer_max_rad + 1.0), 0.0, 1.0);
  genes[g.b0] = s.brake_max_n > 0.0 ? std::clamp(s.initial_brake_n / s.brake_max_n, 0.0, 1.0) : 0.0;
}

std::size_t gene_count(const EncodingSettings& s) { return gene_layout(s).count; }

void repair(std::span<double> genes, const EncodingSettings& s) {
  validate(s);
  check_length(genes, s);
  for (double& g : genes) g = unit_clip(g);
  const GeneLayout L = gene_layout(s);
  order_steer_window(genes[L.st1], genes[L.st2], s.collision_time_s / s.horizon_s);
  double& b1 = genes[L.bt1];
  double& b2 = genes[L.bt2];
  double& b3 = genes[L.bt3];
  if (b1 > b2) std::swap(b1, b2);
  if (b2 > b3) std::swap(b2, b3);
  if (b1 > b2) std::swap(b1, b2);
}

Manoeuvre decode(std::span<const double> genes_in, const EncodingSettings& s) {
  validate(s);
  check_length(genes_in, s);
  std::vector<double> genes(genes_in.begin(), genes_in.end());
  repair(genes, s);
  const GeneLayout L = gene_layout(s);
  const double T = s.horizon_s;
  const std::size_t n = L.sp_count;

  Manoeuvre m;
  m.shape_ = s.steer_shape;
  m.steer_start_s_ = genes[L.st1] * T;
  m.steer_end_s_ = genes[L.st2] * T;
  const double window_s = m.steer_end_s_ - m.steer_start_s_;
  m.segments_ = n + 1;
  m.inv_window_ = 1.0 / window_s;
  m.knot_values_rad_.assign(n + 2, 0.0);
  for (std::size_t k = 0; k < n; ++k) m.knot_values_rad_[k + 1] = (2.0 * genes[L.sp_begin + k] - 1.0) * s.steer_max_rad;

  const double spacing_s = window_s / static_cast<double>(n + 1);
  m.inv_knot_spacing_ = 1.0 / spacing_s;
  m.knot_times_s_.resize(n + 2);
  for (std::size_t k = 0; k <= n + 1; ++k) m.knot_times_s_[k] = m.steer_start_s_ + static_cast<double>(k) * spacing_s;

  m.fit_steer();
  if (s.start_genes) {
    m.initial_steer_rad_ = (2.0 * genes[L.s0] - 1.0) * s.steer_max_rad;
    m.initial_brake_n_ = genes[L.b0] * s.brake_max_n;
  }
  m.balance_steer(s.steer_balance, s.steer_max_rad);

  m.brake_start_s_ = genes[L.bt1] * T;
  m.brake_full_s_ = genes[L.bt2] * T;
  m.brake_release_start_s_ = genes[L.bt3] * T;
  m.brake_release_duration_s_ = s.brake_release_s;
  m.brake_peak_n_ = genes[L.bp1] * s.brake_max_n;
  const double ramp_s = m.brake_full_s_ - m.brake_start_s_;
  m.inv_ramp_s_ = ramp_s > 0.0 ? 1.0 / ramp_s : 0.0;
  m.inv_release_s_ = s.brake_release_s > 0.0 ? 1.0 / s.brake_release_s : 0.0;
  return m;
}

void Manoeuvre::fit_steer() {
  const auto& y = knot_values_rad_;
  const std::size_t n = y.size() - 2;
  if (shape_ == SteerShape::clamped_spline) {
    // Cubic Hermite form per segment, p(u) = a + b u + c u² + d u³, u in [0, 1]
    // across the segment; slopes per unit of u.
    const std::vector<double> slope = clamped_slopes(y);
    coefficients_.resize(4 * segments_);
    for (std::size_t k = 0; k < segments_; ++k) {
      const double s0 = slope[k], s1 = slope[k + 1];
      const double delta = y[k + 1] - y[k];
      double* c = &coefficients_[4 * k];
      c[0] = y[k];
      c[1] = s0;
      c[2] = 3.0 * delta - 2.0 * s0 - s1;
      c[3] = s0 + s1 - 2.0 * delta;
    }
  } else {
    // p(u) = u²(1 − u)² q(u) takes the end values and slopes for free; q of
    // degree N − 1 interpolates y_k / w(u_k), in Newton form (divided differences).
    nodes_.resize(n);
    coefficients_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double u = static_cast<double>(k + 1) / static_cast<double>(n + 1);
      const double w = u * u * (1.0 - u) * (1.0 - u);
      nodes_[k] = u;
      coefficients_[k] = y[k + 1] / w;
    }
    for (std::size_t level = 1; level < n; ++level)
      for (std::size_t k = n - 1; k >= level; --k)
        coefficients_[k] = (coefficients_[k] - coefficients_[k - 1]) / (nodes_[k] - nodes_[k - level]);
  }
}

std::array<double, 2> Manoeuvre::steer_moments() const noexcept {
  // 8-point Gauss-Legendre on each knot interval: exact for the spline's
  // cubics times t, and for the polynomial up to N = 11.
  static constexpr std::array<double, 4> x = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                              0.9602898564975363};
  static constexpr std::array<double, 4> w = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                              0.1012285362903763};
  double m0 = 0.0, m1 = 0.0;
  for (std::size_t k = 0; k + 1 < knot_times_s_.size(); ++k) {
    const double a = knot_times_s_[k], b = knot_times_s_[k + 1];
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (std::size_t q = 0; q < x.size(); ++q)
      for (const double t : {mid - half * x[q], mid + half * x[q]}) {
        const double v = steer_local(std::clamp(t, a, b)).value * w[q] * half;
        m0 += v;
        m1 += v * (t - steer_start_s_);  // from the window's start: better conditioned, same zero set once m0 = 0
      }
  }
  return {m0, m1};
}

void Manoeuvre::balance_steer(SteerBalance balance, double steer_max_rad) {
  const std::size_t n = knot_values_rad_.size() - 2;
  constexpr std::size_t rows = 2;  // the two moments
  if (balance == SteerBalance::none || n <= rows) return;
  // A (rows x n): the moments of each knot's own curve (the curve is linear in the knots).
  const std::vector<double> y = knot_values_rad_;
  std::vector<std::array<double, 2>> a(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::fill(knot_values_rad_.begin(), knot_values_rad_.end(), 0.0);
    knot_values_rad_[k + 1] = 1.0;
    fit_steer();
    a[k] = steer_moments();
  }
  // y <- y - A^T (A A^T)^{-1} A y: the nearest knots with zero moments.
  // The initial steer's blend, d0 h(u) over the window, is fixed: its moments
  // (∫h = W/2, ∫ (t − start) h = 3 W²/20) join the knots' in the conditions.
  const double W = steer_end_s_ - steer_start_s_, d0 = initial_steer_rad_;
  double g00 = 0.0, g01 = 0.0, g11 = 0.0, r0 = d0 * 0.5 * W, r1 = d0 * 0.15 * W * W;
  for (std::size_t k = 0; k < n; ++k) {
    g00 += a[k][0] * a[k][0];
    g01 += a[k][0] * a[k][1];
    g11 += a[k][1] * a[k][1];
    r0 += a[k][0] * y[k + 1];
    r1 += a[k][1] * y[k + 1];
  }
  const double det = g00 * g11 - g01 * g01;
  const double l0 = (g11 * r0 - g01 * r1) / det, l1 = (g00 * r1 - g01 * r0) / det;
  double peak = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    knot_values_rad_[k + 1] = y[k + 1] - a[k][0] * l0 - a[k][1] * l1;
    peak = std::max(peak, std::abs(knot_values_rad_[k + 1]));
  }
  // Scaling keeps zero moments zero; with an initial steer it would not,
  // and the actuator's own limit clamps instead.
  if (peak > steer_max_rad && d0 == 0.0)
    for (double& v : knot_values_rad_) v *= steer_max_rad / peak;
  fit_steer();
}

Manoeuvre Manoeuvre::shifted(double d) const {
  Manoeuvre m = *this;
  for (double* t : {&m.steer_start_s_, &m.steer_end_s_, &m.brake_start_s_, &m.brake_full_s_, &m.brake_release_start_s_})
    *t -= d;
  for (double& t : m.knot_times_s_) t -= d;
  return m;
}

double Manoeuvre::blend(double t_s) const noexcept {
  const double u = (t_s - steer_start_s_) / (steer_end_s_ - steer_start_s_);
  return 1.0 - u * u * (3.0 - 2.0 * u);
}

Manoeuvre::ValueSlope Manoeuvre::steer_local(double t_s) const noexcept {
  if (shape_ == SteerShape::clamped_spline) {
    const double x = (t_s - steer_start_s_) * inv_knot_spacing_;
    const std::size_t k = std::min(static_cast<std::size_t>(x), segments_ - 1);
    const double u = x - static_cast<double>(k);
    const double* c = &coefficients_[4 * k];
    return {((c[3] * u + c[2]) * u + c[1]) * u + c[0], ((3.0 * c[3] * u + 2.0 * c[2]) * u + c[1]) * inv_knot_spacing_};
  }
  const std::size_t n = nodes_.size();
  if (n == 0) return {0.0, 0.0};
  const double u = (t_s - steer_start_s_) * inv_window_;
  double q = coefficients_[n - 1], dq = 0.0;
  for (std::size_t k = n - 1; k-- > 0;) {
    dq = dq * (u - nodes_[k]) + q;
    q = q * (u - nodes_[k]) + coefficients_[k];
  }
  const double v = 1.0 - u;
  const double w = u * u * v * v;
  const double dw = 2.0 * u * v * (v - u);
  return {w * q, (dw * q + w * dq) * inv_window_};
}

double Manoeuvre::steer_rad(double t_s) const noexcept {
  if (!(t_s > steer_start_s_ && t_s < steer_end_s_)) return t_s <= steer_start_s_ ? initial_steer_rad_ : 0.0;
  const double v = steer_local(t_s).value;
  return initial_steer_rad_ == 0.0 ? v : v + initial_steer_rad_ * blend(t_s);
}

double Manoeuvre::steer_rate_radps(double t_s) const noexcept {
  if (!(t_s > steer_start_s_ && t_s < steer_end_s_)) return 0.0;
  const double v = steer_local(t_s).slope_per_s;
  if (initial_steer_rad_ == 0.0) return v;
  const double W = steer_end_s_ - steer_start_s_, u = (t_s - steer_start_s_) / W;
  return v - initial_steer_rad_ * 6.0 * u * (1.0 - u) / W;
}

double Manoeuvre::brake_n(double t_s) const noexcept {
  if (!(t_s >= brake_start_s_)) return initial_brake_n_;
  if (t_s < brake_full_s_)
    return initial_brake_n_ + (brake_peak_n_ - initial_brake_n_) * (t_s - brake_start_s_) * inv_ramp_s_;
  if (t_s < brake_release_start_s_) return brake_peak_n_;
  const double into_release_s = t_s - brake_release_start_s_;
  if (into_release_s < brake_release_duration_s_) return brake_peak_n_ * (1.0 - into_release_s * inv_release_s_);
  return 0.0;
}

}  // namespace swerve
