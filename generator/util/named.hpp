#pragma once
// An enum's names as one table (value, name), read by every place that maps
// between the two: settings files, options, datasets and error messages.
//
//   constexpr Named<Shape> shapes[] = {{Shape::a, "a"}, {Shape::b, "b"}};
//   parse_named(shapes, "b", "--shape", "shape");  // Shape::b, or InputError
//   //   "--shape: unknown shape 'c' (expected a or b)"
#include <fmt/format.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "generator/util/error.hpp"

namespace swerve {

template <class E>
struct Named {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
std::vector<std::string_view> names_of(const Named<E> (&table)[N]) {
  std::vector<std::string_view> out;
  for (const Named<E>& n : table) out.push_back(n.name);
  return out;
}

template <class E, std::size_t N>
std::string_view name_of(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  return "?";
}

// "a or b", "a, b or c"
template <class E, std::size_t N>
std::string alternatives(const Named<E> (&table)[N]) {
  std::string out;
  for (std::size_t k = 0; k < N; ++k) out += (k == 0 ? "" : k + 1 == N ? " or " : ", ") + std::string(table[k].name);
  return out;
}

// InputError "WHERE: unknown WHAT 'NAME' (expected ...)" for a name not in the table.
template <class E, std::size_t N>
E parse_named(const Named<E> (&table)[N], std::string_view name, std::string_view where, std::string_view what) {
  for (const Named<E>& n : table)
    if (n.name == name) return n.value;
  throw InputError(fmt::format("{}: unknown {} '{}' (expected {})", where, what, name, alternatives(table)));
}

}  // namespace swerve
