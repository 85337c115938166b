#pragma once
// Membership functions with fuzzylite 6.0's exact arithmetic, so that an
// exported engine computes bit-for-bit the same degrees there. fuzzylite
// compares with a tolerance of 1e-6 (fuzzylite::macheps) everywhere, which is
// why a point within 1e-6 of a peak counts as the peak: we copy that rather
// than "fix" it.
//
// Every term class of fuzzylite 6.0 that a Mamdani engine can use is here
// (its Function, which needs a formula parser, and Linear, a Takagi-Sugeno
// term, are not). Each class is a plain struct whose fields are fuzzylite's
// parameters in its order, then the height; `fll_class` is its class name in
// all three file formats and `parameters()` lists the fields but the height.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace swerve::fuzzy {

inline constexpr double fl_macheps = 1e-6;

// fuzzylite's Op::isEq/isLt/isLE/isGt/isGE (two NaNs count as equal).
inline bool fl_eq(double a, double b) { return a == b || std::abs(a - b) < fl_macheps || (a != a && b != b); }
inline bool fl_lt(double a, double b) { return !fl_eq(a, b) && a < b; }
inline bool fl_le(double a, double b) { return fl_eq(a, b) || a < b; }
inline bool fl_gt(double a, double b) { return !fl_eq(a, b) && a > b; }
inline bool fl_ge(double a, double b) { return fl_eq(a, b) || a > b; }
// fuzzylite's Op::min/max ignore a NaN operand instead of propagating it.
inline double fl_min(double a, double b) {
  if (a != a) return b;
  if (b != b) return a;
  return a < b ? a : b;
}
inline double fl_max(double a, double b) {
  if (a != a) return b;
  if (b != b) return a;
  return a > b ? a : b;
}

inline constexpr double infinity = std::numeric_limits<double>::infinity();

