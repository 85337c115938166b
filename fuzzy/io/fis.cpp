#include "fuzzy/io/fis.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <type_traits>

#include "fuzzy/engine/number_format.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

[[noreturn]] void reject(const Engine& e, const std::string& why) {
  throw InputError(fmt::format("engine '{}' cannot be written as FIS: {}", e.name(), why));
}

template <class Norm>
std::string_view fis_name(const Engine& e, Norm n, std::string_view what) {
  if (n != Norm::none && names(n).fis.empty()) {
    reject(e, fmt::format("{} {} has no FIS name", what, names(n).fll));
  }
  return names(n).fis;
}

std::string numbers(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) {
    if (!s.empty()) s += ' ';
    s += format_number(v);
  }
  return s;
}

// MATLAB's name and parameter order for a term, within the variable
// [minimum, maximum]; `input` says whether values beyond the range reach it.
std::string fis_term(const Engine& e, const std::string& variable, bool input, double minimum, double maximum,
                     const Term& t) {
  const auto refuse = [&](const std::string& why) {
    reject(e, fmt::format("{} '{}', term '{}': {}", input ? "input" : "output", variable, t.name, why));
  };
  const double width = maximum - minimum;
  const double far_left = minimum - fis_far_ranges * width, far_right = maximum + fis_far_ranges * width;
  const auto mf = [&](std::string_view name, std::initializer_list<double> values) {
    return fmt::format("'{}':'{}',[{}]", t.name, name, numbers(values));
  };
  return std::visit(
      [&](const auto& s) -> std::string {
        using S = std::decay_t<decltype(s)>;
        if constexpr (!std::is_same_v<S, Constant>) {
          if (s.height != 1.0) refuse(fmt::format("height {} (MATLAB's terms have none)", format_number(s.height)));
        }
        if constexpr (std::is_same_v<S, Triangle> || std::is_same_v<S, Trapezoid>) {
          // As a trapezoid a <= b <= c <= d; MATLAB needs a < b <= c < d, finite.
          const bool triangle = std::is_same_v<S, Triangle>;
          double a = s.a, b = s.b, c, d;
          if constexpr (std::is_same_v<S, Triangle>)
            c = s.b, d = s.c;
          else
            c = s.c, d = s.d;
          // fuzzylite: an infinite outer vertex makes the whole side 1.
          if (a == -infinity) a = far_left - width, b = far_left;
          if (d == infinity) c = far_right, d = far_right + width;
          if (!input && a == b && a == minimum) a = minimum - width;
          if (!input && c == d && d == maximum) d = maximum + width;
          if (a == b || c == d)
            refuse("a vertical edge (a == b or c == d), which MATLAB's trimf and trapmf cannot draw");
          if (triangle && b == c) return mf("trimf", {a, b, d});
          return mf("trapmf", {a, b, c, d});
        } else if constexpr (std::is_same_v<S, Gaussian>) {
          return mf("gaussmf", {s.standard_deviation, s.mean});
        } else if constexpr (std::is_same_v<S, Constant>) {
          return mf("constant", {s.value});
        } else if constexpr (std::is_same_v<S, Bell>) {
          return mf("gbellmf", {s.width, s.slope, s.center});
        } else if constexpr (std::is_same_v<S, GaussianProduct>) {
          return mf("gauss2mf", {s.standard_deviation_a, s.mean_a, s.standard_deviation_b, s.mean_b});
        } else if constexpr (std::is_same_v<S, PiShape>) {
          return mf("pimf", {s.bottom_left, s.top_left, s.top_right, s.bottom_right});
        } else if constexpr (std::is_same_v<S, SShape>) {
          return mf("smf", {s.start, s.end});
        } else if constexpr (std::is_same_v<S, ZShape>) {
          return mf("zmf", {s.start, s.end});
        } else if constexpr (std::is_same_v<S, Sigmoid>) {
          return mf("sigmf", {s.slope, s.inflection});
        } else if constexpr (std::is_same_v<S, SigmoidProduct>) {
          return mf("psigmf", {s.rising, s.left, s.falling, s.right});
        } else {
          refuse(fmt::format("MATLAB has no membership function for fuzzylite's {}", S::fll_class));
          return {};
        }
      },
      t.shape);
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
    if (v.lock_previous) reject(e, fmt::format("output '{}' has lock-previous, which FIS cannot express", v.name));
    if (v.lock_range && v.defuzzifier != Defuzzifier::centroid) {
      reject(e, fmt::format("output '{}' has lock-range, which FIS cannot express", v.name));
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
  s += fmt::format("AndMethod='{}'\n", or_default(fis_name(e, block.conjunction, "conjunction"), "min"));
  s += fmt::format("OrMethod='{}'\n", or_default(fis_name(e, block.disjunction, "disjunction"), "max"));
  s += fmt::format("ImpMethod='{}'\n", or_default(fis_name(e, block.implication, "implication"), "min"));
  s += fmt::format("AggMethod='{}'\n", or_default(fis_name(e, first.aggregation, "aggregation"), "max"));
  s += fmt::format("DefuzzMethod='{}'\n", centroid ? "centroid" : "wtaver");

  for (std::size_t i = 0; i < e.inputs().size(); ++i) {
    const InputVariable& v = e.inputs()[i];
    s += fmt::format("\n[Input{}]\nName='{}'\nRange=[{}]\nNumMFs={}\n", i + 1, v.name, numbers({v.minimum, v.maximum}),
                     v.terms.size());
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      s += fmt::format("MF{}={}\n", t + 1, fis_term(e, v.name, true, v.minimum, v.maximum, v.terms[t]));
    }
  }
  for (std::size_t i = 0; i < e.outputs().size(); ++i) {
    const OutputVariable& v = e.outputs()[i];
    s += fmt::format("\n[Output{}]\nName='{}'\nRange=[{}]\n", i + 1, v.name, numbers({v.minimum, v.maximum}));
    s += fmt::format("NumMFs={}\n", v.terms.size());
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      s += fmt::format("MF{}={}\n", t + 1, fis_term(e, v.name, false, v.minimum, v.maximum, v.terms[t]));
    }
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
      if (out[c.output] != 0)
        reject(e, fmt::format("rule {} names output '{}' twice", r + 1, e.outputs()[c.output].name));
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
