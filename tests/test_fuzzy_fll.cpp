// FLL: exact round trip, and malformed files rejected with file, line and problem.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "fuzzy/engine/examples.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/wang_mendel.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;

namespace {

const char* const good = R"(Engine: probe
description: a small engine
InputVariable: gap_m
  enabled: true
  range: 0 100
  lock-range: false
  term: near Trapezoid -inf -inf 10 40   # shoulder
  term: far Trapezoid 10 40 inf inf
OutputVariable: brake
  enabled: true
  range: 0 1
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: 0
  lock-previous: false
  term: soft Triangle 0 0 0.6
  term: hard Triangle 0.4 1 1
RuleBlock: main
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if gap_m is near then brake is hard
  rule: if gap_m is far then brake is soft with 0.5
)";

std::string error_of(const std::string& text) {
  try {
    fz::read_fll(text, "rules.fll");
  } catch (const swerve::InputError& e) {
    return e.what();
  }
  return "accepted";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("FLL round-trips an engine exactly", "[fuzzy]") {
  std::vector<fz::Engine> engines = {fz::example_portable_engine(), fz::example_full_engine(),
                                     fz::example_all_terms_engine(), fz::read_fll(good, "good.fll")};
  {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<double> x, y;
    for (int i = 0; i < 300; ++i) {
      const double p = U(rng) * 3.0, q = U(rng);
      x.insert(x.end(), {p, q});
      y.push_back(std::sin(p) * q);
    }
    engines.push_back(fz::wang_mendel({{"p", 0, 3, 7}, {"q", 0, 1, 4}}, {{"out", -1, 1, 5}}, x, y));
  }
  std::mt19937_64 rng(5);
  for (fz::Engine& e : engines) {
    const std::string text = fz::to_fll(e);
    fz::Engine back = fz::read_fll(text, "roundtrip.fll");
    CHECK(fz::to_fll(back) == text);
    for (int n = 0; n < 200; ++n) {
      std::vector<double> in;
      for (const auto& v : e.inputs()) {
        in.push_back(std::uniform_real_distribution<double>(v.minimum, v.maximum)(rng));
      }
      const auto a = e.process(in);
      const std::vector<double> first(a.begin(), a.end());
      const auto b = back.process(in);
      REQUIRE(std::equal(first.begin(), first.end(), b.begin(), b.end()));
    }
  }
}

TEST_CASE("FLL reader keeps what fuzzylite would read", "[fuzzy]") {
  const fz::Engine e = fz::read_fll(good, "good.fll");
  CHECK(e.name() == "probe");
  CHECK(e.description() == "a small engine");
  CHECK(e.outputs()[0].resolution == 200);
  CHECK(e.rule_blocks()[0].rules[1].weight == 0.5);
  CHECK(std::get<fz::Trapezoid>(e.inputs()[0].terms[0].shape).a == -fz::infinity);
}

TEST_CASE("FLL reader takes fuzzylite's own export and computes its numbers", "[fuzzy]") {
  // `fuzzylite -example m -o ex.fll -of fll`: 3 decimals, 'none' operators,
  // a hyphenated engine name and an unnamed rule block.
  const char* const example = R"(Engine: simple-dimmer
InputVariable: ambient
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: DARK Triangle 0.000 0.250 0.500
  term: MEDIUM Triangle 0.250 0.500 0.750
  term: BRIGHT Triangle 0.500 0.750 1.000
OutputVariable: power
  enabled: true
  range: 0.000 2.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: LOW Triangle 0.000 0.500 1.000
  term: MEDIUM Triangle 0.500 1.000 1.500
  term: HIGH Triangle 1.000 1.500 2.000
RuleBlock: 
  enabled: true
  conjunction: none
  disjunction: none
  implication: Minimum
  activation: General
  rule: if ambient is DARK then power is HIGH
  rule: if ambient is MEDIUM then power is MEDIUM
  rule: if ambient is BRIGHT then power is LOW)";
  fz::Engine e = fz::read_fll(example, "ex.fll");
  CHECK(e.name() == "simple-dimmer");
  // /usr/bin/fuzzylite -d on 0.3 and 0.7 (-decimals 15):
  CHECK(e.process(std::vector<double>{0.3})[0] == Approx(1.379310344827587).margin(1e-14));
  CHECK(e.process(std::vector<double>{0.7})[0] == Approx(0.620689655172412).margin(1e-14));
  CHECK(std::isnan(e.process(std::vector<double>{0.0})[0]));  // no rule fires: default nan
}

TEST_CASE("malformed FLL names file, line and problem", "[fuzzy]") {
  CHECK(error_of(replace(good, "  range: 0 100", "  rang: 0 100")) ==
        "rules.fll:5: unknown keyword 'rang' in InputVariable 'gap_m'");
  CHECK(error_of(replace(good, "term: hard Triangle 0.4 1 1", "term: hard Triangle 4 10 10")) ==
        "rules.fll:18: term 'hard' outside its range [0, 1] of variable 'brake'");
  CHECK(error_of(replace(good, "if gap_m is near then", "if gap is near then")) ==
        "rules.fll:25: rule names missing input variable 'gap'");
  CHECK(error_of(replace(good, "then brake is hard", "then brake is full")) ==
        "rules.fll:25: rule names missing term 'full' of output variable 'brake'");
  CHECK(error_of(replace(good, "term: far Trapezoid 10 40 inf inf", "term: far Trapezoid 10 4O inf inf")) ==
        "rules.fll:8: 'term': '4O' is not a number");
  CHECK_THAT(error_of(replace(good, "term: far Trapezoid", "term: far Function")),
             Catch::StartsWith("rules.fll:8: term: unsupported term class 'Function' (known: Triangle, Trapezoid, "
                               "Gaussian, Constant, Bell, "));
  CHECK(error_of(replace(good, "term: far Trapezoid 10 40 inf inf", "term: far Bell 40 0 2")) ==
        "rules.fll:8: term 'far': Bell width must not be 0");
  CHECK(error_of(replace(good, "term: far Trapezoid 10 40 inf inf", "term: far Discrete 10 0 5 1")) ==
        "rules.fll:8: term 'far': Discrete x values must be strictly increasing");
  CHECK(error_of(replace(good, "term: far Trapezoid 10 40 inf inf", "term: far Sigmoid 40 inf")) ==
        "rules.fll:8: term 'far': Sigmoid parameters must be finite");
  CHECK(error_of(replace(good, "term: far Trapezoid 10 40 inf inf", "term: far SShape 200 300")) ==
        "rules.fll:8: term 'far' outside its range [0, 100] of variable 'gap_m'");
  CHECK(error_of(replace(good, "activation: General", "activation: Highest 2")) ==
        "rules.fll:24: unsupported activation 'Highest 2' (only General)");
  CHECK(error_of(replace(good, "  lock-range: false\n  aggregation", "  lock-range false\n  aggregation")) ==
        "rules.fll:12: expected '<key>: <value>', found 'lock-range false'");
  CHECK(error_of(replace(good, "  defuzzifier: Centroid 200\n", "")) ==
        "rules.fll:9: output variable 'brake' has no 'defuzzifier'");
  CHECK(error_of(replace(good, "conjunction: Minimum", "conjunction: Mnimum")) ==
        "rules.fll:21: unsupported conjunction 'Mnimum'");
  CHECK(error_of(replace(good, "Engine: probe", "")) == "rules.fll:3: missing 'Engine: <name>' before the first block");
  CHECK_THAT(error_of(replace(good, "  aggregation: Maximum\n", "")),
             Catch::StartsWith("rules.fll: engine 'probe': output variable 'brake': Centroid needs an aggregation"));
}
