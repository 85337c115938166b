#pragma once
// Membership functions with fuzzylite 6.0's exact arithmetic, so that an
// exported engine computes bit-for-bit the same degrees there. fuzzylite
// compares with a tolerance of 1e-6 (fuzzylite::macheps) everywhere, which is
// why a point within 1e-6 of a peak counts as the peak: we copy that rather
// than "fix" it.
#include <cmath>
#include <limits>
#include <string>
#include <variant>

namespace swerve::fuzzy {

inline constexpr double fl_macheps = 1e-6;

// fuzzylite's Op::isEq/isLt/isLE/isGt/isGE (two NaNs count as equal).
inline bool fl_eq(double a, double b) {
  return a == b || std::abs(a - b) < fl_macheps || (a != a && b != b);
}
inline bool fl_lt(double a, double b) { return !fl_eq(a, b) && a < b; }
inline bool fl_le(double a, double b) { return fl_eq(a, b) || a < b; }
inline bool fl_gt(double a, double b) { return !fl_eq(a, b) && a > b; }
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
  double a, b, c;
  double height = 1.0;
};
struct Trapezoid {
  double a, b, c, d;
  double height = 1.0;
};
struct Gaussian {
  double mean, standard_deviation;
  double height = 1.0;
};
// A singleton consequent, only meaningful with the weighted-average defuzzifier.
struct Constant {
  double value;
};

using Shape = std::variant<Triangle, Trapezoid, Gaussian, Constant>;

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
  return g.height * std::exp((-(x - g.mean) * (x - g.mean)) /
                             (2.0 * g.standard_deviation * g.standard_deviation));
}

inline double membership(const Constant& k, double) { return k.value; }

inline double membership(const Shape& s, double x) {
  return std::visit([x](const auto& t) { return membership(t, x); }, s);
}

// fuzzylite's class names, used by all three file formats.
const char* class_name(const Shape& s);

// Where the term is highest: a term whose peak lies outside its variable's
// range is almost certainly a typo (1 for 0.1), so validation rejects it.
bool peak_within(const Shape& s, double minimum, double maximum);

// Checks vertex order, finite parameters and heights in [0, 1]; returns a
// problem description or an empty string.
std::string shape_problem(const Shape& s);

}  // namespace swerve::fuzzy
