// Rule text: fuzzylite's grammar in, the same tree out.
#include <catch2/catch.hpp>

#include "fuzzy/engine/examples.hpp"
#include "fuzzy/engine/rule.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;

TEST_CASE("rule text round-trips, keeping and-over-or precedence and parentheses", "[fuzzy]") {
  const fz::Engine e = fz::example_full_engine();
  for (const std::string text : {
           "if a is low then y is lo",
           "if a is low and b is not neg or c is big then y is lo and w is c1 with 0.25",
           "if a is low and (b is not neg or c is big) then y is lo",
           "if (a is low or b is neg) and (c is small or d is far) then z is p",
           "if a is low or (b is neg or c is big) then z is p",
           "if a is low and b is neg and c is big and d is near then v is on with 1e-05",
       }) {
    const fz::Rule rule = fz::parse_rule(text, e.inputs(), e.outputs());
    CHECK(fz::rule_text(rule, e.inputs(), e.outputs()) == text);
  }
  // Redundant parentheses are dropped, not kept: the tree is what matters.
  const fz::Rule r = fz::parse_rule("if (a is low and b is neg) or c is big then y is lo", e.inputs(), e.outputs());
  CHECK(fz::rule_text(r, e.inputs(), e.outputs()) == "if a is low and b is neg or c is big then y is lo");
  CHECK(r.antecedent.size() == 5);
  CHECK(r.antecedent.back().kind == fz::Token::Kind::disjunction);
}

TEST_CASE("malformed rules are rejected with the reason", "[fuzzy]") {
  const fz::Engine e = fz::example_full_engine();
  const auto why = [&](const std::string& text) {
    try {
      fz::parse_rule(text, e.inputs(), e.outputs());
    } catch (const swerve::InputError& ex) {
      return std::string(ex.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(why("if speed is low then y is lo"), Catch::Contains("missing input variable 'speed'"));
  CHECK_THAT(why("if a is tiny then y is lo"), Catch::Contains("missing term 'tiny' of input variable 'a'"));
  CHECK_THAT(why("if a is low then q is lo"), Catch::Contains("missing output variable 'q'"));
  CHECK_THAT(why("if a is low then y is huge"), Catch::Contains("missing term 'huge' of output variable 'y'"));
  CHECK_THAT(why("if y is lo then y is lo"), Catch::Contains("names output variable 'y'"));
  CHECK_THAT(why("if a is very low then y is lo"), Catch::Contains("hedge 'very'"));
  CHECK_THAT(why("if (a is low then y is lo"), Catch::Contains("unbalanced '('"));
  CHECK_THAT(why("if a is low and then y is lo"), Catch::Contains("ends with an operator"));
  CHECK_THAT(why("a is low then y is lo"), Catch::Contains("start with 'if'"));
  CHECK_THAT(why("if a is low y is lo"), Catch::Contains("no 'then'"));
  CHECK_THAT(why("if a is low then y is lo with heavy"), Catch::Contains("weight 'heavy' is not a number"));
}