// Vertices may be -inf/+inf (shoulders): membership is then 1 out to infinity.
struct Triangle {
  static constexpr std::string_view fll_class = "Triangle";
  double a, b, c;
  double height = 1.0;
  std::array<double, 3> parameters() const { return {a, b, c}; }
};
struct Trapezoid {
  static constexpr std::string_view fll_class = "Trapezoid";
  double a, b, c, d;
  double height = 1.0;
  std::array<double, 4> parameters() const { return {a, b, c, d}; }
};
struct Gaussian {
  static constexpr std::string_view fll_class = "Gaussian";
  double mean, standard_deviation;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {mean, standard_deviation}; }
};
// A singleton consequent, only meaningful with the weighted-average defuzzifier.
struct Constant {
  static constexpr std::string_view fll_class = "Constant";
  double value;
  std::array<double, 1> parameters() const { return {value}; }
};
// 1 / (1 + |(x - center) / width|^(2 slope))
struct Bell {
  static constexpr std::string_view fll_class = "Bell";
  double center, width, slope;
  double height = 1.0;
  std::array<double, 3> parameters() const { return {center, width, slope}; }
};
// 1 from start on, in the direction of `direction` (a point past start).
struct Binary {
  static constexpr std::string_view fll_class = "Binary";
  double start, direction;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {start, direction}; }
};
// Rises (inflection <= end) or falls towards 1 at `end` and stays 1 beyond.
struct Concave {
  static constexpr std::string_view fll_class = "Concave";
  double inflection, end;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {inflection, end}; }
};
// A raised cosine of the given width, 0 outside it.
struct Cosine {
  static constexpr std::string_view fll_class = "Cosine";
  double center, width;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {center, width}; }
};
// Piecewise linear through (x, y) pairs sorted by x, constant beyond the ends.
struct Discrete {
  static constexpr std::string_view fll_class = "Discrete";
  std::vector<std::pair<double, double>> xy;
  double height = 1.0;
  std::vector<double> parameters() const {
    std::vector<double> p;
    for (const auto& [x, y] : xy) p.insert(p.end(), {x, y});
    return p;
  }
};
// Gaussian flanks left of meanA and right of meanB, 1 between.
struct GaussianProduct {
  static constexpr std::string_view fll_class = "GaussianProduct";
  double mean_a, standard_deviation_a, mean_b, standard_deviation_b;
  double height = 1.0;
  std::array<double, 4> parameters() const { return {mean_a, standard_deviation_a, mean_b, standard_deviation_b}; }
};
// An S-shape up from bottom_left to top_left times a Z-shape down from top_right to bottom_right.
struct PiShape {
  static constexpr std::string_view fll_class = "PiShape";
  double bottom_left, top_left, top_right, bottom_right;
  double height = 1.0;
  std::array<double, 4> parameters() const { return {bottom_left, top_left, top_right, bottom_right}; }
};
// Linear from 0 at start to 1 at end, flat beyond.
struct Ramp {
  static constexpr std::string_view fll_class = "Ramp";
  double start, end;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {start, end}; }
};
struct Rectangle {
  static constexpr std::string_view fll_class = "Rectangle";
  double start, end;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {start, end}; }
};
// Smooth (two parabolas) from 0 at start to 1 at end.
struct SShape {
  static constexpr std::string_view fll_class = "SShape";
  double start, end;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {start, end}; }
};
// 1 / (1 + exp(-slope (x - inflection)))
struct Sigmoid {
  static constexpr std::string_view fll_class = "Sigmoid";
  double inflection, slope;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {inflection, slope}; }
};
// |sigmoid(left, rising) - sigmoid(right, falling)|
struct SigmoidDifference {
  static constexpr std::string_view fll_class = "SigmoidDifference";
  double left, rising, falling, right;
  double height = 1.0;
  std::array<double, 4> parameters() const { return {left, rising, falling, right}; }
};
// sigmoid(left, rising) * sigmoid(right, falling)
struct SigmoidProduct {
  static constexpr std::string_view fll_class = "SigmoidProduct";
  double left, rising, falling, right;
  double height = 1.0;
  std::array<double, 4> parameters() const { return {left, rising, falling, right}; }
};
// exp(-|10 / width (x - center)|)
struct Spike {
  static constexpr std::string_view fll_class = "Spike";
  double center, width;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {center, width}; }
};
// Smooth from 1 at start to 0 at end (the mirror of SShape).
struct ZShape {
  static constexpr std::string_view fll_class = "ZShape";
  double start, end;
  double height = 1.0;
  std::array<double, 2> parameters() const { return {start, end}; }
};

// The first four keep their indices (engines and tests switch on them).
using Shape =
    std::variant<Triangle, Trapezoid, Gaussian, Constant, Bell, Binary, Concave, Cosine, Discrete, GaussianProduct,
                 PiShape, Ramp, Rectangle, SShape, Sigmoid, SigmoidDifference, SigmoidProduct, Spike, ZShape>;

struct Term {
  std::string name;
  Shape shape;
};

inline double membership(const Triangle& t, double x) {
  if (x != x) return x;
  if (fl_lt(x, t.a) || fl_gt(x, t.c)) return t.height * 0.0;
  if (fl_eq(x, t.b)) return t.height * 1.0;
  if (fl_lt(x, t.b)) {
    if (t.a == -infinity) return t.height * 1.0;
    return t.height * (x - t.a) / (t.b - t.a);
  }
  if (t.c == infinity) return t.height * 1.0;
  return t.height * (t.c - x) / (t.c - t.b);
}

inline double membership(const Trapezoid& t, double x) {
  if (x != x) return x;
  if (fl_lt(x, t.a) || fl_gt(x, t.d)) return t.height * 0.0;
  if (fl_lt(x, t.b)) {
    if (t.a == -infinity) return t.height * 1.0;
    return t.height * fl_min(1.0, (x - t.a) / (t.b - t.a));
  }
  if (fl_le(x, t.c)) return t.height * 1.0;
  if (fl_lt(x, t.d)) {
    if (t.d == infinity) return t.height * 1.0;
    return t.height * (t.d - x) / (t.d - t.c);
  }
  if (t.d == infinity) return t.height * 1.0;
  return t.height * 0.0;
}

