#pragma once
// The rule surface learned from the optimiser's labels (`swerve fit
// --structure labels`, the default): the cascade's physical inputs
// (brake_ratio, clear_ratio, stopping_error_m, turn_ratio) on a fixed grid,
// and every rule's conclusion taken from the labels in its cell.
//
// A cell's conclusion is the firing-strength-weighted mean of the labels
// (steer and brake fractions) of the samples that fire it: each sample
// weighs in every cell by its own weight times the product of its memberships (the grid's
// triangles cross at 0.5, so a sample spreads over at most 2^4 cells, its
// weights summing to 1). That is Wang–Mendel with the winner-takes-all
// replaced by a weighted mean (the "weighted consequent" variant), and, for
// a lone firing rule, the least-squares answer. The mean is then quantised to
// the nearest output term (Wang–Mendel on one sample per cell).
//
// A cell whose labels weigh less than `min_weight` (in samples) has no data
// to speak of: it takes the cascade law's answer at its centre, the prior
// (fuzzy/cascade_law.hpp). The report counts both.
#include <cstddef>
#include <span>
#include <vector>

#include "fuzzy/cascade_law.hpp"
#include "fuzzy/term_layout.hpp"

namespace swerve::fuzzy {

// The grid, in cascade_inputs' order: brake_ratio's two terms cross at 1
// (braking alone just suffices), then 5 terms each on clear_ratio [-1, 2],
// stopping_error_m [-3, 3] and turn_ratio [-1.5, 1.5]: 250 cells.
std::vector<Axis> label_input_axes();

struct LabelCells {
  std::vector<double> centres;  // cells x inputs, row-major (cell_centres order)
  std::vector<double> values;   // cells x 2: steer and brake fractions
  std::vector<double> weight;   // per cell: the labels' summed firing strength
  std::size_t from_labels = 0, from_prior = 0;
};

// `x`: samples x 4 features in cascade_inputs' order; `y`: samples x 2
// fractions (steer, brake); `w`: each sample's weight (empty: all 1).
LabelCells label_cells(const std::vector<Axis>& axes, std::span<const double> x, std::span<const double> y,
                       std::span<const double> w, const CascadeLaw& prior, double min_weight);

}  // namespace swerve::fuzzy
