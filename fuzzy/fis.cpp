#include "fuzzy/fis.hpp"

#include <fmt/core.h>

#include "fuzzy/number_format.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

[[noreturn]] void reject(const Engine& e, const std::string& why) {
  throw InputError(fmt::format("engine '{}' cannot be written as FIS: {}", e.name(), why));
}

std::string_view fis_name(TNorm t) {
  switch (t) {
    case TNorm::minimum: return "min";
    case TNorm::algebraic_product: return "prod";
    case TNorm::bounded_difference: return "bounded_difference";
    case TNorm::none: break;
  }
  return "";
}

std::string_view fis_name(SNorm s) {
  switch (s) {
    case SNorm::maximum: return "max";
    case SNorm::algebraic_sum: return "probor";
    case SNorm::bounded_sum: return "bounded_sum";
    case SNorm::none: break;
  }
  return "";
}

std::string numbers(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) {
    if (!s.empty()) s += ' ';
    s += format_number(v);
  }
  return s;
}

// fuzzylite's FisImporter takes an extra trailing parameter as the height.
std::string fis_term(const Term& t) {
  const auto h = [](double height) { return height == 1.0 ? std::string() : fmt::format(" {}", format_number(height)); };
  if (const auto* x = std::get_if<Triangle>(&t.shape)) {
    return fmt::format("'{}':'trimf',[{}{}]", t.name, numbers({x->a, x->b, x->c}), h(x->height));
  }
  if (const auto* x = std::get_if<Trapezoid>(&t.shape)) {
    return fmt::format("'{}':'trapmf',[{}{}]", t.name, numbers({x->a, x->b, x->c, x->d}), h(x->height));
  }
  if (const auto* x = std::get_if<Gaussian>(&t.shape)) {
    // MATLAB's gaussmf takes [sigma mean].
    return fmt::format("'{}':'gaussmf',[{}{}]", t.name, numbers({x->standard_deviation, x->mean}), h(x->height));
  }
  return fmt::format("'{}':'constant',[{}]", t.name, format_number(std::get<Constant>(t.shape).value));
}

}  // namespace

std::string to_fis(const Engine& e) {
  if (e.rule_blocks().size() != 1) reject(e, "FIS holds exactly one rule block");
  const RuleBlock& block = e.rule_blocks().front();
  const OutputVariable& first = e.outputs().front();
  for (const InputVariable& v : e.inputs()) {
    if (v.lock_range) reject(e, fmt::format("input '{}' has lock-range, which FIS cannot express", v.name));
  }
  for (const OutputVariable& v : e.outputs()) {
    if (v.aggregation != first.aggregation || v.defuzzifier != first.defuzzifier) {
      reject(e, "all outputs must share one aggregation and one defuzzifier");
    }
    if (v.defuzzifier == Defuzzifier::centroid && v.resolution != 100) {
      reject(e, fmt::format("output '{}' has centroid resolution {}; FIS is read at 100", v.name, v.resolution));
    }
  }
  const bool centroid = first.defuzzifier == Defuzzifier::centroid;

  std::string s = "[System]\n";
  s += fmt::format("Name='{}'\n", e.name());
  s += fmt::format("Type='{}'\n", centroid ? "mamdani" : "sugeno");
  s += "Version=2.0\n";
  s += fmt::format("NumInputs={}\nNumOutputs={}\nNumRules={}\n", e.inputs().size(), e.outputs().size(),
                   block.rules.size());
  // FIS needs a name for every method; unused ones take MATLAB's defaults.
  const auto or_default = [](std::string_view n, std::string_view d) { return n.empty() ? d : n; };
  s += fmt::format("AndMethod='{}'\n", or_default(fis_name(block.conjunction), "min"));
  s += fmt::format("OrMethod='{}'\n", or_default(fis_name(block.disjunction), "max"));
  s += fmt::format("ImpMethod='{}'\n", or_default(fis_name(block.implication), "min"));
  s += fmt::format("AggMethod='{}'\n", or_default(fis_name(first.aggregation), "max"));
  s += fmt::format("DefuzzMethod='{}'\n", centroid ? "centroid" : "wtaver");

  for (std::size_t i = 0; i < e.inputs().size(); ++i) {
    const InputVariable& v = e.inputs()[i];
    s += fmt::format("\n[Input{}]\nName='{}'\nRange=[{}]\nNumMFs={}\n", i + 1, v.name,
                     numbers({v.minimum, v.maximum}), v.terms.size());
    for (std::size_t t = 0; t < v.terms.size(); ++t) s += fmt::format("MF{}={}\n", t + 1, fis_term(v.terms[t]));
  }
  for (std::size_t i = 0; i < e.outputs().size(); ++i) {
    const OutputVariable& v = e.outputs()[i];
    s += fmt::format("\n[Output{}]\nName='{}'\nRange=[{}]\n", i + 1, v.name, numbers({v.minimum, v.maximum}));
    s += fmt::format("Default={}\nLockPrevious={}\nLockRange={}\nNumMFs={}\n", format_number(v.default_value),
                     v.lock_previous ? 1 : 0, v.lock_range ? 1 : 0, v.terms.size());
    for (std::size_t t = 0; t < v.terms.size(); ++t) s += fmt::format("MF{}={}\n", t + 1, fis_term(v.terms[t]));
  }

  s += "\n[Rules]\n";
  for (std::size_t r = 0; r < block.rules.size(); ++r) {
    const Rule& rule = block.rules[r];
    std::vector<long> in(e.inputs().size(), 0), out(e.outputs().size(), 0);
    bool has_and = false, has_or = false;
    for (const Token& token : rule.antecedent) {
      if (token.kind == Token::Kind::conjunction) has_and = true;
      if (token.kind == Token::Kind::disjunction) has_or = true;
      if (token.kind != Token::Kind::proposition) continue;
      const Proposition& p = token.proposition;
      if (in[p.input] != 0) reject(e, fmt::format("rule {} names input '{}' twice", r + 1, e.inputs()[p.input].name));
      in[p.input] = static_cast<long>(p.term + 1) * (p.negated ? -1 : 1);
    }
    if (has_and && has_or) reject(e, fmt::format("rule {} mixes 'and' with 'or'", r + 1));
    for (const Conclusion& c : rule.consequent) {
      if (out[c.output] != 0) reject(e, fmt::format("rule {} names output '{}' twice", r + 1, e.outputs()[c.output].name));
      out[c.output] = static_cast<long>(c.term + 1);
    }
    std::string line;
    for (long x : in) line += fmt::format("{} ", x);
    line.back() = ',';
    for (long x : out) line += fmt::format(" {}", x);
    s += fmt::format("{} ({}) : {}\n", line, format_number(rule.weight), has_or ? 2 : 1);
  }
  return s;
}

}  // namespace swerve::fuzzy
