#include "fuzzy/engine/engine.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fuzzy/engine/names.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

// Tabulating the output terms costs resolution * terms doubles; beyond this
// the centroid evaluates memberships on the fly (same numbers, slower).
constexpr std::size_t max_tabulated = std::size_t{1} << 18;
constexpr int max_resolution = 10'000'000;

// fuzzylite's Op::bound (NaN passes through).
double bound(double x, double minimum, double maximum) {
  if (x > maximum) return maximum;
  if (x < minimum) return minimum;
  return x;
}

// fuzzylite's Op::isGt(activation, 0) written out: fired iff >= macheps.
bool fires(double activation) { return activation >= fl_macheps; }

[[noreturn]] void fail(const std::string& engine, const std::string& problem) {
  throw InputError(fmt::format("engine '{}': {}", engine, problem));
}

void check_terms(const std::string& engine, const std::string& what, const std::string& variable,
                 const std::vector<Term>& terms, double minimum, double maximum) {
  if (terms.empty()) fail(engine, fmt::format("{} '{}' has no terms", what, variable));
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const Term& t = terms[i];
    const std::string where = fmt::format("{} '{}', term '{}'", what, variable, t.name);
    if (auto p = name_problem(t.name); !p.empty()) fail(engine, fmt::format("{}: {}", where, p));
    for (std::size_t j = 0; j < i; ++j) {
      if (terms[j].name == t.name) fail(engine, fmt::format("{}: duplicate term name", where));
    }
    if (auto p = shape_problem(t.shape); !p.empty()) fail(engine, fmt::format("{}: {}", where, p));
    if (!peak_within(t.shape, minimum, maximum)) {
      fail(engine, fmt::format("{}: term outside its range [{}, {}]", where, minimum, maximum));
    }
  }
}

void check_range(const std::string& engine, const std::string& what, const std::string& variable, double minimum,
                 double maximum) {
  if (!(std::isfinite(minimum) && std::isfinite(maximum) && minimum < maximum)) {
    fail(engine, fmt::format("{} '{}': range [{}, {}] must be finite with minimum < maximum", what, variable, minimum,
                             maximum));
  }
}

}  // namespace

void Workspace::restart() {
  std::fill(last_.begin(), last_.end(), std::numeric_limits<double>::quiet_NaN());
  std::fill(previous_.begin(), previous_.end(), std::numeric_limits<double>::quiet_NaN());
}

Engine::Engine(std::string name, std::vector<InputVariable> inputs, std::vector<OutputVariable> outputs,
               std::vector<RuleBlock> rule_blocks, std::string description)
    : name_(std::move(name)),
      description_(std::move(description)),
      inputs_(std::move(inputs)),
      outputs_(std::move(outputs)),
      blocks_(std::move(rule_blocks)) {
  compile();
  own_ = make_workspace();
}

