#include "fuzzy/engine/rule.hpp"

#include <fmt/core.h>

#include <cctype>

#include "fuzzy/engine/number_format.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

Rule chain_rule(const std::vector<Proposition>& propositions, Token::Kind op, std::vector<Conclusion> consequent,
                double weight) {
  Rule rule;
  for (std::size_t i = 0; i < propositions.size(); ++i) {
    rule.antecedent.push_back({Token::Kind::proposition, propositions[i]});
    if (i > 0) rule.antecedent.push_back({op, {}});
  }
  rule.consequent = std::move(consequent);
  rule.weight = weight;
  return rule;
}

// Splits on whitespace and makes '(' and ')' tokens of their own, as
// fuzzylite's Function::space() does before tokenising.
std::vector<std::string> tokenize(std::string_view text) {
  std::vector<std::string> tokens;
  std::string current;
  const auto flush = [&] {
    if (!current.empty()) tokens.push_back(std::move(current));
    current.clear();
  };
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      flush();
    } else if (c == '(' || c == ')') {
      flush();
      tokens.emplace_back(1, c);
    } else {
      current += c;
    }
  }
  flush();
  return tokens;
}

template <typename Variable>
std::size_t find_variable(const std::vector<Variable>& variables, std::string_view name) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (variables[i].name == name) return i;
  }
  return variables.size();
}

std::size_t find_term(const std::vector<Term>& terms, std::string_view name) {
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (terms[i].name == name) return i;
  }
  return terms.size();
}

bool is_hedge(std::string_view token) {
  return token == "very" || token == "somewhat" || token == "seldom" || token == "extremely" || token == "any";
}

[[noreturn]] void fail(const std::string& message) { throw InputError(message); }

int precedence(Token::Kind kind) {
  switch (kind) {
    case Token::Kind::disjunction: return 1;
    case Token::Kind::conjunction: return 2;
    case Token::Kind::proposition: break;
  }
  return 3;
}

std::vector<Token> parse_antecedent(const std::vector<std::string>& tokens, const std::vector<InputVariable>& inputs,
                                    const std::vector<OutputVariable>& outputs) {
  // Shunting-yard; `stack` holds pending operators and '(' (as kind proposition).
  std::vector<Token> postfix;
  struct Pending {
    bool is_paren;
    Token::Kind kind;
  };
  std::vector<Pending> stack;
  bool expect_operand = true;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& tok = tokens[i];
    if (expect_operand) {
      if (tok == "(") {
        stack.push_back({true, Token::Kind::proposition});
        continue;
      }
      const std::size_t input = find_variable(inputs, tok);
      if (input == inputs.size()) {
        if (find_variable(outputs, tok) != outputs.size()) {
          fail(fmt::format("rule antecedent names output variable '{}'; only inputs may appear there", tok));
        }
        fail(fmt::format("rule names missing input variable '{}'", tok));
      }
      if (i + 1 >= tokens.size() || tokens[i + 1] != "is") {
        fail(fmt::format("expected 'is' after '{}' in rule antecedent", tok));
      }
      i += 2;
      Proposition p{input, 0, false};
      if (i < tokens.size() && tokens[i] == "not") {
        p.negated = true;
        ++i;
      }
      if (i >= tokens.size()) fail(fmt::format("expected a term of '{}' in rule antecedent", tok));
      if (is_hedge(tokens[i])) fail(fmt::format("hedge '{}' is not supported (only 'not')", tokens[i]));
      p.term = find_term(inputs[input].terms, tokens[i]);
      if (p.term == inputs[input].terms.size()) {
        fail(fmt::format("rule names missing term '{}' of input variable '{}'", tokens[i], tok));
      }
      postfix.push_back({Token::Kind::proposition, p});
      expect_operand = false;
      continue;
    }
    if (tok == "and" || tok == "or") {
      const Token::Kind kind = tok == "and" ? Token::Kind::conjunction : Token::Kind::disjunction;
      while (!stack.empty() && !stack.back().is_paren && precedence(stack.back().kind) >= precedence(kind)) {
        postfix.push_back({stack.back().kind, {}});
        stack.pop_back();
      }
      stack.push_back({false, kind});
      expect_operand = true;
    } else if (tok == ")") {
      while (!stack.empty() && !stack.back().is_paren) {
        postfix.push_back({stack.back().kind, {}});
        stack.pop_back();
      }
      if (stack.empty()) fail("unbalanced ')' in rule antecedent");
      stack.pop_back();
    } else {
      fail(fmt::format("expected 'and', 'or', ')' or 'then' but found '{}' in rule antecedent", tok));
    }
  }
  if (expect_operand) fail("rule antecedent is empty or ends with an operator");
  while (!stack.empty()) {
    if (stack.back().is_paren) fail("unbalanced '(' in rule antecedent");
    postfix.push_back({stack.back().kind, {}});
    stack.pop_back();
  }
  return postfix;
}

