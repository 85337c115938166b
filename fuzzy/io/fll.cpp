#include "fuzzy/io/fll.hpp"

#include <fmt/core.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "fuzzy/engine/names.hpp"
#include "fuzzy/engine/number_format.hpp"
#include "fuzzy/io/shape_text.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {

std::string to_fll(const Engine& engine) {
  std::string s = "Engine: " + engine.name() + "\n";
  if (!engine.description().empty()) s += "description: " + engine.description() + "\n";
  const auto terms = [&](const std::vector<Term>& ts) {
    for (const Term& t : ts) {
      s += fmt::format("  term: {} {} {}\n", t.name, class_name(t.shape), shape_parameters(t.shape));
    }
  };
  for (const InputVariable& v : engine.inputs()) {
    s += "InputVariable: " + v.name + "\n  enabled: true\n";
    s += fmt::format("  range: {} {}\n", format_number(v.minimum), format_number(v.maximum));
    s += fmt::format("  lock-range: {}\n", v.lock_range);
    terms(v.terms);
  }
  for (const OutputVariable& v : engine.outputs()) {
    s += "OutputVariable: " + v.name + "\n  enabled: true\n";
    s += fmt::format("  range: {} {}\n", format_number(v.minimum), format_number(v.maximum));
    s += fmt::format("  lock-range: {}\n", v.lock_range);
    s += fmt::format("  aggregation: {}\n", fll_name(v.aggregation));
    if (v.defuzzifier == Defuzzifier::centroid) {
      s += fmt::format("  defuzzifier: Centroid {}\n", v.resolution);
    } else {
      s += "  defuzzifier: WeightedAverage Automatic\n";
    }
    s += fmt::format("  default: {}\n", format_number(v.default_value));
    s += fmt::format("  lock-previous: {}\n", v.lock_previous);
    terms(v.terms);
  }
  for (const RuleBlock& b : engine.rule_blocks()) {
    s += "RuleBlock: " + b.name + "\n  enabled: true\n";
    s += fmt::format("  conjunction: {}\n", fll_name(b.conjunction));
    s += fmt::format("  disjunction: {}\n", fll_name(b.disjunction));
    s += fmt::format("  implication: {}\n", fll_name(b.implication));
    s += "  activation: General\n";
    for (const Rule& r : b.rules) {
      s += "  rule: " + rule_text(r, engine.inputs(), engine.outputs()) + "\n";
    }
  }
  return s;
}

namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

class FllReader {
 public:
  explicit FllReader(std::string_view filename) : filename_(filename) {}

