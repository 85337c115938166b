#include "generator/sweep/axis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "generator/util/error.hpp"

namespace swerve {

namespace {

// The double a 12-significant-digit decimal literal of x would parse to.
double decimal12(double x) {
  const std::string s = fmt::format("{:.12g}", x);
  return std::strtod(s.c_str(), nullptr);
}

bool passes(double v, NumberCheck c) {
  const bool low = c.min_exclusive ? v <= c.min : v < c.min;
  return !low && v <= c.max;
}

std::string expectation(NumberCheck c) {
  if (c.max >= 1e300) return fmt::format("{} {:g}", c.min_exclusive ? ">" : ">=", c.min);
  return fmt::format("between {:g} and {:g}", c.min, c.max);
}

void check_unique(const std::vector<double>& values, const std::vector<const toml::node*>& nodes,
                  const TomlSection& where, std::string_view key) {
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (values[i] == values[j]) where.fail_at(*nodes[i], key, fmt::format("value {:g} appears twice", values[i]));
}

std::vector<double> read_range(const toml::table& t, const TomlSection& where, std::string_view key,
                               NumberCheck check) {
  TomlSection r(t, where.dotted(key), where.file());
  for (const char* k : {"start", "stop", "step"})
    if (!r.has(k)) where.fail_at(t, key, fmt::format("a range needs start, stop and step ('{}' is missing)", k));
  double start = 0, stop = 0, step = 0;
  r.read("start", start);
  r.read("stop", stop);
  r.read("step", step);
  r.finish();
  std::vector<double> v = expand_range(start, stop, step, where, t, key);
  if (v.empty())
    where.fail_at(t, key, fmt::format("the range gives no value: stop ({:g}) is below start ({:g})", stop, start));
  for (double x : v)
    if (!passes(x, check))
      where.fail_at(t, key, fmt::format("range value {:g} is out of range: must be {}", x, expectation(check)));
  return v;
}

}  // namespace

std::vector<double> expand_range(double start, double stop, double step, const TomlSection& where,
                                 const toml::node& node, std::string_view key) {
  if (!(step > 0.0)) where.fail_at(node, key, fmt::format("range step must be > 0 (got {:g})", step));
  if (stop < start) return {};
  // A stop that start + k·step reaches up to rounding is included.
  const double n = std::floor((stop - start) / step * (1.0 + 1e-12) + 1e-9);
  if (n + 1.0 > static_cast<double>(max_axis_values))
    where.fail_at(node, key, fmt::format("the range gives {:g} values, more than {}", n + 1.0, max_axis_values));
  std::vector<double> v;
  for (std::size_t i = 0; i <= static_cast<std::size_t>(n); ++i)
    v.push_back(decimal12(start + static_cast<double>(i) * step));
  return v;
}

std::vector<double> read_number_axis(TomlSection& section, std::string_view key, NumberCheck check,
                                     std::vector<double> fallback) {
  const toml::node* n = section.node(key);
  if (!n) return fallback;
  if (const toml::table* t = n->as_table()) return read_range(*t, section, key, check);
  std::vector<double> values;
  std::vector<const toml::node*> nodes;
  if (const toml::array* a = n->as_array()) {
    if (a->empty()) section.fail_at(*n, key, "empty list: an axis needs at least one value");
    if (a->size() > max_axis_values)
      section.fail_at(*n, key, fmt::format("{} values, more than {}", a->size(), max_axis_values));
    for (const toml::node& e : *a) {
      values.push_back(number_of(e, section, key, check));
      nodes.push_back(&e);
    }
  } else if (n->is_number()) {
    values.push_back(number_of(*n, section, key, check));
    nodes.push_back(n);
  } else {
    section.fail_at(
        *n, key,
        fmt::format("expected a number, a list of numbers or a range {{start, stop, step}}, got {}", type_name(*n)));
  }
  check_unique(values, nodes, section, key);
  return values;
}

std::vector<Surface> read_surface_axis(TomlSection& section, std::string_view key, std::vector<Surface> fallback) {
  const toml::node* n = section.node(key);
  if (!n) return fallback;
  std::vector<const toml::node*> nodes;
  if (const toml::array* a = n->as_array()) {
    if (a->empty()) section.fail_at(*n, key, "empty list: an axis needs at least one value");
    for (const toml::node& e : *a) nodes.push_back(&e);
  } else {
    nodes.push_back(n);
  }
  std::vector<Surface> out;
  for (const toml::node* e : nodes) {
    auto name = e->value_exact<std::string>();
    if (!name)
      section.fail_at(*e, key, fmt::format("expected a surface name (dry, wet, snow or ice), got {}", type_name(*e)));
    Surface s;
    try {
      s = parse_surface(*name, "surface");
    } catch (const InputError&) {
      section.fail_at(*e, key, fmt::format("unknown surface '{}' (expected dry, wet, snow or ice)", *name));
    }
    for (Surface prev : out)
      if (prev == s) section.fail_at(*e, key, fmt::format("surface '{}' appears twice", *name));
    out.push_back(s);
  }
  return out;
}

}  // namespace swerve
