#pragma once
// Rules refer to variables and terms by index, so evaluating one is a few
// array look-ups. The antecedent is kept in postfix order (the order
// fuzzylite's shunting-yard parser produces: `and` binds tighter than `or`,
// both left-associative), which fixes the evaluation order and therefore the
// rounding of non-idempotent operators such as the product.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine/norms.hpp"
#include "fuzzy/engine/variable.hpp"

namespace swerve::fuzzy {

// `input is [not] term`
struct Proposition {
  std::size_t input = 0;
  std::size_t term = 0;
  bool negated = false;
};

struct Token {
  enum class Kind { proposition, conjunction, disjunction };
  Kind kind = Kind::proposition;
  Proposition proposition{};  // only for Kind::proposition
};

// `output is term`
struct Conclusion {
  std::size_t output = 0;
  std::size_t term = 0;
};

struct Rule {
  std::vector<Token> antecedent;  // postfix
  std::vector<Conclusion> consequent;
  double weight = 1.0;  // activation = weight * antecedent degree
};

// A rule block shares its operators among its rules (fuzzylite's RuleBlock).
struct RuleBlock {
  std::string name = "rules";
  TNorm conjunction = TNorm::minimum;
  SNorm disjunction = SNorm::maximum;
  TNorm implication = TNorm::minimum;
  std::vector<Rule> rules;
};

// `p1 and p2 and ...` (left-associative) / `p1 or p2 or ...`.
Rule conjunction_rule(const std::vector<Proposition>& propositions, std::vector<Conclusion> consequent,
                      double weight = 1.0);
Rule disjunction_rule(const std::vector<Proposition>& propositions, std::vector<Conclusion> consequent,
                      double weight = 1.0);

// fuzzylite's rule syntax: `if a is x and (b is not y or c is z) then o is t
// and p is u with 0.5`. Throws InputError with a message naming the problem
// (callers add file and line).
Rule parse_rule(std::string_view text, const std::vector<InputVariable>& inputs,
                const std::vector<OutputVariable>& outputs);

// Inverse of parse_rule, with the fewest parentheses that keep the tree.
std::string rule_text(const Rule& rule, const std::vector<InputVariable>& inputs,
                      const std::vector<OutputVariable>& outputs);

// Walks a postfix antecedent; returns the stack depth it needs, or 0 if it is
// malformed (empty, an operator short of operands, or leftovers).
std::size_t antecedent_depth(const std::vector<Token>& antecedent);

}  // namespace swerve::fuzzy
