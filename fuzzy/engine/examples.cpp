#include "fuzzy/engine/examples.hpp"

namespace swerve::fuzzy {
namespace {

std::vector<InputVariable> example_inputs() {
  InputVariable a{"a", 0.0, 1.0, {}, false};
  a.terms = {{"low", Trapezoid{-infinity, -infinity, 0.2, 0.5}},
             {"mid", Triangle{0.2, 0.5, 0.8}},
             {"high", Trapezoid{0.5, 0.8, infinity, infinity}}};
  InputVariable b{"b", -1.0, 1.0, {}, false};
  b.terms = {{"neg", Gaussian{-1.0, 0.4}}, {"zero", Gaussian{0.0, 0.3}}, {"pos", Triangle{0.0, 1.0, 2.0}}};
  InputVariable c{"c", 0.0, 10.0, {}, false};
  c.terms = {{"small", Triangle{-5.0, 0.0, 5.0}}, {"big", Trapezoid{2.0, 6.0, 10.0, 14.0}}};
  return {a, b, c};
}

}  // namespace

Engine example_portable_engine() {
  OutputVariable y;
  y.name = "y";
  y.minimum = 0.0;
  y.maximum = 1.0;
  y.terms = {{"lo", Triangle{0.0, 0.0, 0.5}}, {"md", Triangle{0.25, 0.5, 0.75}}, {"hi", Triangle{0.5, 1.0, 1.0}}};
  y.default_value = 0.5;
  OutputVariable z;
  z.name = "z";
  z.minimum = -2.0;
  z.maximum = 2.0;
  z.terms = {{"n", Trapezoid{-2.0, -2.0, -1.0, 0.0}}, {"p", Trapezoid{0.0, 1.0, 2.0, 2.0}}, {"zz", Gaussian{0.0, 0.5}}};
  z.default_value = 0.0;

  const std::size_t a = 0, b = 1, c = 2;
  const std::size_t ylo = 0, ymd = 1, yhi = 2, zn = 0, zp = 1, zz = 2;
  RuleBlock block;
  block.name = "portable";
  block.rules = {
      conjunction_rule({{a, 0}, {b, 0}}, {{0, ylo}, {1, zn}}),
      conjunction_rule({{a, 1}, {b, 1, true}}, {{0, ymd}}),
      disjunction_rule({{a, 2}, {c, 1}}, {{0, yhi}, {1, zp}}, 0.8),
      conjunction_rule({{b, 1}, {c, 0}}, {{1, zz}}),
      conjunction_rule({{a, 2, true}, {b, 2}, {c, 0, true}}, {{0, yhi}}, 0.5),
      disjunction_rule({{c, 0}, {b, 0}}, {{1, zn}}, 0.3),
  };
  return Engine("portable", example_inputs(), {y, z}, {block}, "reference engine for the fuzzylite cross-check");
}

Engine example_full_engine() {
  std::vector<InputVariable> inputs = example_inputs();
  inputs[0].lock_range = true;
  InputVariable d{"d", 0.0, 5.0, {}, false};
  d.terms = {{"near", Gaussian{0.0, 1.5}}, {"far", Gaussian{5.0, 1.5, 0.8}}};
  inputs.push_back(d);

  OutputVariable y;
  y.name = "y";
  y.terms = {{"lo", Triangle{0.0, 0.0, 0.5}}, {"md", Triangle{0.25, 0.5, 0.75}}, {"hi", Trapezoid{0.5, 0.9, 1.0, 1.0}}};
  y.aggregation = SNorm::bounded_sum;
  y.resolution = 200;
  y.default_value = 0.25;
  y.lock_range = true;
  y.lock_previous = true;
  OutputVariable w;
  w.name = "w";
  w.minimum = 0.0;
  w.maximum = 10.0;
  w.terms = {{"c0", Constant{1.0}}, {"c1", Constant{5.0}}, {"c2", Constant{9.0}}};
  w.defuzzifier = Defuzzifier::weighted_average;
  w.default_value = 5.0;
  OutputVariable z;
  z.name = "z";
  z.minimum = -1.0;
  z.maximum = 1.0;
  z.terms = {{"n", Triangle{-1.0, -1.0, 0.0}}, {"p", Triangle{0.0, 1.0, 1.0}}};
  z.aggregation = SNorm::algebraic_sum;
  z.default_value = 0.0;
  OutputVariable v;
  v.name = "v";
  v.minimum = 0.0;
  v.maximum = 1.0;
  v.terms = {{"off", Triangle{0.0, 0.0, 1.0}}, {"on", Gaussian{1.0, 0.3}}};
  v.default_value = 0.0;  // max aggregation with product implication

  using K = Token::Kind;
  const auto P = [](std::size_t input, std::size_t term, bool negated = false) {
    return Token{K::proposition, {input, term, negated}};
  };
  const Token AND{K::conjunction, {}}, OR{K::disjunction, {}};

  RuleBlock b1;
  b1.name = "products";
  b1.conjunction = TNorm::algebraic_product;
  b1.disjunction = SNorm::algebraic_sum;
  b1.implication = TNorm::algebraic_product;
  b1.rules = {
      // (a is low or b is neg) and c is not small
      Rule{{P(0, 0), P(1, 0), OR, P(2, 0, true), AND}, {{0, 0}, {2, 0}}, 1.0},
      // a is mid and (b is zero or c is big)
      Rule{{P(0, 1), P(1, 1), P(2, 1), OR, AND}, {{0, 1}, {1, 1}, {3, 1}}, 1.0},
      // a is high and b is pos or d is far
      Rule{{P(0, 2), P(1, 2), AND, P(3, 1), OR}, {{0, 2}, {1, 2}, {2, 1}}, 0.7},
      conjunction_rule({{3, 0}, {0, 0, true}, {1, 2, true}}, {{1, 0}, {3, 0}}, 0.9),
  };
  RuleBlock b2;
  b2.name = "bounded";
  b2.conjunction = TNorm::minimum;
  b2.disjunction = SNorm::bounded_sum;
  b2.implication = TNorm::bounded_difference;
  b2.rules = {
      disjunction_rule({{2, 0}, {3, 1}}, {{0, 1}, {1, 2}}, 0.6),
      conjunction_rule({{0, 1}, {3, 0}}, {{0, 0}, {1, 0}, {2, 0}}),
  };
  return Engine("full", std::move(inputs), {y, w, z, v}, {b1, b2});
}

Engine example_all_terms_engine() {
  const std::vector<Term> terms = {
      {"a", Sigmoid{0.5, -20.0}},
      {"b", ZShape{0.0, 1.0}},
      {"c", Ramp{1.0, 0.0}},
      {"d", Triangle{0.5, 1.0, 1.5}},
      {"e", Trapezoid{1.0, 1.25, 1.75, 2.0}},
      {"f", Concave{0.85, 0.25}},
      {"g", Rectangle{1.75, 2.25}},
      {"h", Discrete{{{2.0, 0.0}, {2.25, 1.0}, {2.5, 0.5}, {2.75, 1.0}, {3.0, 0.0}}}},
      {"i", Gaussian{3.0, 0.2}},
      {"j", Cosine{3.25, 0.65}},
      {"k", GaussianProduct{3.5, 0.1, 3.3, 0.3}},
      {"l", Spike{3.64, 1.04}},
      {"m", Bell{4.0, 0.25, 3.0}},
      {"n", PiShape{4.0, 4.5, 4.5, 5.0}},
      {"o", Concave{5.65, 6.25}},
      {"p", SigmoidDifference{4.75, 10.0, 30.0, 5.25}},
      {"q", SigmoidProduct{5.25, 20.0, -10.0, 5.75}},
      {"r", Ramp{5.5, 6.5}},
      {"s", SShape{5.5, 6.5}},
      {"t", Sigmoid{6.0, 20.0}},
      {"u", Binary{6.2, 7.0, 0.7}},
  };
  InputVariable x{"x", 0.0, 6.5, terms, false};
  OutputVariable y;
  y.name = "y";
  y.minimum = 0.0;
  y.maximum = 6.5;
  y.terms = terms;
  RuleBlock block;
  block.name = "all_terms";
  for (std::size_t k = 0; k < terms.size(); ++k) block.rules.push_back(conjunction_rule({{0, k}}, {{0, k}}));
  return Engine("all_terms", {x}, {y}, {block}, "every term class, after fuzzylite's AllTerms example");
}

}  // namespace swerve::fuzzy