inline double membership(const Gaussian& g, double x) {
  if (x != x) return x;
  return g.height * std::exp((-(x - g.mean) * (x - g.mean)) / (2.0 * g.standard_deviation * g.standard_deviation));
}

inline double membership(const Constant& k, double) { return k.value; }

inline double membership(const Bell& t, double x) {
  if (x != x) return x;
  return t.height * (1.0 / (1.0 + std::pow(std::abs((x - t.center) / t.width), 2.0 * t.slope)));
}

inline double membership(const Binary& t, double x) {
  if (x != x) return x;
  if (t.direction > t.start && fl_ge(x, t.start)) return t.height * 1.0;
  if (t.direction < t.start && fl_le(x, t.start)) return t.height * 1.0;
  return t.height * 0.0;
}

inline double membership(const Concave& t, double x) {
  if (x != x) return x;
  if (fl_le(t.inflection, t.end)) {
    if (fl_lt(x, t.end)) return t.height * (t.end - t.inflection) / (2.0 * t.end - t.inflection - x);
  } else if (fl_gt(x, t.end)) {
    return t.height * (t.inflection - t.end) / (t.inflection - 2.0 * t.end + x);
  }
  return t.height * 1.0;
}

inline double membership(const Cosine& t, double x) {
  if (x != x) return x;
  if (fl_lt(x, t.center - 0.5 * t.width) || fl_gt(x, t.center + 0.5 * t.width)) return t.height * 0.0;
  const double pi = 4.0 * std::atan(1.0);
  return t.height * (0.5 * (1.0 + std::cos(2.0 / t.width * pi * (x - t.center))));
}

inline double membership(const Discrete& t, double x) {
  if (x != x) return x;
  const auto& xy = t.xy;
  if (fl_le(x, xy.front().first)) return t.height * xy.front().second;
  if (fl_ge(x, xy.back().first)) return t.height * xy.back().second;
  // std::lower_bound / upper_bound on x, as fuzzylite's Discrete does.
  std::size_t lower = 0;
  while (lower < xy.size() && xy[lower].first < x) ++lower;
  if (fl_eq(x, xy[lower].first)) return t.height * xy[lower].second;
  std::size_t upper = lower;
  while (upper < xy.size() && !(x < xy[upper].first)) ++upper;
  --lower;
  const double x0 = xy[lower].first, x1 = xy[upper].first, y0 = xy[lower].second, y1 = xy[upper].second;
  return t.height * ((y1 - y0) / (x1 - x0) * (x - x0) + y0);
}

inline double membership(const GaussianProduct& t, double x) {
  if (x != x) return x;
  double a = 1.0, b = 1.0;
  if (fl_lt(x, t.mean_a)) {
    a = std::exp((-(x - t.mean_a) * (x - t.mean_a)) / (2.0 * t.standard_deviation_a * t.standard_deviation_a));
  }
  if (fl_gt(x, t.mean_b)) {
    b = std::exp((-(x - t.mean_b) * (x - t.mean_b)) / (2.0 * t.standard_deviation_b * t.standard_deviation_b));
  }
  return t.height * a * b;
}