  Engine read(std::string_view text) {
    std::size_t begin = 0;
    while (begin <= text.size()) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string_view::npos) end = text.size();
      ++line_;
      handle(text.substr(begin, end - begin));
      begin = end + 1;
    }
    close_section();
    if (!seen_engine_) fail_at(1, "missing 'Engine: <name>' line");
    try {
      return Engine(engine_name_, std::move(inputs_), std::move(outputs_), std::move(blocks_), description_);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", filename_, e.what()));
    }
  }

 private:
  enum class Section { none, input, output, rules };

  [[noreturn]] void fail_at(std::size_t line, const std::string& problem) const {
    throw InputError(fmt::format("{}:{}: {}", filename_, line, problem));
  }
  [[noreturn]] void fail(const std::string& problem) const { fail_at(line_, problem); }

  double number(const std::string& token, std::string_view key) const {
    double x;
    if (!parse_number(token, x)) fail(fmt::format("'{}': '{}' is not a number", key, token));
    return x;
  }

  bool boolean(const std::string& value, std::string_view key) const {
    if (value == "true") return true;
    if (value == "false") return false;
    fail(fmt::format("'{}': expected true or false, found '{}'", key, value));
  }

  std::string name(const std::string& value, std::string_view what) const {
    if (auto p = name_problem(value); !p.empty()) fail(fmt::format("{}: {}", what, p));
    return value;
  }

  void range(const std::string& value, double& minimum, double& maximum) {
    const auto words = split_words(value);
    if (words.size() != 2) fail("'range': expected two numbers");
    minimum = number(words[0], "range");
    maximum = number(words[1], "range");
    range_line_ = line_;
  }

  // The keys inputs and outputs share; false for any other.
  template <class Variable>
  bool variable_key(const std::string& key, const std::string& value, Variable& v) {
    if (key == "range")
      range(value, v.minimum, v.maximum);
    else if (key == "lock-range")
      v.lock_range = boolean(value, key);
    else if (key == "term")
      term(value, v.terms);
    else
      return false;
    return true;
  }
  void term(const std::string& value, std::vector<Term>& terms) {
    const auto words = split_words(value);
    if (words.size() < 2) fail("'term': expected '<name> <Class> <parameters>'");
    Term t;
    t.name = name(words[0], "term");
    for (const Term& other : terms) {
      if (other.name == t.name) fail(fmt::format("duplicate term '{}'", t.name));
    }
    std::vector<double> p;
    for (std::size_t i = 2; i < words.size(); ++i) p.push_back(number(words[i], "term"));
    if (auto problem = parse_shape(words[1], p, t.shape); !problem.empty()) fail("term: " + problem);
    if (auto problem = shape_problem(t.shape); !problem.empty()) {
      fail(fmt::format("term '{}': {}", t.name, problem));
    }
    terms.push_back(std::move(t));
    term_lines_.push_back(line_);
  }

  // Checks that needed the whole section (its range may follow its terms).
  void close_section() {
    const auto check = [&](const std::string& variable, const std::vector<Term>& terms, double minimum, double maximum,
                           bool has_range) {
      if (!has_range) fail_at(section_line_, fmt::format("variable '{}' has no 'range'", variable));
      for (std::size_t i = 0; i < terms.size(); ++i) {
        if (!peak_within(terms[i].shape, minimum, maximum)) {
          fail_at(term_lines_[i], fmt::format("term '{}' outside its range [{}, {}] of variable '{}'", terms[i].name,
                                              format_number(minimum), format_number(maximum), variable));
        }
      }
    };
    if (section_ == Section::input) {
      const InputVariable& v = inputs_.back();
      check(v.name, v.terms, v.minimum, v.maximum, range_line_ != 0);
    } else if (section_ == Section::output) {
      const OutputVariable& v = outputs_.back();
      check(v.name, v.terms, v.minimum, v.maximum, range_line_ != 0);
      if (!has_defuzzifier_) fail_at(section_line_, fmt::format("output variable '{}' has no 'defuzzifier'", v.name));
    }
    section_ = Section::none;
    term_lines_.clear();
    range_line_ = 0;
    has_defuzzifier_ = false;
  }

  bool is_variable_name_taken(const std::string& n) const {
    for (const auto& v : inputs_)
      if (v.name == n) return true;
    for (const auto& v : outputs_)
      if (v.name == n) return true;
    return false;
  }

  void handle(std::string_view raw) {
    const std::size_t hash = raw.find('#');
    const std::string line = trim(hash == std::string_view::npos ? raw : raw.substr(0, hash));
    if (line.empty()) return;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) fail(fmt::format("expected '<key>: <value>', found '{}'", line));
    const std::string key = trim(std::string_view(line).substr(0, colon));
    const std::string value = trim(std::string_view(line).substr(colon + 1));

    if (key == "Engine") {
      if (seen_engine_) fail("second 'Engine' line");
      if (section_ != Section::none) fail("'Engine' must come before the variables");
      if (auto p = label_problem(value); !p.empty()) fail("Engine: " + p);
      engine_name_ = value;
      seen_engine_ = true;
      return;
    }
    if (key == "InputVariable" || key == "OutputVariable" || key == "RuleBlock") {
      close_section();
      if (!seen_engine_) fail("missing 'Engine: <name>' before the first block");
      section_line_ = line_;
      if (key == "RuleBlock") {
        section_ = Section::rules;
        RuleBlock b;
        if (auto p = label_problem(value); !p.empty()) fail("RuleBlock: " + p);
        b.name = value;
        // fuzzylite leaves unset operators null: a rule needing one fails.
        b.conjunction = TNorm::none;
        b.disjunction = SNorm::none;
        b.implication = TNorm::none;
        blocks_.push_back(std::move(b));
        return;
      }
      const std::string n = name(value, key);
      if (is_variable_name_taken(n)) fail(fmt::format("duplicate variable '{}'", n));
      if (key == "InputVariable") {
        section_ = Section::input;
        inputs_.push_back({});
        inputs_.back().name = n;
      } else {
        section_ = Section::output;
        outputs_.push_back({});
        outputs_.back().name = n;
        outputs_.back().aggregation = SNorm::none;
      }
      return;
    }

    if (key == "description") {
      if (section_ == Section::none) description_ = value;
      return;
    }
    if (key == "enabled") {
      if (section_ == Section::none) fail("'enabled' outside a block");
      if (!boolean(value, key)) fail("'enabled: false' is not supported; remove the block instead");
      return;
    }

    switch (section_) {
      case Section::none: fail(fmt::format("unknown keyword '{}' outside a block", key));
      case Section::input: {
        InputVariable& v = inputs_.back();
        if (!variable_key(key, value, v)) fail(fmt::format("unknown keyword '{}' in InputVariable '{}'", key, v.name));
        return;
      }
      case Section::output: {
        OutputVariable& v = outputs_.back();
        if (variable_key(key, value, v)) return;
        if (key == "lock-previous" || key == "lock-valid")
          v.lock_previous = boolean(value, key);
        else if (key == "default")
          v.default_value = number(value, key);
        else if (key == "aggregation" || key == "accumulation") {
          if (!parse_fll_name(value, v.aggregation)) fail(fmt::format("unsupported aggregation '{}'", value));
        } else if (key == "defuzzifier") {
          defuzzifier(value, v);
        } else {
          fail(fmt::format("unknown keyword '{}' in OutputVariable '{}'", key, v.name));
        }
        return;
      }
      case Section::rules: {
        RuleBlock& b = blocks_.back();
        if (key == "conjunction" || key == "implication") {
          TNorm& t = key == "conjunction" ? b.conjunction : b.implication;
          if (!parse_fll_name(value, t)) fail(fmt::format("unsupported {} '{}'", key, value));
        } else if (key == "disjunction") {
          if (!parse_fll_name(value, b.disjunction)) fail(fmt::format("unsupported disjunction '{}'", value));
        } else if (key == "activation") {
          if (value != "General" && value != "none") {
            fail(fmt::format("unsupported activation '{}' (only General)", value));
          }
        } else if (key == "rule") {
          try {
            b.rules.push_back(parse_rule(value, inputs_, outputs_));
          } catch (const InputError& e) {
            fail(e.what());
          }
          if (!(b.rules.back().weight >= 0.0 && b.rules.back().weight <= 1.0)) {
            fail(fmt::format("rule weight {} is not in [0, 1]", format_number(b.rules.back().weight)));
          }
        } else {
          fail(fmt::format("unknown keyword '{}' in RuleBlock '{}'", key, b.name));
        }
        return;
      }
    }
  }

  void defuzzifier(const std::string& value, OutputVariable& v) {
    const auto words = split_words(value);
    if (words.empty()) fail("'defuzzifier': missing name");
    if (words[0] == "Centroid") {
      if (words.size() > 2) fail("'defuzzifier': expected 'Centroid [resolution]'");
      v.defuzzifier = Defuzzifier::centroid;
      v.resolution = 100;
      if (words.size() == 2) {
        const double r = number(words[1], "defuzzifier");
        if (!(r >= 1 && r <= 1e7 && r == static_cast<int>(r))) {
          fail(fmt::format("'defuzzifier': resolution '{}' is not an integer in [1, 10000000]", words[1]));
        }
        v.resolution = static_cast<int>(r);
      }
    } else if (words[0] == "WeightedAverage") {
      if (words.size() > 2 || (words.size() == 2 && words[1] != "Automatic" && words[1] != "TakagiSugeno")) {
        fail("'defuzzifier': expected 'WeightedAverage [Automatic|TakagiSugeno]'");
      }
      v.defuzzifier = Defuzzifier::weighted_average;
    } else {
      fail(fmt::format("unsupported defuzzifier '{}' (Centroid, WeightedAverage)", words[0]));
    }
    has_defuzzifier_ = true;
  }

  std::string filename_;
  std::size_t line_ = 0;
  bool seen_engine_ = false;
  std::string engine_name_, description_;
  std::vector<InputVariable> inputs_;
  std::vector<OutputVariable> outputs_;
  std::vector<RuleBlock> blocks_;
  Section section_ = Section::none;
  std::size_t section_line_ = 0, range_line_ = 0;
  bool has_defuzzifier_ = false;
  std::vector<std::size_t> term_lines_;
};

}  // namespace

Engine read_fll(std::string_view text, std::string_view filename) { return FllReader(filename).read(text); }

std::string read_fll_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read file", path));
  std::string text = out.str();
  // Say so for an HDF5 file or a grid given in its place, before the parser
  // reports a confusing first line (or quotes binary bytes).
  if (text.starts_with("\x89HDF\r\n\x1a\n"))
    throw InputError(fmt::format("{}: is an HDF5 file, not a rulebase (give the .fll file swerve fit writes)", path));
  if (text.find("Engine:") == std::string::npos)
    throw InputError(
        fmt::format("{}: not an FLL rulebase (no 'Engine:' line; give the .fll file swerve fit writes)", path));
  return text;
}

Engine read_fll_file(const std::string& path) { return read_fll(read_fll_text(path), path); }

}  // namespace swerve::fuzzy