std::vector<Conclusion> parse_consequent(const std::vector<std::string>& tokens,
                                         const std::vector<OutputVariable>& outputs) {
  std::vector<Conclusion> result;
  std::size_t i = 0;
  while (true) {
    if (i >= tokens.size()) fail("rule consequent is empty or ends with 'and'");
    const std::string& name = tokens[i];
    const std::size_t output = find_variable(outputs, name);
    if (output == outputs.size()) fail(fmt::format("rule names missing output variable '{}'", name));
    if (i + 2 >= tokens.size() || tokens[i + 1] != "is") {
      fail(fmt::format("expected '{} is <term>' in rule consequent", name));
    }
    const std::string& term_name = tokens[i + 2];
    if (term_name == "not" || is_hedge(term_name)) {
      fail(fmt::format("hedge '{}' is not supported in a rule consequent", term_name));
    }
    const std::size_t term = find_term(outputs[output].terms, term_name);
    if (term == outputs[output].terms.size()) {
      fail(fmt::format("rule names missing term '{}' of output variable '{}'", term_name, name));
    }
    result.push_back({output, term});
    i += 3;
    if (i == tokens.size()) return result;
    if (tokens[i] != "and") fail(fmt::format("expected 'and' or 'with' but found '{}' in rule consequent", tokens[i]));
    ++i;
  }
}

}  // namespace

Rule conjunction_rule(const std::vector<Proposition>& propositions, std::vector<Conclusion> consequent, double weight) {
  return chain_rule(propositions, Token::Kind::conjunction, std::move(consequent), weight);
}

Rule disjunction_rule(const std::vector<Proposition>& propositions, std::vector<Conclusion> consequent, double weight) {
  return chain_rule(propositions, Token::Kind::disjunction, std::move(consequent), weight);
}

Rule parse_rule(std::string_view text, const std::vector<InputVariable>& inputs,
                const std::vector<OutputVariable>& outputs) {
  const std::size_t hash = text.find('#');
  if (hash != std::string_view::npos) text = text.substr(0, hash);
  const std::vector<std::string> tokens = tokenize(text);
  if (tokens.empty() || tokens.front() != "if") fail("rule must start with 'if'");
  std::size_t then = 1;
  while (then < tokens.size() && tokens[then] != "then") ++then;
  if (then == tokens.size()) fail("rule has no 'then'");
  std::size_t with = then + 1;
  while (with < tokens.size() && tokens[with] != "with") ++with;

  Rule rule;
  rule.antecedent =
      parse_antecedent({tokens.begin() + 1, tokens.begin() + static_cast<std::ptrdiff_t>(then)}, inputs, outputs);
  rule.consequent = parse_consequent(
      {tokens.begin() + static_cast<std::ptrdiff_t>(then) + 1, tokens.begin() + static_cast<std::ptrdiff_t>(with)},
      outputs);
  if (with < tokens.size()) {
    if (with + 2 != tokens.size()) fail("expected exactly one number after 'with'");
    if (!parse_number(tokens[with + 1], rule.weight)) {
      fail(fmt::format("rule weight '{}' is not a number", tokens[with + 1]));
    }
  }
  return rule;
}

std::string rule_text(const Rule& rule, const std::vector<InputVariable>& inputs,
                      const std::vector<OutputVariable>& outputs) {
  struct Part {
    std::string text;
    int precedence;
  };
  std::vector<Part> stack;
  for (const Token& token : rule.antecedent) {
    if (token.kind == Token::Kind::proposition) {
      const Proposition& p = token.proposition;
      const InputVariable& v = inputs.at(p.input);
      stack.push_back({fmt::format("{} is {}{}", v.name, p.negated ? "not " : "", v.terms.at(p.term).name),
                       precedence(Token::Kind::proposition)});
      continue;
    }
    if (stack.size() < 2) throw std::logic_error("rule_text: malformed antecedent");
    Part right = std::move(stack.back());
    stack.pop_back();
    Part left = std::move(stack.back());
    stack.pop_back();
    const int p = precedence(token.kind);
    // Left-associative: a right operand of equal precedence needs parentheses.
    if (left.precedence < p) left.text = "(" + left.text + ")";
    if (right.precedence <= p) right.text = "(" + right.text + ")";
    stack.push_back({left.text + (token.kind == Token::Kind::conjunction ? " and " : " or ") + right.text, p});
  }
  if (stack.size() != 1) throw std::logic_error("rule_text: malformed antecedent");
  std::string text = "if " + stack.front().text + " then ";
  for (std::size_t i = 0; i < rule.consequent.size(); ++i) {
    const Conclusion& c = rule.consequent[i];
    const OutputVariable& v = outputs.at(c.output);
    if (i > 0) text += " and ";
    text += v.name + " is " + v.terms.at(c.term).name;
  }
  if (rule.weight != 1.0) text += " with " + format_number(rule.weight);
  return text;
}

std::size_t antecedent_depth(const std::vector<Token>& antecedent) {
  std::size_t depth = 0, deepest = 0;
  for (const Token& token : antecedent) {
    if (token.kind == Token::Kind::proposition) {
      deepest = std::max(deepest, ++depth);
    } else {
      if (depth < 2) return 0;
      --depth;
    }
  }
  return depth == 1 ? deepest : 0;
}

}  // namespace swerve::fuzzy
