#pragma once
// How long a sweep may take, before running it (--dry-run). The cost of a case
// is its integration steps: every member it may evaluate (the baselines, the
// search and each restart to its whole budget, the polish), each horizon /
// search_step steps on the SIMD path, plus the reference runs (the baselines,
// reference_candidates search members and the polished one) of horizon /
// step_s scalar steps. The speeds of both paths are measured in CPU time on
// this machine, now, on the grid's first selected case, for about
// `calibration_s`: the estimate is for cores the sweep has to itself (a loaded
// machine takes longer). It is an upper bound: a search that stalls stops
// before its budget, most cases need no restart, and members are cut once
// they cannot win.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "generator/sweep/grid.hpp"

namespace swerve {

struct SweepEstimate {
  std::size_t cases = 0;
  double search_steps = 0.0;  // every case to case_evaluations_max
  double reference_steps = 0.0;
  double search_steps_per_s = 0.0;     // one thread, measured
  double reference_steps_per_s = 0.0;  // one thread, measured
  int threads = 1;
  double upper_bound_s = 0.0;  // assuming linear scaling across threads, on idle cores
  double load_average = -1.0;  // of the machine over the last minute (-1: unknown)
};

// Members one search evaluates at most.
std::size_t evaluation_budget(const DeSettings& de);
// Members a case evaluates at most: its baselines, every search (the first,
// each restart and each further search) to its budget, every refinement, and the polish.
std::size_t case_evaluations_max(const SolveSettings& s);

// Integration steps a case takes at most: its expected cost, exact integers
// (so a partition by cost, shard.hpp, is the same on every machine).
struct CaseSteps {
  std::uint64_t search = 0;     // case_evaluations_max x ceil(horizon / search_step_s), SIMD path
  std::uint64_t reference = 0;  // (baselines + reference_candidates + 1) x ceil(horizon / step_s), scalar path
  std::uint64_t member = 0;     // ceil(horizon / search_step_s): one member's run at most
};
CaseSteps case_steps(const CaseSpec& c, const SolveSettings& s);

SweepEstimate estimate_sweep(const Grid& grid, const std::vector<std::size_t>& cases, int threads,
                             double calibration_s = 0.3);

}  // namespace swerve
