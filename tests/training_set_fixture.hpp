#pragma once
// Synthetic training sets for the fuzzy-fit tests: a feature's index by name,
// and samples and cases appended the way read_training_set() lays them out
// (output scales 1, nothing held out).
#include <cstdint>

#include "fuzzy/controller/features.hpp"
#include "fuzzy/learn/training_set.hpp"

namespace swerve::test {

using fuzzy::feature_index;

inline void add_sample(fuzzy::TrainingSet& s, const fuzzy::Features& f, double steer, double brake,
                       std::uint64_t case_index, double time_s, double demand = 0.0) {
  // The labels structure's labels: this demand and the sample's own brake.
  fuzzy::TrainingSample sample;
  sample.features = f;
  sample.steer_rad = steer;
  sample.brake_n = brake;
  sample.demand = demand;
  sample.push_brake_n = brake;
  sample.case_index = case_index;
  sample.time_s = time_s;
  s.add(sample);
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
