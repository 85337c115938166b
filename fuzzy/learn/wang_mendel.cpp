#include "fuzzy/learn/wang_mendel.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "fuzzy/learn/partition.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

struct Candidate {
  double degree;
  std::size_t sample;  // the winning sample; its output terms are the consequent
};

}  // namespace

Engine wang_mendel(const std::vector<FitVariable>& inputs, const std::vector<FitVariable>& outputs,
                   std::span<const double> input_samples, std::span<const double> output_samples,
                   const WangMendelOptions& options) {
  if (inputs.empty() || outputs.empty()) throw InputError("wang_mendel: needs at least one input and one output");
  const std::size_t n_in = inputs.size(), n_out = outputs.size();
  if (input_samples.size() % n_in != 0) {
    throw InputError(
        fmt::format("wang_mendel: {} input values is not a multiple of {} inputs", input_samples.size(), n_in));
  }
  const std::size_t count = input_samples.size() / n_in;
  if (count == 0) throw InputError("wang_mendel: no samples");
  if (output_samples.size() != count * n_out) {
    throw InputError(fmt::format("wang_mendel: {} samples of inputs but {} output values for {} outputs", count,
                                 output_samples.size(), n_out));
  }

  std::vector<InputVariable> in_vars;
  for (const FitVariable& f : inputs) {
    in_vars.push_back({f.name, f.minimum, f.maximum, uniform_partition(f.minimum, f.maximum, f.term_count), false});
  }
  std::vector<OutputVariable> out_vars;
  for (const FitVariable& f : outputs) {
    OutputVariable v;
    v.name = f.name;
    v.minimum = f.minimum;
    v.maximum = f.maximum;
    v.terms = uniform_partition(f.minimum, f.maximum, f.term_count);
    v.default_value = std::isnan(f.default_value) ? 0.5 * (f.minimum + f.maximum) : f.default_value;
    v.resolution = options.resolution;
    out_vars.push_back(std::move(v));
  }

  // The antecedent as one mixed-radix number, so cells hash and sort cheaply.
  std::uint64_t cells = 1;
  for (const FitVariable& f : inputs) {
    if (cells > std::numeric_limits<std::uint64_t>::max() / f.term_count) {
      throw InputError("wang_mendel: the rule grid has more than 2^64 cells");
    }
    cells *= f.term_count;
  }

  std::unordered_map<std::uint64_t, Candidate> best;
  std::vector<std::size_t> out_terms(count * n_out);
  for (std::size_t s = 0; s < count; ++s) {
    std::uint64_t key = 0;
    double degree = 1.0, mu;
    for (std::size_t j = 0; j < n_in; ++j) {
      const double x = input_samples[s * n_in + j];
      if (!std::isfinite(x))
        throw InputError(fmt::format("wang_mendel: sample {}, input '{}' is not finite", s, inputs[j].name));
      key = key * inputs[j].term_count + best_term(in_vars[j].terms, x, mu);
      degree *= mu;
    }
    for (std::size_t k = 0; k < n_out; ++k) {
      const double y = output_samples[s * n_out + k];
      if (!std::isfinite(y))
        throw InputError(fmt::format("wang_mendel: sample {}, output '{}' is not finite", s, outputs[k].name));
      out_terms[s * n_out + k] = best_term(out_vars[k].terms, y, mu);
      degree *= mu;
    }
    auto [it, inserted] = best.try_emplace(key, Candidate{degree, s});
    if (!inserted && degree > it->second.degree) it->second = {degree, s};
  }

  std::vector<std::uint64_t> keys;
  keys.reserve(best.size());
  for (const auto& [key, candidate] : best) keys.push_back(key);
  std::sort(keys.begin(), keys.end());

  RuleBlock block;
  block.name = "wang_mendel";
  for (const std::uint64_t key : keys) {
    std::vector<Proposition> antecedent(n_in);
    std::uint64_t rest = key;
    for (std::size_t j = n_in; j-- > 0;) {
      antecedent[j] = {j, static_cast<std::size_t>(rest % inputs[j].term_count), false};
      rest /= inputs[j].term_count;
    }
    const std::size_t s = best.at(key).sample;
    std::vector<Conclusion> consequent;
    for (std::size_t k = 0; k < n_out; ++k) consequent.push_back({k, out_terms[s * n_out + k]});
    block.rules.push_back(conjunction_rule(antecedent, std::move(consequent)));
  }
  return Engine(options.engine_name, std::move(in_vars), std::move(out_vars), {std::move(block)});
}

}  // namespace swerve::fuzzy