void Engine::compile() {
  if (auto p = label_problem(name_); !p.empty()) throw InputError("engine: " + p);
  if (description_.find('\n') != std::string::npos) fail(name_, "description must be one line");
  if (inputs_.empty()) fail(name_, "has no input variables");
  if (outputs_.empty()) fail(name_, "has no output variables");

  std::vector<std::string> names;
  const auto check_name = [&](const std::string& what, const std::string& n) {
    if (auto p = name_problem(n); !p.empty()) fail(name_, fmt::format("{}: {}", what, p));
    if (std::find(names.begin(), names.end(), n) != names.end()) {
      fail(name_, fmt::format("{} '{}': duplicate variable name", what, n));
    }
    names.push_back(n);
  };

  for (const InputVariable& v : inputs_) {
    check_name("input variable", v.name);
    check_range(name_, "input variable", v.name, v.minimum, v.maximum);
    check_terms(name_, "input variable", v.name, v.terms, v.minimum, v.maximum);
    for (const Term& t : v.terms) {
      if (std::holds_alternative<Constant>(t.shape)) {
        fail(name_, fmt::format("input variable '{}', term '{}': Constant terms are for outputs", v.name, t.name));
      }
    }
    c_inputs_.push_back({static_cast<std::uint32_t>(input_shapes_.size()),
                         static_cast<std::uint32_t>(input_shapes_.size() + v.terms.size()), v.minimum, v.maximum,
                         v.lock_range});
    for (const Term& t : v.terms) input_shapes_.push_back(t.shape);
  }

  for (const OutputVariable& v : outputs_) {
    check_name("output variable", v.name);
    check_range(name_, "output variable", v.name, v.minimum, v.maximum);
    check_terms(name_, "output variable", v.name, v.terms, v.minimum, v.maximum);
    const bool constant_terms = std::all_of(v.terms.begin(), v.terms.end(),
                                            [](const Term& t) { return std::holds_alternative<Constant>(t.shape); });
    const bool any_constant = std::any_of(v.terms.begin(), v.terms.end(),
                                          [](const Term& t) { return std::holds_alternative<Constant>(t.shape); });
    if (v.defuzzifier == Defuzzifier::centroid) {
      if (any_constant) {
        fail(name_, fmt::format("output variable '{}': Constant terms need the WeightedAverage "
                                "defuzzifier",
                                v.name));
      }
      if (v.aggregation == SNorm::none) {
        fail(name_, fmt::format("output variable '{}': Centroid needs an aggregation operator", v.name));
      }
      if (v.resolution < 1 || v.resolution > max_resolution) {
        fail(name_, fmt::format("output variable '{}': resolution {} is not in [1, {}]", v.name, v.resolution,
                                max_resolution));
      }
    } else if (!constant_terms) {
      fail(name_, fmt::format("output variable '{}': WeightedAverage needs Constant terms", v.name));
    }
  }

  // Rules.
  std::vector<std::size_t> conclusions_per_output(outputs_.size(), 0);
  std::vector<int> implication_of(outputs_.size(), -1);  // -1 unset, -2 mixed
  std::vector<std::uint32_t> output_term_begin;
  {
    std::uint32_t begin = 0;
    for (const OutputVariable& v : outputs_) {
      output_term_begin.push_back(begin);
      begin += static_cast<std::uint32_t>(v.terms.size());
    }
  }
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const RuleBlock& block = blocks_[b];
    if (auto p = label_problem(block.name); !p.empty()) fail(name_, "rule block: " + p);
    for (std::size_t r = 0; r < block.rules.size(); ++r) {
      const Rule& rule = block.rules[r];
      const std::string where = fmt::format("rule block '{}', rule {}", block.name, r + 1);
      const std::size_t depth = antecedent_depth(rule.antecedent);
      if (depth == 0) fail(name_, where + ": malformed antecedent");
      stack_depth_ = std::max(stack_depth_, depth);
      if (rule.consequent.empty()) fail(name_, where + ": empty consequent");
      if (!(rule.weight >= 0.0 && rule.weight <= 1.0)) {
        fail(name_, fmt::format("{}: weight {} is not in [0, 1]", where, rule.weight));
      }
      CompiledRule c{};
      c.op_begin = static_cast<std::uint32_t>(ops_.size());
      c.weight = rule.weight;
      c.conjunction = block.conjunction;
      c.disjunction = block.disjunction;
      c.implication = block.implication;
      // A left-associative conjunction chain is, in postfix, p (p and)*.
      bool chain = rule.antecedent.size() % 2 == 1;
      for (std::size_t k = 0; chain && k < rule.antecedent.size(); ++k) {
        const bool want_proposition = k == 0 || k % 2 == 1;
        const Token::Kind kind = rule.antecedent[k].kind;
        chain = want_proposition ? kind == Token::Kind::proposition : kind == Token::Kind::conjunction;
      }
      for (std::size_t k = 0; k < rule.antecedent.size(); ++k) {
        const Token& token = rule.antecedent[k];
        switch (token.kind) {
          case Token::Kind::proposition: {
            const Proposition& p = token.proposition;
            if (p.input >= inputs_.size() || p.term >= inputs_[p.input].terms.size()) {
              fail(name_, where + ": proposition names a missing input or term");
            }
            ops_.push_back((c_inputs_[p.input].term_begin + static_cast<std::uint32_t>(p.term)) |
                           (p.negated ? negated_bit : 0u));
            break;
          }
          case Token::Kind::conjunction:
            if (block.conjunction == TNorm::none) fail(name_, where + ": uses 'and' but the block has no conjunction");
            ops_.push_back(op_and);
            break;
          case Token::Kind::disjunction:
            if (block.disjunction == SNorm::none) fail(name_, where + ": uses 'or' but the block has no disjunction");
            ops_.push_back(op_or);
            break;
        }
      }
      c.op_end = static_cast<std::uint32_t>(ops_.size());
      c.min_chain = chain && block.conjunction == TNorm::minimum;
      c.conclusion_begin = static_cast<std::uint32_t>(conclusions_.size());
      for (const Conclusion& k : rule.consequent) {
        if (k.output >= outputs_.size() || k.term >= outputs_[k.output].terms.size()) {
          fail(name_, where + ": conclusion names a missing output or term");
        }
        const OutputVariable& v = outputs_[k.output];
        if (v.defuzzifier == Defuzzifier::centroid) {
          if (block.implication == TNorm::none) {
            fail(name_, where + ": concludes into a Centroid output but the block has no implication");
          }
          int& imp = implication_of[k.output];
          const int this_imp = static_cast<int>(block.implication);
          imp = imp == -1 ? this_imp : (imp == this_imp ? imp : -2);
        }
        ++conclusions_per_output[k.output];
        conclusions_.push_back(
            {static_cast<std::uint32_t>(k.output), output_term_begin[k.output] + static_cast<std::uint32_t>(k.term)});
      }
      c.conclusion_end = static_cast<std::uint32_t>(conclusions_.size());
      rules_.push_back(c);
    }
  }
  rule_words_ = (rules_.size() + 63) / 64;
  term_rules_.assign(input_shapes_.size() * rule_words_, 0);
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    if (!rules_[r].min_chain) continue;
    for (std::uint32_t k = rules_[r].op_begin; k < rules_[r].op_end; ++k) {
      const std::uint32_t op = ops_[k];
      if (op == op_and || (op & negated_bit)) continue;
      term_rules_[op * rule_words_ + r / 64] |= std::uint64_t{1} << (r % 64);
    }
  }

  // Outputs: term folding and centroid tables.
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const OutputVariable& v = outputs_[o];
    CompiledOutput c{};
    c.term_begin = output_term_begin[o];
    c.term_end = c.term_begin + static_cast<std::uint32_t>(v.terms.size());
    c.entry_begin = static_cast<std::uint32_t>(entry_capacity_);
    c.fold_terms = v.aggregation == SNorm::maximum && implication_of[o] >= 0;
    c.implication = c.fold_terms ? static_cast<TNorm>(implication_of[o]) : TNorm::minimum;
    if (!c.fold_terms) entry_capacity_ += conclusions_per_output[o];
    for (const Term& t : v.terms) output_shapes_.push_back(t.shape);
    if (v.defuzzifier == Defuzzifier::centroid) {
      const std::size_t res = static_cast<std::size_t>(v.resolution);
      max_resolution_ = std::max(max_resolution_, res);
      c.grid_begin = grid_x_.size();
      const double dx = (v.maximum - v.minimum) / v.resolution;
      for (int i = 0; i < v.resolution; ++i) grid_x_.push_back(v.minimum + (i + 0.5) * dx);
      c.tabulated = res * v.terms.size() <= max_tabulated;
    }
    c_outputs_.push_back(c);
  }
  grid_mu_begin_.assign(output_shapes_.size(), 0);
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const CompiledOutput& c = c_outputs_[o];
    if (!c.tabulated) continue;
    const std::size_t res = static_cast<std::size_t>(outputs_[o].resolution);
    for (std::uint32_t t = c.term_begin; t < c.term_end; ++t) {
      grid_mu_begin_[t] = grid_mu_.size();
      for (std::size_t i = 0; i < res; ++i) {
        grid_mu_.push_back(membership(output_shapes_[t], grid_x_[c.grid_begin + i]));
      }
    }
  }
}

