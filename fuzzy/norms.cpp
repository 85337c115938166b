#include "fuzzy/norms.hpp"

namespace swerve::fuzzy {

std::string_view fll_name(TNorm t) {
  switch (t) {
    case TNorm::minimum: return "Minimum";
    case TNorm::algebraic_product: return "AlgebraicProduct";
    case TNorm::bounded_difference: return "BoundedDifference";
    case TNorm::none: break;
  }
  return "none";
}

std::string_view fll_name(SNorm s) {
  switch (s) {
    case SNorm::maximum: return "Maximum";
    case SNorm::algebraic_sum: return "AlgebraicSum";
    case SNorm::bounded_sum: return "BoundedSum";
    case SNorm::none: break;
  }
  return "none";
}

bool parse_fll_name(std::string_view name, TNorm& out) {
  for (TNorm t : {TNorm::none, TNorm::minimum, TNorm::algebraic_product,
                  TNorm::bounded_difference}) {
    if (fll_name(t) == name) {
      out = t;
      return true;
    }
  }
  return false;
}

bool parse_fll_name(std::string_view name, SNorm& out) {
  for (SNorm s : {SNorm::none, SNorm::maximum, SNorm::algebraic_sum, SNorm::bounded_sum}) {
    if (fll_name(s) == name) {
      out = s;
      return true;
    }
  }
  return false;
}

}  // namespace swerve::fuzzy
