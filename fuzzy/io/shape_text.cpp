#include "fuzzy/io/shape_text.hpp"

#include <fmt/core.h>

#include <type_traits>

#include "fuzzy/engine/number_format.hpp"

namespace swerve::fuzzy {
namespace {

template <class T>
constexpr bool has_height = !std::is_same_v<T, Constant>;

// Every class with its fixed parameter count (Discrete takes any even count).
template <class T>
constexpr std::size_t arity = std::tuple_size_v<decltype(std::declval<T>().parameters())>;

template <class T>
T make(const std::vector<double>& p) {
  if constexpr (std::is_same_v<T, Discrete>) {
    Discrete d;
    const std::size_t pairs = p.size() / 2;
    for (std::size_t i = 0; i < pairs; ++i) d.xy.emplace_back(p[2 * i], p[2 * i + 1]);
    if (p.size() % 2 == 1) d.height = p.back();
    return d;
  } else {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      if constexpr (has_height<T>)
        return T{p[I]..., p.size() > arity<T> ? p[arity<T>] : 1.0};
      else
        return T{p[I]...};
    }
    (std::make_index_sequence<arity<T>>{});
  }
}

template <class T>
std::string arity_problem(const std::vector<double>& p) {
  if constexpr (std::is_same_v<T, Discrete>) {
    if (p.size() >= 2) return {};
    return fmt::format("Discrete takes (x, y) pairs (+ optional height), found {} parameter(s)", p.size());
  } else {
    constexpr std::size_t n = arity<T>;
    if (p.size() == n || (has_height<T> && p.size() == n + 1)) return {};
    return has_height<T>
               ? fmt::format("{} takes {} parameters (+ optional height), found {}", T::fll_class, n, p.size())
               : fmt::format("{} takes {} parameter(s), found {}", T::fll_class, n, p.size());
  }
}

template <std::size_t I = 0>
std::string parse_as(const std::string& name, const std::vector<double>& p, Shape& out) {
  if constexpr (I == std::variant_size_v<Shape>) {
    std::string known;
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((known += (K ? ", " : "") + std::string(std::variant_alternative_t<K, Shape>::fll_class)), ...);
    }
    (std::make_index_sequence<std::variant_size_v<Shape>>{});
    return fmt::format("unsupported term class '{}' (known: {})", name, known);
  } else {
    using T = std::variant_alternative_t<I, Shape>;
    if (name != T::fll_class) return parse_as<I + 1>(name, p, out);
    if (auto problem = arity_problem<T>(p); !problem.empty()) return problem;
    out = make<T>(p);
    return {};
  }
}

}  // namespace

std::string shape_parameters(const Shape& s) {
  return std::visit(
      [](const auto& t) {
        std::string text;
        for (double v : t.parameters()) {
          if (!text.empty()) text += ' ';
          text += format_number(v);
        }
        if constexpr (has_height<std::decay_t<decltype(t)>>) {
          if (t.height != 1.0) text += ' ' + format_number(t.height);
        }
        return text;
      },
      s);
}

std::string parse_shape(const std::string& class_name, const std::vector<double>& p, Shape& out) {
  return parse_as(class_name, p, out);
}

}  // namespace swerve::fuzzy