inline double membership(const PiShape& t, double x) {
  if (x != x) return x;
  double s;
  if (fl_le(x, t.bottom_left))
    s = 0.0;
  else if (fl_le(x, 0.5 * (t.bottom_left + t.top_left)))
    s = 2.0 * std::pow((x - t.bottom_left) / (t.top_left - t.bottom_left), 2);
  else if (fl_lt(x, t.top_left))
    s = 1.0 - 2.0 * std::pow((x - t.top_left) / (t.top_left - t.bottom_left), 2);
  else
    s = 1.0;
  double z;
  if (fl_le(x, t.top_right))
    z = 1.0;
  else if (fl_le(x, 0.5 * (t.top_right + t.bottom_right)))
    z = 1.0 - 2.0 * std::pow((x - t.top_right) / (t.bottom_right - t.top_right), 2);
  else if (fl_lt(x, t.bottom_right))
    z = 2.0 * std::pow((x - t.bottom_right) / (t.bottom_right - t.top_right), 2);
  else
    z = 0.0;
  return t.height * s * z;
}

inline double membership(const Ramp& t, double x) {
  if (x != x) return x;
  if (fl_eq(t.start, t.end)) return t.height * 0.0;
  if (fl_lt(t.start, t.end)) {
    if (fl_le(x, t.start)) return t.height * 0.0;
    if (fl_ge(x, t.end)) return t.height * 1.0;
    return t.height * (x - t.start) / (t.end - t.start);
  }
  if (fl_ge(x, t.start)) return t.height * 0.0;
  if (fl_le(x, t.end)) return t.height * 1.0;
  return t.height * (t.start - x) / (t.start - t.end);
}

inline double membership(const Rectangle& t, double x) {
  if (x != x) return x;
  if (fl_ge(x, t.start) && fl_le(x, t.end)) return t.height * 1.0;
  return t.height * 0.0;
}

inline double membership(const SShape& t, double x) {
  if (x != x) return x;
  if (fl_le(x, t.start)) return t.height * 0.0;
  if (fl_le(x, 0.5 * (t.start + t.end))) return t.height * (2.0 * std::pow((x - t.start) / (t.end - t.start), 2));
  if (fl_lt(x, t.end)) return t.height * (1.0 - 2.0 * std::pow((x - t.end) / (t.end - t.start), 2));
  return t.height * 1.0;
}

inline double membership(const Sigmoid& t, double x) {
  if (x != x) return x;
  return t.height * 1.0 / (1.0 + std::exp(-t.slope * (x - t.inflection)));
}

inline double membership(const SigmoidDifference& t, double x) {
  if (x != x) return x;
  const double a = 1.0 / (1.0 + std::exp(-t.rising * (x - t.left)));
  const double b = 1.0 / (1.0 + std::exp(-t.falling * (x - t.right)));
  return t.height * std::abs(a - b);
}

inline double membership(const SigmoidProduct& t, double x) {
  if (x != x) return x;
  const double a = 1.0 + std::exp(-t.rising * (x - t.left));
  const double b = 1.0 + std::exp(-t.falling * (x - t.right));
  return t.height * 1.0 / (a * b);
}

inline double membership(const Spike& t, double x) {
  if (x != x) return x;
  return t.height * std::exp(-std::abs(10.0 / t.width * (x - t.center)));
}

inline double membership(const ZShape& t, double x) {
  if (x != x) return x;
  if (fl_le(x, t.start)) return t.height * 1.0;
  if (fl_le(x, 0.5 * (t.start + t.end))) return t.height * (1.0 - 2.0 * std::pow((x - t.start) / (t.end - t.start), 2));
  if (fl_lt(x, t.end)) return t.height * (2.0 * std::pow((x - t.end) / (t.end - t.start), 2));
  return t.height * 0.0;
}

inline double membership(const Shape& s, double x) {
  return std::visit([x](const auto& t) { return membership(t, x); }, s);
}

// fuzzylite's class name, used by all three file formats.
std::string_view class_name(const Shape& s);

// Where the term is highest (an interval, possibly unbounded): a term whose
// peak lies outside its variable's range is almost certainly a typo (1 for
// 0.1), so validation rejects it.
bool peak_within(const Shape& s, double minimum, double maximum);

// Checks parameter order, finite parameters and heights in [0, 1]; returns a
// problem description or an empty string.
std::string shape_problem(const Shape& s);

}  // namespace swerve::fuzzy
