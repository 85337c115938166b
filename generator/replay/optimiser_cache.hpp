#pragma once
// The optimiser reference of a replay: `solve()` at the grid's settings,
// cached per case so a rerun (another controller on the same scenarios) does
// not search again.
//
// A cache entry is DIR/<key>.h5, exactly the file `swerve solve -o` writes
// (the dataset layout, one case: `swerve_plot.py case` reads it). The key is a
// digest of the case, the resolved settings and vehicle, and the swerve
// version and commit (another build may search differently: its references
// are its own). A hit re-simulates the stored genes at the reference step (a few
// ms) and uses the entry only if that run reproduces the stored outcome and
// minimum clearance to the bit; otherwise (other physics, a damaged file) the
// case is solved again and the entry replaced. Entries are written atomically.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "generator/replay/closed_loop.hpp"

namespace swerve {

struct OptimiserReference {
  DriverRun run;
  std::vector<double> genes;
  double horizon_s = 0.0;
  std::uint64_t evaluations = 0;
  std::uint64_t seed = 0;
  bool from_cache = false;  // not reproducible: kept with the timings
  double solve_wall_s = 0.0;
};

// 32 hex digits.
std::string optimiser_cache_key(const CaseSpec& c, const SolveSettings& s);

// `rc` resolved with `s` (resolve_case). `cache_dir` empty: no cache. The
// directory is created if missing.
OptimiserReference optimiser_reference(const ResolvedCase& rc, const SolveSettings& s,
                                       const std::filesystem::path& cache_dir);

}  // namespace swerve