Workspace Engine::make_workspace() const {
  Workspace ws;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ws.input_value_.assign(inputs_.size(), 0.0);
  ws.mu_.assign(input_shapes_.size(), 0.0);
  ws.stack_.assign(std::max<std::size_t>(stack_depth_, 1), 0.0);
  ws.degree_.assign(output_shapes_.size(), -1.0);
  ws.entries_.assign(entry_capacity_, {});
  ws.fired_.assign(outputs_.size(), 0);
  ws.ruled_out_.assign(rule_words_, 0);
  ws.sum_.assign(outputs_.size(), 0.0);
  ws.weights_.assign(outputs_.size(), 0.0);
  ws.y_.assign(max_resolution_, 0.0);
  ws.last_.assign(outputs_.size(), nan);
  ws.previous_.assign(outputs_.size(), nan);
  ws.out_.assign(outputs_.size(), nan);
  return ws;
}

std::span<const double> Engine::process(std::span<const double> inputs) {
  if (inputs.size() != inputs_.size()) {
    throw std::invalid_argument(fmt::format("engine '{}' has {} inputs, got {}", name_, inputs_.size(), inputs.size()));
  }
  process(inputs.data(), own_.out_.data(), own_);
  return own_.out_;
}

// The rule's activation, weight x antecedent degree; 0 once a Minimum
// conjunction can no longer fire.
double Engine::rule_activation(const CompiledRule& rule, Workspace& ws) const {
  const auto value = [&](std::uint32_t op) {
    const double mu = ws.mu_[op & ~negated_bit];
    return (op & negated_bit) ? 1.0 - mu : mu;
  };
  const std::uint32_t* op = ops_.data() + rule.op_begin;
  const std::uint32_t* const end = ops_.data() + rule.op_end;
  if (rule.min_chain) {
    double m = value(*op++);
    for (; op != end; ++op) {
      if (*op == op_and) continue;
      m = fl_min(m, value(*op));
      // The minimum only falls, so once weight * m cannot fire it never will.
      if (m == m && !fires(rule.weight * m)) return 0.0;
    }
    return rule.weight * m;
  }
  std::size_t top = 0;
  for (; op != end; ++op) {
    if (*op == op_and) {
      --top;
      ws.stack_[top - 1] = compute(rule.conjunction, ws.stack_[top - 1], ws.stack_[top]);
    } else if (*op == op_or) {
      --top;
      ws.stack_[top - 1] = compute(rule.disjunction, ws.stack_[top - 1], ws.stack_[top]);
    } else {
      ws.stack_[top++] = value(*op);
    }
  }
  return rule.weight * ws.stack_[0];
}

