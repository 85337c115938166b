#include "fuzzy/term.hpp"

#include <fmt/core.h>

namespace swerve::fuzzy {

const char* class_name(const Shape& s) {
  switch (s.index()) {
    case 0: return "Triangle";
    case 1: return "Trapezoid";
    case 2: return "Gaussian";
    default: return "Constant";
  }
}

bool peak_within(const Shape& s, double minimum, double maximum) {
  if (const auto* t = std::get_if<Triangle>(&s)) return t->b >= minimum && t->b <= maximum;
  if (const auto* t = std::get_if<Trapezoid>(&s)) return t->c >= minimum && t->b <= maximum;
  if (const auto* g = std::get_if<Gaussian>(&s)) return g->mean >= minimum && g->mean <= maximum;
  const double v = std::get<Constant>(s).value;
  return v >= minimum && v <= maximum;
}

namespace {

std::string height_problem(double height) {
  if (!(height >= 0.0 && height <= 1.0)) return fmt::format("height {} is not in [0, 1]", height);
  return {};
}

}  // namespace

std::string shape_problem(const Shape& s) {
  if (const auto* t = std::get_if<Triangle>(&s)) {
    if (t->a != t->a || t->b != t->b || t->c != t->c) return "Triangle has a NaN vertex";
    if (!std::isfinite(t->b)) return "Triangle peak must be finite";
    if (!(t->a <= t->b && t->b <= t->c)) return "Triangle vertices must satisfy a <= b <= c";
    return height_problem(t->height);
  }
  if (const auto* t = std::get_if<Trapezoid>(&s)) {
    if (t->a != t->a || t->b != t->b || t->c != t->c || t->d != t->d) {
      return "Trapezoid has a NaN vertex";
    }
    if (!(t->a <= t->b && t->b <= t->c && t->c <= t->d)) {
      return "Trapezoid vertices must satisfy a <= b <= c <= d";
    }
    if (t->b == infinity || t->c == -infinity) return "Trapezoid plateau must not be empty";
    return height_problem(t->height);
  }
  if (const auto* g = std::get_if<Gaussian>(&s)) {
    if (!std::isfinite(g->mean)) return "Gaussian mean must be finite";
    if (!(std::isfinite(g->standard_deviation) && g->standard_deviation > 0.0)) {
      return "Gaussian standard deviation must be finite and > 0";
    }
    return height_problem(g->height);
  }
  if (!std::isfinite(std::get<Constant>(s).value)) return "Constant value must be finite";
  return {};
}

}  // namespace swerve::fuzzy
