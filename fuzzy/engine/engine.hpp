#pragma once
// A Mamdani engine with fuzzylite 6.0's semantics (activation "General"):
// every rule's activation is weight * antecedent; a rule fires when that is
// > 0 by fuzzylite's 1e-6 tolerance; each fired conclusion adds its term,
// implied by the activation, to its output's aggregate; the centroid is the
// midpoint rule over [minimum, maximum] at the output's resolution; an output
// no rule fired for takes its default (or its previous value if locked).
//
// Construction validates and compiles the description (InputError on a bad
// engine). process() is then allocation-free: all scratch lives in a
// Workspace, so one Engine can serve many threads, each with its own
// Workspace. The speed comes from evaluating each input term once, stopping
// a min-conjunction as soon as it cannot fire, folding conclusions on the
// same term into one degree (exact for max aggregation), and tabulating the
// output terms on the centroid grid at construction — the same x values and
// formulas fuzzylite uses, so the numbers stay bit-identical.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fuzzy/engine/rule.hpp"
#include "fuzzy/engine/variable.hpp"

namespace swerve::fuzzy {

class Engine;

// Per-caller scratch plus the lock-previous memory of each output.
class Workspace {
 public:
  // Forget previous outputs (fuzzylite's Engine::restart()).
  void restart();

 private:
  friend class Engine;
  std::vector<double> input_value_;
  std::vector<double> mu_;
  std::vector<double> stack_;
  std::vector<double> degree_;  // per output term, < 0 when not fired
  struct Entry {
    std::uint32_t term;
    TNorm implication;
    double degree;
  };
  std::vector<Entry> entries_;  // per output, in firing order (non-max aggregation)
  std::vector<std::uint32_t> fired_;
  std::vector<std::uint64_t> ruled_out_;  // per rule, set when a zero term rules it out
  std::vector<double> sum_, weights_;     // weighted average
  std::vector<double> y_;
  std::vector<double> last_, previous_;
  std::vector<double> out_;
};

class Engine {
 public:
  Engine(std::string name, std::vector<InputVariable> inputs, std::vector<OutputVariable> outputs,
         std::vector<RuleBlock> rule_blocks, std::string description = {});

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  const std::vector<InputVariable>& inputs() const { return inputs_; }
  const std::vector<OutputVariable>& outputs() const { return outputs_; }
  const std::vector<RuleBlock>& rule_blocks() const { return blocks_; }
  std::size_t rule_count() const { return rules_.size(); }

  Workspace make_workspace() const;

  // inputs[inputs().size()], outputs[outputs().size()], in declared order. The
  // workspace must come from this engine's make_workspace() (or a copy's).
  void process(const double* inputs, double* outputs, Workspace& workspace) const;

  // Convenience over an internal workspace (not thread-safe; copy the engine
  // per thread or use the overload above). The span stays valid until the
  // next call.
  std::span<const double> process(std::span<const double> inputs);
  void restart() { own_.restart(); }

  // The compiled program, for an exporter that writes the same evaluation out
  // (fuzzy/io/c_export.cpp), so that it is built once, here.
  struct CompiledInput {
    std::uint32_t term_begin, term_end;
    double minimum, maximum;
    bool lock_range;
  };
  struct CompiledRule {
    std::uint32_t op_begin, op_end;
    std::uint32_t conclusion_begin, conclusion_end;
    double weight;
    TNorm conjunction;
    SNorm disjunction;
    TNorm implication;
    bool min_chain;  // p1 and p2 and ... with Minimum: may stop early
  };
  struct CompiledConclusion {
    std::uint32_t output;
    std::uint32_t term;  // index into output_shapes_
  };
  struct CompiledOutput {
    std::uint32_t term_begin, term_end;
    std::uint32_t entry_begin;  // this output's slice of Workspace::entries_
    bool fold_terms;            // max aggregation with a single implication
    TNorm implication;          // when fold_terms
    std::size_t grid_begin;     // into grid_x_ / (per term) grid_mu_
    bool tabulated;
  };

  // Postfix program: a proposition is its input-term index (| negated_bit);
  // operators are op_and / op_or.
  static constexpr std::uint32_t negated_bit = 1u << 30;
  static constexpr std::uint32_t op_and = 0xFFFFFFFEu;
  static constexpr std::uint32_t op_or = 0xFFFFFFFFu;
  const std::vector<std::uint32_t>& program() const { return ops_; }
  const std::vector<CompiledRule>& compiled_rules() const { return rules_; }
  const std::vector<CompiledConclusion>& compiled_conclusions() const { return conclusions_; }
  const std::vector<CompiledOutput>& compiled_outputs() const { return c_outputs_; }
  const std::vector<double>& centroid_grid() const { return grid_x_; }  // per output from its grid_begin
  // Per input term, rule_words() 64-bit words: bit r set where min-chain rule
  // r reads the term unnegated (a membership of 0 rules it out).
  const std::vector<std::uint64_t>& term_rules() const { return term_rules_; }
  std::size_t rule_words() const { return rule_words_; }
  std::size_t stack_depth() const { return stack_depth_; }
  std::size_t entry_capacity() const { return entry_capacity_; }

 private:
  void compile();
  double rule_activation(const CompiledRule& rule, Workspace& ws) const;
  double defuzzify(std::size_t o, Workspace& ws) const;
  double centroid(std::size_t o, Workspace& ws) const;

  std::string name_, description_;
  std::vector<InputVariable> inputs_;
  std::vector<OutputVariable> outputs_;
  std::vector<RuleBlock> blocks_;

  std::vector<CompiledInput> c_inputs_;
  std::vector<Shape> input_shapes_;
  std::vector<std::uint32_t> ops_;
  std::vector<CompiledRule> rules_;
  // Per input term, a bitset over rules_ (rule_words_ words): the min-chain
  // rules that read the term unnegated. Where its membership is exactly 0
  // their minimum is 0 and they cannot fire, so process() visits only the
  // rules no zero term rules out (in rule order: every sum stays the same).
  std::vector<std::uint64_t> term_rules_;
  std::size_t rule_words_ = 0;
  std::vector<CompiledConclusion> conclusions_;
  std::vector<CompiledOutput> c_outputs_;
  std::vector<Shape> output_shapes_;
  std::vector<double> grid_x_;              // centroid sample points, per output
  std::vector<double> grid_mu_;             // term memberships at those points
  std::vector<std::size_t> grid_mu_begin_;  // per output term, into grid_mu_
  std::size_t stack_depth_ = 0;
  std::size_t entry_capacity_ = 0;
  std::size_t max_resolution_ = 0;
  Workspace own_;
};

}  // namespace swerve::fuzzy
