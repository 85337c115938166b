#pragma once
// The operators an engine can use, each computed exactly as fuzzylite 6.0
// computes it (including its NaN-ignoring min/max). `none` means "not set":
// fuzzylite accepts that as long as no rule needs the operator.
#include <limits>
#include <string_view>

#include "fuzzy/engine/term.hpp"

namespace swerve::fuzzy {

enum class TNorm {
  none,
  minimum,
  algebraic_product,
  bounded_difference,
  drastic_product,
  einstein_product,
  hamacher_product,
  nilpotent_minimum
};
enum class SNorm {
  none,
  maximum,
  algebraic_sum,
  bounded_sum,
  drastic_sum,
  einstein_sum,
  hamacher_sum,
  nilpotent_maximum,
  normalized_sum,
  unbounded_sum
};
enum class Defuzzifier { centroid, weighted_average };

inline double compute(TNorm t, double a, double b) {
  switch (t) {
    case TNorm::minimum: return fl_min(a, b);
    case TNorm::algebraic_product: return a * b;
    case TNorm::bounded_difference: return fl_max(0.0, a + b - 1.0);
    case TNorm::drastic_product: return fl_eq(fl_max(a, b), 1.0) ? fl_min(a, b) : 0.0;
    case TNorm::einstein_product: return (a * b) / (2.0 - (a + b - a * b));
    case TNorm::hamacher_product: return fl_eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b);
    case TNorm::nilpotent_minimum: return fl_gt(a + b, 1.0) ? fl_min(a, b) : 0.0;
    case TNorm::none: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

inline double compute(SNorm s, double a, double b) {
  switch (s) {
    case SNorm::maximum: return fl_max(a, b);
    case SNorm::algebraic_sum: return a + b - (a * b);
    case SNorm::bounded_sum: return fl_min(1.0, a + b);
    case SNorm::drastic_sum: return fl_eq(fl_min(a, b), 0.0) ? fl_max(a, b) : 1.0;
    case SNorm::einstein_sum: return (a + b) / (1.0 + a * b);
    case SNorm::hamacher_sum: return fl_eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case SNorm::nilpotent_maximum: return fl_lt(a + b, 1.0) ? fl_max(a, b) : 1.0;
    case SNorm::normalized_sum: return (a + b) / fl_max(1.0, a + b);
    case SNorm::unbounded_sum: return a + b;
    case SNorm::none: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Each operator's name in the three file formats: fuzzylite's class name
// (FLL; "none" for none), its FCL keyword, and its FIS name (MATLAB's min,
// prod, max, probor, sum; the others as GNU Octave's fuzzy-logic-toolkit
// names them; empty where FIS has none).
struct NormNames {
  std::string_view fll, fcl, fis;
};
NormNames names(TNorm t);
NormNames names(SNorm s);
inline std::string_view fll_name(TNorm t) { return names(t).fll; }
inline std::string_view fll_name(SNorm s) { return names(s).fll; }
// Returns false if the name is not one of ours.
bool parse_fll_name(std::string_view name, TNorm& out);
bool parse_fll_name(std::string_view name, SNorm& out);

}  // namespace swerve::fuzzy
