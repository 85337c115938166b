#include "fuzzy/learn/term_layout.hpp"

#include <algorithm>
#include <cmath>

#include "fuzzy/learn/partition.hpp"

namespace swerve::fuzzy {

std::vector<double> Axis::centres(std::span<const double> genes) const {
  std::vector<double> c(n);
  for (std::size_t k = 0; k < n; ++k) c[k] = base(k) + 2.0 * centre_travel * (genes[k] - 0.5) * spacing();
  return c;
}

std::vector<double> cell_centres(const std::vector<Axis>& axes) {
  std::size_t cells = 1;
  for (const Axis& a : axes) cells *= a.n;
  std::vector<double> out;
  out.reserve(cells * axes.size());
  std::vector<std::size_t> k(axes.size(), 0);  // the cell's term on each axis, the last fastest
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::size_t j = 0; j < axes.size(); ++j) out.push_back(axes[j].base(k[j]));
    for (std::size_t j = axes.size(); j-- > 0 && ++k[j] == axes[j].n;) k[j] = 0;
  }
  return out;
}

std::size_t TermLayout::centre_genes() const {
  std::size_t g = 0;
  for (const Axis& a : inputs) g += a.n;
  for (const Axis& a : outputs) g += a.n;
  return g;
}

std::size_t TermLayout::genes() const { return centre_genes() + consequent_rules * outputs.size(); }

std::vector<double> consequent_genes(const Engine& rules) {
  std::vector<double> g;
  for (const Rule& r : rules.rule_blocks().at(0).rules)
    for (const Conclusion& c : r.consequent)
      g.push_back((static_cast<double>(c.term) + 0.5) / static_cast<double>(rules.outputs()[c.output].terms.size()));
  return g;
}

DeSettings term_tuning_de(std::size_t population, std::size_t generations) {
  DeSettings de;
  de.population = std::max<std::size_t>(population, 4);
  de.generations = generations;
  de.dither = true;
  de.crossover_rate = 0.3;  // move a few centres at a time
  de.mutation_rate = 0.02;
  de.stall_generations = 0;  // run the budget asked for
  return de;
}

std::vector<Term> output_terms(const std::vector<double>& c) {
  const auto names = partition_term_names(c.size());
  std::vector<Term> terms;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double left = k > 0 ? c[k] - c[k - 1] : c[1] - c[0];
    const double right = k + 1 < c.size() ? c[k + 1] - c[k] : c[k] - c[k - 1];
    const double half = std::min(left, right);  // symmetric: a lone rule's centroid is the centre
    terms.push_back({names[k], Triangle{c[k] - half, c[k], c[k] + half}});
  }
  return terms;
}

Engine build_engine(const TermLayout& L, const Engine& rules, std::span<const double> genes) {
  std::vector<InputVariable> in = rules.inputs();
  std::vector<OutputVariable> out = rules.outputs();
  std::size_t g = 0;
  for (std::size_t j = 0; j < in.size(); ++j) {
    in[j].terms = partition_from_centres(L.inputs[j].centres(genes.subspan(g, L.inputs[j].n)));
    // Wide enough for the end centres' travel (the range is only a declaration: inputs are not clamped).
    in[j].minimum = L.inputs[j].lo - centre_travel * L.inputs[j].spacing();
    in[j].maximum = L.inputs[j].hi + centre_travel * L.inputs[j].spacing();
    g += L.inputs[j].n;
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].terms = output_terms(L.outputs[k].centres(genes.subspan(g, L.outputs[k].n)));
    g += L.outputs[k].n;
  }
  std::vector<RuleBlock> blocks = rules.rule_blocks();
  if (L.consequent_rules > 0) {
    for (std::size_t r = 0; r < L.consequent_rules && r < blocks.at(0).rules.size(); ++r) {
      for (Conclusion& c : blocks[0].rules[r].consequent) {
        const auto n = static_cast<double>(L.outputs[c.output].n);
        c.term = static_cast<std::size_t>(std::clamp(std::floor(genes[g++] * n), 0.0, n - 1.0));
      }
    }
  }
  return Engine(rules.name(), std::move(in), std::move(out), std::move(blocks), rules.description());
}

}  // namespace swerve::fuzzy