void Engine::process(const double* inputs, double* outputs, Workspace& ws) const {
  if (ws.mu_.size() != input_shapes_.size() || ws.degree_.size() != output_shapes_.size() ||
      ws.entries_.size() != entry_capacity_ || ws.y_.size() < max_resolution_ || ws.stack_.size() < stack_depth_ ||
      ws.last_.size() != outputs_.size() || ws.ruled_out_.size() != rule_words_) {
    throw std::invalid_argument(fmt::format("engine '{}': workspace was made by another engine", name_));
  }
  // Fuzzify: every input term once; a term of membership 0 rules out its rules.
  std::fill(ws.ruled_out_.begin(), ws.ruled_out_.end(), 0);
  for (std::size_t i = 0; i < c_inputs_.size(); ++i) {
    const CompiledInput& in = c_inputs_[i];
    const double x = in.lock_range ? bound(inputs[i], in.minimum, in.maximum) : inputs[i];
    for (std::uint32_t t = in.term_begin; t < in.term_end; ++t) {
      ws.mu_[t] = membership(input_shapes_[t], x);
      if (ws.mu_[t] != 0.0) continue;
      const std::uint64_t* bits = term_rules_.data() + t * rule_words_;
      for (std::size_t w = 0; w < rule_words_; ++w) ws.ruled_out_[w] |= bits[w];
    }
  }
  std::fill(ws.degree_.begin(), ws.degree_.end(), -1.0);
  std::fill(ws.fired_.begin(), ws.fired_.end(), 0u);
  std::fill(ws.sum_.begin(), ws.sum_.end(), 0.0);
  std::fill(ws.weights_.begin(), ws.weights_.end(), 0.0);

  for (std::size_t w = 0; w < rule_words_; ++w) {
    for (std::uint64_t live = ~ws.ruled_out_[w]; live != 0; live &= live - 1) {
      const std::size_t r = w * 64 + static_cast<std::size_t>(std::countr_zero(live));
      if (r >= rules_.size()) break;
      const CompiledRule& rule = rules_[r];
      const double activation = rule_activation(rule, ws);
      if (!fires(activation)) continue;

      for (std::uint32_t k = rule.conclusion_begin; k < rule.conclusion_end; ++k) {
        const CompiledConclusion& c = conclusions_[k];
        const CompiledOutput& out = c_outputs_[c.output];
        if (outputs_[c.output].defuzzifier == Defuzzifier::weighted_average) {
          // fuzzylite: z = term->tsukamoto(w) = the Constant's value.
          const double z = std::get<Constant>(output_shapes_[c.term]).value;
          ws.sum_[c.output] += activation * z;
          ws.weights_[c.output] += activation;
        } else if (out.fold_terms) {
          double& d = ws.degree_[c.term];
          d = std::max(d, activation);
        } else {
          ws.entries_[out.entry_begin + ws.fired_[c.output]] = {c.term, rule.implication, activation};
        }
        ++ws.fired_[c.output];
      }
    }
  }

  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const OutputVariable& v = outputs_[o];
    if (std::isfinite(ws.last_[o])) ws.previous_[o] = ws.last_[o];
    double result;
    if (ws.fired_[o] == 0) {
      result = v.lock_previous && !std::isnan(ws.previous_[o]) ? ws.previous_[o] : v.default_value;
    } else {
      result = defuzzify(o, ws);
    }
    if (v.lock_range) result = bound(result, v.minimum, v.maximum);
    ws.last_[o] = result;
    outputs[o] = result;
  }
}

