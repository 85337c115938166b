#pragma once
// The operators an engine can use, each computed exactly as fuzzylite 6.0
// computes it (including its NaN-ignoring min/max). `none` means "not set":
// fuzzylite accepts that as long as no rule needs the operator.
#include <limits>
#include <string_view>

#include "fuzzy/term.hpp"

namespace swerve::fuzzy {

enum class TNorm { none, minimum, algebraic_product, bounded_difference };
enum class SNorm { none, maximum, algebraic_sum, bounded_sum };
enum class Defuzzifier { centroid, weighted_average };

inline double compute(TNorm t, double a, double b) {
  switch (t) {
    case TNorm::minimum: return fl_min(a, b);
    case TNorm::algebraic_product: return a * b;
    case TNorm::bounded_difference: return fl_max(0.0, a + b - 1.0);
    case TNorm::none: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

inline double compute(SNorm s, double a, double b) {
  switch (s) {
    case SNorm::maximum: return fl_max(a, b);
    case SNorm::algebraic_sum: return a + b - (a * b);
    case SNorm::bounded_sum: return fl_min(1.0, a + b);
    case SNorm::none: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// fuzzylite class names ("Minimum", ...; "none" for none), as FLL writes them.
std::string_view fll_name(TNorm t);
std::string_view fll_name(SNorm s);
// Returns false if the name is not one of ours.
bool parse_fll_name(std::string_view name, TNorm& out);
bool parse_fll_name(std::string_view name, SNorm& out);

}  // namespace swerve::fuzzy
