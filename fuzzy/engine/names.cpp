#include "fuzzy/engine/names.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace swerve::fuzzy {
namespace {

// Rule keywords, fuzzylite hedges, fuzzylite's FunctionFactory names, and the
// FCL block tags (a variable called END_VAR would close its FCL block).
constexpr std::string_view reserved[] = {"if",
                                         "then",
                                         "is",
                                         "and",
                                         "or",
                                         "with",
                                         "not",
                                         "any",
                                         "very",
                                         "somewhat",
                                         "seldom",
                                         "extremely",
                                         "gt",
                                         "ge",
                                         "eq",
                                         "neq",
                                         "le",
                                         "lt",
                                         "min",
                                         "max",
                                         "acos",
                                         "asin",
                                         "atan",
                                         "ceil",
                                         "cos",
                                         "cosh",
                                         "exp",
                                         "abs",
                                         "fabs",
                                         "floor",
                                         "log",
                                         "log10",
                                         "round",
                                         "sin",
                                         "sinh",
                                         "sqrt",
                                         "tan",
                                         "tanh",
                                         "log1p",
                                         "acosh",
                                         "asinh",
                                         "atanh",
                                         "pow",
                                         "atan2",
                                         "fmod",
                                         "FUNCTION_BLOCK",
                                         "END_FUNCTION_BLOCK",
                                         "VAR_INPUT",
                                         "VAR_OUTPUT",
                                         "END_VAR",
                                         "FUZZIFY",
                                         "END_FUZZIFY",
                                         "DEFUZZIFY",
                                         "END_DEFUZZIFY",
                                         "RULEBLOCK",
                                         "END_RULEBLOCK"};

}  // namespace

std::string name_problem(std::string_view name) {
  if (name.empty()) return "name is empty";
  const auto is_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  const auto is_rest = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (!is_start(name.front()) || !std::all_of(name.begin(), name.end(), is_rest)) {
    return "name '" + std::string(name) + "' is not an identifier (letters, digits and '_', not starting with a digit)";
  }
  if (std::find(std::begin(reserved), std::end(reserved), name) != std::end(reserved)) {
    return "name '" + std::string(name) + "' is a reserved word in fuzzylite rules";
  }
  return {};
}

std::string label_problem(std::string_view label) {
  if (label.find_first_of("\n\r#") != std::string_view::npos) {
    return "name '" + std::string(label) + "' must be one line without '#'";
  }
  if (!label.empty() && (std::isspace(static_cast<unsigned char>(label.front())) ||
                         std::isspace(static_cast<unsigned char>(label.back())))) {
    return "name '" + std::string(label) + "' must not start or end with a blank";
  }
  return {};
}

}  // namespace swerve::fuzzy
