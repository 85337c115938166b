#pragma once
// Synthetic training sets for the fuzzy-fit tests: a feature's index by name,
// and samples and cases appended the way read_training_set() lays them out
// (output scales 1, nothing held out).
#include <cstdint>

#include "fuzzy/features.hpp"
#include "fuzzy/training_set.hpp"

namespace swerve::test {

using fuzzy::feature_index;

inline void add_sample(fuzzy::TrainingSet& s, const fuzzy::Features& f, double steer, double brake,
                       std::uint64_t case_index, double time_s) {
  s.features.insert(s.features.end(), f.begin(), f.end());
  s.outputs.insert(s.outputs.end(), {steer, brake});
  s.output_scales.insert(s.output_scales.end(), {1.0, 1.0});
  s.case_index.push_back(case_index);
  s.heldout.push_back(0);
  s.time_s.push_back(time_s);
  s.iteration.push_back(0);
  s.source.push_back(0);
  s.weight.push_back(1.0);
}

// Cases 0 .. count-1, passed on the left, none held out.
inline void add_cases(fuzzy::TrainingSet& s, std::uint64_t count) {
  for (std::uint64_t c = 0; c < count; ++c) {
    s.cases.push_back(c);
    s.case_side.push_back(0);
    s.case_heldout.push_back(0);
  }
}

}  // namespace swerve::test
