#include "fuzzy/shape_text.hpp"

#include <fmt/core.h>

#include "fuzzy/number_format.hpp"

namespace swerve::fuzzy {
namespace {

std::string join(std::initializer_list<double> values, double height) {
  std::string s;
  for (double v : values) {
    if (!s.empty()) s += ' ';
    s += format_number(v);
  }
  if (height != 1.0) s += ' ' + format_number(height);
  return s;
}

}  // namespace

std::string shape_parameters(const Shape& s) {
  if (const auto* t = std::get_if<Triangle>(&s)) return join({t->a, t->b, t->c}, t->height);
  if (const auto* t = std::get_if<Trapezoid>(&s)) return join({t->a, t->b, t->c, t->d}, t->height);
  if (const auto* g = std::get_if<Gaussian>(&s)) return join({g->mean, g->standard_deviation}, g->height);
  return format_number(std::get<Constant>(s).value);
}

std::string parse_shape(const std::string& class_name, const std::vector<double>& p, Shape& out) {
  const auto arity = [&](std::size_t n, bool height) -> std::string {
    if (p.size() == n || (height && p.size() == n + 1)) return {};
    return height ? fmt::format("{} takes {} parameters (+ optional height), found {}", class_name, n, p.size())
                  : fmt::format("{} takes {} parameter(s), found {}", class_name, n, p.size());
  };
  std::string problem;
  if (class_name == "Triangle") {
    if ((problem = arity(3, true)).empty()) out = Triangle{p[0], p[1], p[2], p.size() > 3 ? p[3] : 1.0};
  } else if (class_name == "Trapezoid") {
    if ((problem = arity(4, true)).empty()) out = Trapezoid{p[0], p[1], p[2], p[3], p.size() > 4 ? p[4] : 1.0};
  } else if (class_name == "Gaussian") {
    if ((problem = arity(2, true)).empty()) out = Gaussian{p[0], p[1], p.size() > 2 ? p[2] : 1.0};
  } else if (class_name == "Constant") {
    if ((problem = arity(1, false)).empty()) out = Constant{p[0]};
  } else {
    problem = fmt::format("unsupported term class '{}' (Triangle, Trapezoid, Gaussian, Constant)", class_name);
  }
  return problem;
}

}  // namespace swerve::fuzzy