double Engine::defuzzify(std::size_t o, Workspace& ws) const {
  if (outputs_[o].defuzzifier == Defuzzifier::weighted_average) return ws.sum_[o] / ws.weights_[o];
  return centroid(o, ws);
}

double Engine::centroid(std::size_t o, Workspace& ws) const {
  const OutputVariable& v = outputs_[o];
  const CompiledOutput& c = c_outputs_[o];
  const std::size_t res = static_cast<std::size_t>(v.resolution);
  const double* x = grid_x_.data() + c.grid_begin;
  double* y = ws.y_.data();

  if (c.fold_terms) {
    std::fill(y, y + res, 0.0);
    for (std::uint32_t t = c.term_begin; t < c.term_end; ++t) {
      const double d = ws.degree_[t];
      if (d < 0.0) continue;
      if (c.tabulated) {
        const double* mu = grid_mu_.data() + grid_mu_begin_[t];
        switch (c.implication) {
          case TNorm::minimum:
            for (std::size_t i = 0; i < res; ++i) y[i] = fl_max(y[i], fl_min(mu[i], d));
            break;
          case TNorm::algebraic_product:
            for (std::size_t i = 0; i < res; ++i) y[i] = fl_max(y[i], mu[i] * d);
            break;
          default:
            for (std::size_t i = 0; i < res; ++i) y[i] = fl_max(y[i], compute(c.implication, mu[i], d));
        }
      } else {
        const Shape& shape = output_shapes_[t];
        for (std::size_t i = 0; i < res; ++i) {
          y[i] = fl_max(y[i], compute(c.implication, membership(shape, x[i]), d));
        }
      }
    }
  } else {
    // General aggregation: fold the activated terms in firing order, as
    // fuzzylite's Aggregated::membership does (sums are order-sensitive).
    const Workspace::Entry* e = ws.entries_.data() + c.entry_begin;
    const std::size_t n = ws.fired_[o];
    for (std::size_t i = 0; i < res; ++i) {
      double mu = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const double m =
            c.tabulated ? grid_mu_[grid_mu_begin_[e[k].term] + i] : membership(output_shapes_[e[k].term], x[i]);
        mu = compute(v.aggregation, mu, compute(e[k].implication, m, e[k].degree));
      }
      y[i] = mu;
    }
  }

  // Same summation order as fuzzylite's Centroid::defuzzify.
  double xcentroid = 0.0, area = 0.0;
  for (std::size_t i = 0; i < res; ++i) {
    xcentroid += y[i] * x[i];
    area += y[i];
  }
  return xcentroid / area;
}

}  // namespace swerve::fuzzy
