#include "fuzzy/engine/term.hpp"

#include <fmt/core.h>

#include <algorithm>

namespace swerve::fuzzy {

std::string_view class_name(const Shape& s) {
  return std::visit([](const auto& t) { return std::decay_t<decltype(t)>::fll_class; }, s);
}

namespace {

struct Interval {
  double lo, hi;
};

// Where each class reaches its highest membership.
Interval peak(const Triangle& t) { return {t.b, t.b}; }
Interval peak(const Trapezoid& t) { return {t.b, t.c}; }
Interval peak(const Gaussian& t) { return {t.mean, t.mean}; }
Interval peak(const Constant& t) { return {t.value, t.value}; }
Interval peak(const Bell& t) { return {t.center, t.center}; }
Interval peak(const Binary& t) {
  return t.direction > t.start ? Interval{t.start, infinity} : Interval{-infinity, t.start};
}
Interval peak(const Concave& t) {
  return t.inflection <= t.end ? Interval{t.end, infinity} : Interval{-infinity, t.end};
}
Interval peak(const Cosine& t) { return {t.center, t.center}; }
Interval peak(const Discrete& t) {
  double best = -infinity;
  for (const auto& p : t.xy) best = std::max(best, p.second);
  Interval out{infinity, -infinity};
  for (const auto& [x, y] : t.xy) {
    if (y == best) out = {std::min(out.lo, x), std::max(out.hi, x)};
  }
  if (t.xy.front().second == best) out.lo = -infinity;
  if (t.xy.back().second == best) out.hi = infinity;
  return out;
}
Interval peak(const GaussianProduct& t) { return {std::min(t.mean_a, t.mean_b), std::max(t.mean_a, t.mean_b)}; }
Interval peak(const PiShape& t) { return {t.top_left, t.top_right}; }
Interval peak(const Ramp& t) { return t.start < t.end ? Interval{t.end, infinity} : Interval{-infinity, t.end}; }
Interval peak(const Rectangle& t) { return {t.start, t.end}; }
Interval peak(const SShape& t) { return {t.end, infinity}; }
Interval peak(const Sigmoid& t) {
  if (t.slope == 0.0) return {-infinity, infinity};
  return t.slope > 0.0 ? Interval{t.inflection, infinity} : Interval{-infinity, t.inflection};
}
Interval peak(const SigmoidDifference& t) { return {std::min(t.left, t.right), std::max(t.left, t.right)}; }
Interval peak(const SigmoidProduct& t) { return {std::min(t.left, t.right), std::max(t.left, t.right)}; }
Interval peak(const Spike& t) { return {t.center, t.center}; }
Interval peak(const ZShape& t) { return {-infinity, t.start}; }

std::string height_problem(double height) {
  if (!(height >= 0.0 && height <= 1.0)) return fmt::format("height {} is not in [0, 1]", height);
  return {};
}

template <class T>
std::string finite_parameters(const T& t) {
  for (double p : t.parameters()) {
    if (!std::isfinite(p)) return fmt::format("{} parameters must be finite", T::fll_class);
  }
  return {};
}

// Class-specific checks; every class but Triangle, Trapezoid and Constant
// then needs finite parameters and a height in [0, 1].
std::string own_problem(const Triangle& t) {
  if (t.a != t.a || t.b != t.b || t.c != t.c) return "Triangle has a NaN vertex";
  if (!std::isfinite(t.b)) return "Triangle peak must be finite";
  if (!(t.a <= t.b && t.b <= t.c)) return "Triangle vertices must satisfy a <= b <= c";
  return height_problem(t.height);
}
std::string own_problem(const Trapezoid& t) {
  if (t.a != t.a || t.b != t.b || t.c != t.c || t.d != t.d) return "Trapezoid has a NaN vertex";
  if (!(t.a <= t.b && t.b <= t.c && t.c <= t.d)) return "Trapezoid vertices must satisfy a <= b <= c <= d";
  if (t.b == infinity || t.c == -infinity) return "Trapezoid plateau must not be empty";
  return height_problem(t.height);
}
std::string own_problem(const Constant& t) {
  return std::isfinite(t.value) ? std::string() : "Constant value must be finite";
}
std::string own_problem(const Gaussian& t) {
  return t.standard_deviation > 0.0 ? std::string() : "Gaussian standard deviation must be > 0";
}
std::string own_problem(const Bell& t) { return t.width != 0.0 ? std::string() : "Bell width must not be 0"; }
std::string own_problem(const Binary& t) {
  return t.direction != t.start ? std::string() : "Binary direction must differ from its start";
}
std::string own_problem(const Concave& t) {
  return t.inflection != t.end ? std::string() : "Concave inflection must differ from its end";
}
std::string own_problem(const Cosine& t) { return t.width > 0.0 ? std::string() : "Cosine width must be > 0"; }
std::string own_problem(const Discrete& t) {
  if (t.xy.empty()) return "Discrete needs at least one (x, y) pair";
  for (std::size_t i = 1; i < t.xy.size(); ++i) {
    if (!(t.xy[i - 1].first < t.xy[i].first)) return "Discrete x values must be strictly increasing";
  }
  for (const auto& [x, y] : t.xy) {
    if (!(y >= 0.0 && y <= 1.0)) return fmt::format("Discrete y value {} is not in [0, 1]", y);
  }
  return {};
}
std::string own_problem(const GaussianProduct& t) {
  return t.standard_deviation_a > 0.0 && t.standard_deviation_b > 0.0
             ? std::string()
             : "GaussianProduct standard deviations must be > 0";
}
std::string own_problem(const PiShape& t) {
  return t.bottom_left < t.top_left && t.top_left <= t.top_right && t.top_right < t.bottom_right
             ? std::string()
             : "PiShape needs bottom_left < top_left <= top_right < bottom_right";
}
std::string own_problem(const Ramp& t) {
  return t.start != t.end ? std::string() : "Ramp start must differ from its end";
}
std::string own_problem(const Rectangle& t) {
  return t.start <= t.end ? std::string() : "Rectangle start must not exceed its end";
}
std::string own_problem(const SShape& t) { return t.start < t.end ? std::string() : "SShape needs start < end"; }
std::string own_problem(const Sigmoid&) { return {}; }
std::string own_problem(const SigmoidDifference&) { return {}; }
std::string own_problem(const SigmoidProduct&) { return {}; }
std::string own_problem(const Spike& t) { return t.width > 0.0 ? std::string() : "Spike width must be > 0"; }
std::string own_problem(const ZShape& t) { return t.start < t.end ? std::string() : "ZShape needs start < end"; }

}  // namespace

bool peak_within(const Shape& s, double minimum, double maximum) {
  const Interval p = std::visit([](const auto& t) { return peak(t); }, s);
  return p.lo <= maximum && p.hi >= minimum;
}

std::string shape_problem(const Shape& s) {
  return std::visit(
      [](const auto& t) -> std::string {
        using T = std::decay_t<decltype(t)>;
        if constexpr (std::is_same_v<T, Triangle> || std::is_same_v<T, Trapezoid> || std::is_same_v<T, Constant>) {
          return own_problem(t);
        } else {
          if (auto p = finite_parameters(t); !p.empty()) return p;
          if (auto p = own_problem(t); !p.empty()) return p;
          return height_problem(t.height);
        }
      },
      s);
}

}  // namespace swerve::fuzzy
