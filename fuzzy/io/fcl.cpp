#include "fuzzy/io/fcl.hpp"

#include <fmt/core.h>

#include "fuzzy/engine/number_format.hpp"
#include "fuzzy/io/shape_text.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

[[noreturn]] void reject(const Engine& e, const std::string& why) {
  throw InputError(fmt::format("engine '{}' cannot be written as FCL: {}", e.name(), why));
}

std::string fcl_term(const Term& t) {
  // A bare number is how FCL (and fuzzylite) spells a Constant.
  if (const auto* k = std::get_if<Constant>(&t.shape)) return format_number(k->value);
  return fmt::format("{} {}", class_name(t.shape), shape_parameters(t.shape));
}

std::string range(double minimum, double maximum) {
  return fmt::format("  RANGE := ({} .. {});\n", format_number(minimum), format_number(maximum));
}

}  // namespace

std::string to_fcl(const Engine& e) {
  for (const InputVariable& v : e.inputs()) {
    if (v.lock_range) reject(e, fmt::format("input '{}' has lock-range, which FCL cannot express", v.name));
  }
  for (const OutputVariable& v : e.outputs()) {
    if (v.defuzzifier == Defuzzifier::centroid && v.resolution != 100) {
      reject(e, fmt::format("output '{}' has centroid resolution {}; FCL is read at 100", v.name, v.resolution));
    }
  }

  std::string s = "FUNCTION_BLOCK " + e.name() + "\n\nVAR_INPUT\n";
  for (const InputVariable& v : e.inputs()) s += "  " + v.name + ": REAL;\n";
  s += "END_VAR\n\nVAR_OUTPUT\n";
  for (const OutputVariable& v : e.outputs()) s += "  " + v.name + ": REAL;\n";
  s += "END_VAR\n";

  for (const InputVariable& v : e.inputs()) {
    s += "\nFUZZIFY " + v.name + "\n" + range(v.minimum, v.maximum);
    for (const Term& t : v.terms) s += fmt::format("  TERM {} := {};\n", t.name, fcl_term(t));
    s += "END_FUZZIFY\n";
  }
  for (const OutputVariable& v : e.outputs()) {
    s += "\nDEFUZZIFY " + v.name + "\n" + range(v.minimum, v.maximum);
    for (const Term& t : v.terms) s += fmt::format("  TERM {} := {};\n", t.name, fcl_term(t));
    s += fmt::format("  METHOD : {};\n", v.defuzzifier == Defuzzifier::centroid ? "COG" : "COGS");
    if (v.aggregation != SNorm::none) s += fmt::format("  ACCU : {};\n", names(v.aggregation).fcl);
    // fuzzylite: LOCK sets lock-previous outright, DEFAULT's "| NC" only adds
    // to it, so the locks go on their own line and DEFAULT stays plain.
    if (v.lock_previous && v.lock_range)
      s += "  LOCK : PREVIOUS | RANGE;\n";
    else if (v.lock_previous)
      s += "  LOCK : PREVIOUS;\n";
    else if (v.lock_range)
      s += "  LOCK : RANGE;\n";
    s += fmt::format("  DEFAULT := {};\n", format_number(v.default_value));
    s += "END_DEFUZZIFY\n";
  }
  for (const RuleBlock& b : e.rule_blocks()) {
    s += "\nRULEBLOCK " + b.name + "\n";
    s += fmt::format("  AND : {};\n  OR : {};\n  ACT : {};\n", names(b.conjunction).fcl, names(b.disjunction).fcl,
                     names(b.implication).fcl);
    for (std::size_t r = 0; r < b.rules.size(); ++r) {
      s += fmt::format("  RULE {} : {};\n", r + 1, rule_text(b.rules[r], e.inputs(), e.outputs()));
    }
    s += "END_RULEBLOCK\n";
  }
  s += "\nEND_FUNCTION_BLOCK\n";
  return s;
}

}  // namespace swerve::fuzzy
