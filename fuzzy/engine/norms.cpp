#include "fuzzy/engine/norms.hpp"

#include <array>
#include <utility>

namespace swerve::fuzzy {
namespace {

constexpr std::array<std::pair<TNorm, NormNames>, 8> tnorms{{
    {TNorm::none, {"none", "NONE", ""}},
    {TNorm::minimum, {"Minimum", "MIN", "min"}},
    {TNorm::algebraic_product, {"AlgebraicProduct", "PROD", "prod"}},
    {TNorm::bounded_difference, {"BoundedDifference", "BDIF", "bounded_difference"}},
    {TNorm::drastic_product, {"DrasticProduct", "DPROD", "drastic_product"}},
    {TNorm::einstein_product, {"EinsteinProduct", "EPROD", "einstein_product"}},
    {TNorm::hamacher_product, {"HamacherProduct", "HPROD", "hamacher_product"}},
    {TNorm::nilpotent_minimum, {"NilpotentMinimum", "NMIN", ""}},
}};

constexpr std::array<std::pair<SNorm, NormNames>, 10> snorms{{
    {SNorm::none, {"none", "NONE", ""}},
    {SNorm::maximum, {"Maximum", "MAX", "max"}},
    {SNorm::algebraic_sum, {"AlgebraicSum", "ASUM", "probor"}},
    {SNorm::bounded_sum, {"BoundedSum", "BSUM", "bounded_sum"}},
    {SNorm::drastic_sum, {"DrasticSum", "DSUM", "drastic_sum"}},
    {SNorm::einstein_sum, {"EinsteinSum", "ESUM", "einstein_sum"}},
    {SNorm::hamacher_sum, {"HamacherSum", "HSUM", "hamacher_sum"}},
    {SNorm::nilpotent_maximum, {"NilpotentMaximum", "NMAX", ""}},
    {SNorm::normalized_sum, {"NormalizedSum", "NSUM", ""}},
    {SNorm::unbounded_sum, {"UnboundedSum", "USUM", "sum"}},
}};

template <class Table, class E>
NormNames lookup(const Table& table, E e) {
  for (const auto& [value, n] : table) {
    if (value == e) return n;
  }
  return table.front().second;
}

template <class Table, class E>
bool parse(const Table& table, std::string_view name, E& out) {
  for (const auto& [value, n] : table) {
    if (n.fll == name) {
      out = value;
      return true;
    }
  }
  return false;
}

}  // namespace

NormNames names(TNorm t) { return lookup(tnorms, t); }
NormNames names(SNorm s) { return lookup(snorms, s); }
bool parse_fll_name(std::string_view name, TNorm& out) { return parse(tnorms, name, out); }
bool parse_fll_name(std::string_view name, SNorm& out) { return parse(snorms, name, out); }

}  // namespace swerve::fuzzy
