#pragma once
// Shards: a grid's selected cases split into N parts that separate jobs (a
// Slurm job array) compute, each into a dataset of its own, merged afterwards
// by `swerve merge`. The partition balances expected cost, the integration
// steps of case_steps() (estimate.hpp), which vary with each case's horizon:
// cases, most expensive first, each go to the shard with the least cost so far
// (longest-processing-time-first; ties: the lower case index, the lower
// shard). Costs are integers and the rule has no other input, so every job
// computes the same partition on its own, with no shared state.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "generator/sweep/grid.hpp"

namespace swerve {

struct Shard {
  std::size_t index = 0;  // K, 0-based
  std::size_t count = 1;  // N
  bool operator==(const Shard&) const = default;
};

// "K/N", the form of the dataset's `shard` root attribute ("all" when unsharded).
std::string shard_label(const std::optional<Shard>& shard);

// "K/N" with 0 <= K < N. Throws InputError naming `flag`.
Shard parse_shard(std::string_view text, std::string_view flag);

// What Slurm tells a job array task (null: not set).
struct SlurmArrayEnv {
  const char* task_id = nullptr;     // SLURM_ARRAY_TASK_ID
  const char* task_count = nullptr;  // SLURM_ARRAY_TASK_COUNT
  const char* task_min = nullptr;    // SLURM_ARRAY_TASK_MIN
  static SlurmArrayEnv from_environment();
};

// The --shard flag: "K/N", "none", or "auto": K = SLURM_ARRAY_TASK_ID -
// SLURM_ARRAY_TASK_MIN (MIN unset: 0), N = SLURM_ARRAY_TASK_COUNT. Not given
// (""): auto when ID and COUNT are set, else none. Throws InputError naming
// `flag` for a malformed value, auto outside an array, or an array that is not
// contiguous (--array=0-15:2 numbers its tasks past COUNT).
std::optional<Shard> resolve_shard(std::string_view text, const SlurmArrayEnv& env, std::string_view flag);

// The expected cost of a case in integration steps: case_steps' bound, or
// only its baselines' and reference runs' where braking alone is expected to
// avoid the obstacle (docs/method.md §8), as no search runs there.
struct CaseCost {
  std::uint64_t steps = 0;
  bool search = true;  // a search is expected: braking alone is not
};
CaseCost case_cost(const CaseSpec& c, const SolveSettings& s);

// `cases` (indices into grid.cases) split into `count` shards, each in
// increasing case index. Throws InputError when there are fewer cases than shards.
std::vector<std::vector<std::size_t>> partition_cases(const Grid& grid, const std::vector<std::size_t>& cases,
                                                      std::size_t count);

// Expected cost of each shard, and max/mean: 1 is a perfect balance, and the
// sharded run's wall time is about this factor over total / N.
struct ShardBalance {
  std::vector<std::uint64_t> cost;
  double max_over_mean = 1.0;
  double min_over_mean = 1.0;
};
ShardBalance shard_balance(const Grid& grid, const std::vector<std::vector<std::size_t>>& shards);

}  // namespace swerve
