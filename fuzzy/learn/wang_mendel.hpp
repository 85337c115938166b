#pragma once
// Wang & Mendel (1992), "Generating fuzzy rules by learning from examples":
// partition every variable; each sample proposes the rule made of the sets in
// which it has the highest membership, with degree = product of those
// memberships; among rules with the same antecedent the one of highest degree
// wins (the first, on ties). The result is one rule per visited cell of the
// input grid, concluding on every output. Cells no sample visited have no
// rule: where no rule fires an output takes its default value, so the engine
// never answers NaN for finite inputs.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "fuzzy/engine/engine.hpp"

namespace swerve::fuzzy {

struct FitVariable {
  std::string name;
  double minimum = 0.0;
  double maximum = 1.0;
  std::size_t term_count = 5;
  // Outputs only: the answer where no rule fires; NaN means mid-range.
  double default_value = std::numeric_limits<double>::quiet_NaN();
};

struct WangMendelOptions {
  std::string engine_name = "wang_mendel";
  int resolution = 100;  // centroid resolution of the outputs
};

// Samples are row-major: input_samples is count x inputs.size(),
// output_samples count x outputs.size(). InputError on inconsistent sizes,
// no samples, or a non-finite sample (naming the sample and column).
Engine wang_mendel(const std::vector<FitVariable>& inputs, const std::vector<FitVariable>& outputs,
                   std::span<const double> input_samples, std::span<const double> output_samples,
                   const WangMendelOptions& options = {});

}  // namespace swerve::fuzzy
