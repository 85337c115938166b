#pragma once
// Which cases of a grid a run computes: all of them, or a slice
// START:STOP[:STEP] of the case indices (Python's slice, no negatives),
// e.g. "0:200" or "::50" (every 50th case: a representative sample of a grid).
// Slices also split a grid into shards that separate jobs compute.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace swerve {

struct CaseSelection {
  std::size_t start = 0;
  std::size_t stop = std::numeric_limits<std::size_t>::max();  // exclusive
  std::size_t step = 1;
  bool all() const { return start == 0 && step == 1 && stop == std::numeric_limits<std::size_t>::max(); }
};

// "all" or "START:STOP[:STEP]" (each part may be empty). Throws InputError naming `flag`.
CaseSelection parse_case_selection(std::string_view text, std::string_view flag);

// The selected indices of a grid of `total` cases; throws InputError naming `flag` if none is.
std::vector<std::size_t> selected_cases(const CaseSelection& s, std::size_t total, std::string_view flag);

// "all", or START:STOP:STEP with STOP clamped to `total`: the form stored in the dataset.
std::string canonical_selection(const CaseSelection& s, std::size_t total);

}  // namespace swerve
