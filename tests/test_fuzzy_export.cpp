// FIS and FCL: what they write, and what they refuse to write.
#include <catch2/catch.hpp>

#include "fuzzy/engine/examples.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;

namespace {

std::string error_of(std::string (*write)(const fz::Engine&), const fz::Engine& e) {
  try {
    write(e);
  } catch (const swerve::InputError& ex) {
    return ex.what();
  }
  return "written";
}

fz::Engine with(const fz::Engine& base, auto edit) {
  auto inputs = base.inputs();
  auto outputs = base.outputs();
  auto blocks = base.rule_blocks();
  edit(inputs, outputs, blocks);
  return fz::Engine(base.name(), inputs, outputs, blocks);
}

}  // namespace

TEST_CASE("FIS encodes rules as term indices, negation as a minus sign", "[fuzzy]") {
  const std::string fis = fz::to_fis(fz::example_portable_engine());
  CHECK_THAT(fis, Catch::Contains("NumRules=6\n"));
  CHECK_THAT(fis, Catch::Contains("MF2='zero':'gaussmf',[0.3 0]\n"));  // [sigma mean]
  CHECK_THAT(fis, Catch::Contains("\n2 -2 0, 2 0 (1) : 1\n"));         // a is mid and b is not zero
  CHECK_THAT(fis, Catch::Contains("\n3 0 2, 3 2 (0.8) : 2\n"));        // a is high or c is big
  CHECK_THAT(fis, Catch::Contains("\n-3 3 -1, 3 0 (0.5) : 1\n"));
}

TEST_CASE("FIS is MATLAB's: finite vertices, no fuzzylite keys", "[fuzzy]") {
  const std::string fis = fz::to_fis(fz::example_portable_engine());
  // Input a's range is [0, 1]: a shoulder ends 1000 ranges beyond it.
  CHECK_THAT(fis, Catch::Contains("MF1='low':'trapmf',[-1001 -1000 0.2 0.5]\n"));
  CHECK_THAT(fis, Catch::Contains("MF3='high':'trapmf',[0.5 0.8 1001 1002]\n"));
  // Output y's lo has a vertical edge at its range's start: moved one range out.
  CHECK_THAT(fis, Catch::Contains("MF1='lo':'trimf',[-1 0 0.5]\n"));
  CHECK_THAT(fis, Catch::Contains("MF1='n':'trapmf',[-6 -2 -1 0]\n"));
  CHECK_THAT(fis, !Catch::Contains("inf"));
  CHECK_THAT(fis, !Catch::Contains("Default="));
  CHECK_THAT(fis, !Catch::Contains("LockPrevious="));
  CHECK_THAT(fis, !Catch::Contains("LockRange="));
}

TEST_CASE("FIS refuses what it cannot express", "[fuzzy]") {
  const fz::Engine full = fz::example_full_engine();
  CHECK_THAT(error_of(fz::to_fis, full), Catch::Contains("exactly one rule block"));
  const fz::Engine portable = fz::example_portable_engine();
  CHECK_THAT(error_of(fz::to_fis, with(portable, [](auto&, auto& outputs, auto&) { outputs[1].resolution = 200; })),
             Catch::Contains("resolution 200; FIS is read at 100"));
  CHECK_THAT(error_of(fz::to_fis, with(portable, [](auto& inputs, auto&, auto&) { inputs[0].lock_range = true; })),
             Catch::Contains("input 'a' has lock-range"));
  CHECK_THAT(error_of(fz::to_fis, with(portable, [](auto&, auto& outputs,
                                                    auto&) { outputs[1].aggregation = fz::SNorm::bounded_sum; })),
             Catch::Contains("share one aggregation"));
  CHECK_THAT(error_of(fz::to_fis, with(portable,
                                       [](auto&, auto&, auto& blocks) {
                                         using K = fz::Token::Kind;
                                         blocks[0].rules.push_back(fz::Rule{{{K::proposition, {0, 0}},
                                                                             {K::proposition, {1, 0}},
                                                                             {K::conjunction, {}},
                                                                             {K::proposition, {2, 0}},
                                                                             {K::disjunction, {}}},
                                                                            {{0, 0}},
                                                                            1.0});
                                       })),
             Catch::Contains("rule 7 mixes 'and' with 'or'"));
  CHECK_THAT(error_of(fz::to_fis, with(portable,
                                       [](auto&, auto&, auto& blocks) {
                                         blocks[0].rules.push_back(fz::conjunction_rule({{0, 0}, {0, 1}}, {{0, 0}}));
                                       })),
             Catch::Contains("rule 7 names input 'a' twice"));
  CHECK_THAT(error_of(fz::to_fis, with(portable,
                                       [](auto& inputs, auto&, auto&) {
                                         inputs[1].terms[0].shape = fz::Gaussian{-1.0, 0.4, 0.9};
                                       })),
             Catch::Contains("input 'b', term 'neg': height 0.9"));
  CHECK_THAT(error_of(fz::to_fis, with(portable,
                                       [](auto& inputs, auto&, auto&) {
                                         inputs[2].terms[0].shape = fz::Triangle{0.0, 0.0, 5.0};
                                       })),
             Catch::Contains("input 'c', term 'small': a vertical edge"));
  CHECK_THAT(error_of(fz::to_fis, with(portable,
                                       [](auto& inputs, auto&, auto&) {
                                         inputs[2].terms[0].shape = fz::Cosine{0.0, 5.0};
                                       })),
             Catch::Contains("MATLAB has no membership function for fuzzylite's Cosine"));
  CHECK_THAT(error_of(fz::to_fis, with(portable, [](auto&, auto& outputs, auto&) { outputs[0].lock_previous = true; })),
             Catch::Contains("output 'y' has lock-previous"));
  CHECK_THAT(
      error_of(fz::to_fis, with(portable, [](auto&, auto&,
                                             auto& blocks) { blocks[0].conjunction = fz::TNorm::nilpotent_minimum; })),
      Catch::Contains("conjunction NilpotentMinimum has no FIS name"));
}

TEST_CASE("FCL uses fuzzylite's term syntax and locks", "[fuzzy]") {
  const std::string fcl = fz::to_fcl(fz::example_portable_engine());
  CHECK_THAT(fcl, Catch::Contains("  TERM low := Trapezoid -inf -inf 0.2 0.5;\n"));
  CHECK_THAT(fcl, Catch::Contains("  RANGE := (-1 .. 1);\n"));
  CHECK_THAT(fcl, Catch::Contains("  RULE 3 : if a is high or c is big then y is hi and z is p with 0.8;\n"));
  CHECK_THAT(fcl, Catch::Contains("  DEFAULT := 0.5;\n"));
  const fz::Engine locked = with(fz::example_portable_engine(), [](auto&, auto& outputs, auto&) {
    outputs[0].lock_previous = true;
    outputs[0].lock_range = true;
  });
  CHECK_THAT(fz::to_fcl(locked), Catch::Contains("  LOCK : PREVIOUS | RANGE;\n  DEFAULT := 0.5;\n"));
  CHECK_THAT(error_of(fz::to_fcl, fz::example_full_engine()), Catch::Contains("FCL cannot express"));
}
