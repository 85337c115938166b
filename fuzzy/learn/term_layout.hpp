#pragma once
// The genes of a fitted rulebase's membership functions (and, optionally, of
// its rules' conclusions): one gene in [0, 1]
// per term centre, moving that centre within ±centre_travel of its variable's
// baseline spacing (0.5: the baseline), so the centres keep their order and
// the rules (which term each cell concludes) stay those of the template.
// Inputs are partitions (triangles crossing at 0.5, shoulders at the ends);
// outputs symmetric triangles, so a lone rule's centroid is its term's centre.
// Shared by the fit's RMSE tuning and the closed-loop tuning.
#include <cstddef>
#include <span>
#include <vector>

#include "fuzzy/engine/engine.hpp"
#include "generator/optim/de.hpp"

namespace swerve::fuzzy {

inline constexpr double centre_travel = 0.4;  // of a spacing, each side

// A variable's baseline: n centres evenly from lo to hi.
struct Axis {
  double lo = 0.0, hi = 1.0;
  std::size_t n = 2;
  double spacing() const { return (hi - lo) / static_cast<double>(n - 1); }
  double base(std::size_t k) const { return k + 1 == n ? hi : lo + spacing() * static_cast<double>(k); }
  std::vector<double> centres(std::span<const double> genes) const;
};

// Every cell centre of the grid `axes` spans (each axis's baseline centres),
// row-major with the first axis slowest: cells x axes.size() numbers.
std::vector<double> cell_centres(const std::vector<Axis>& axes);

// With `consequent_rules` > 0 the genes after the centres also choose each
// rule's conclusions (tunefis's rule tuning): one gene per conclusion of each
// of the first consequent_rules rules, in rule order, term = floor(gene x N).
struct TermLayout {
  std::vector<Axis> inputs, outputs;  // in the template engine's variable order
  std::size_t consequent_rules = 0;
  std::size_t centre_genes() const;
  std::size_t genes() const;
};

// The genes that reproduce `rules`' conclusions (the middle of each term's
// gene interval), to append to the centre genes.
std::vector<double> consequent_genes(const Engine& rules);

// Symmetric triangles on the centres (the ends mirrored outwards).
std::vector<Term> output_terms(const std::vector<double>& centres);

// The DE both tunings run: dithered F, a low crossover rate (move a few
// centres at a time), the whole generation budget (no stall stop).
DeSettings term_tuning_de(std::size_t population, std::size_t generations);

// The template's variables and rules with the terms the genes place.
Engine build_engine(const TermLayout& layout, const Engine& rules, std::span<const double> genes);

}  // namespace swerve::fuzzy
