#pragma once
// One dataset from several: the part files of a run (parts.hpp), or the
// outputs of shards of one grid computed by separate jobs. Cases are copied
// whole (h5_copy.hpp) in case-index order and the tables are rebuilt in that
// order, so the result depends only on which cases the inputs hold, not on
// how they were split into files.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swerve {

struct MergeOptions {
  // The merged file's case_selection; default: the inputs' (which must then agree).
  std::optional<std::string> case_selection;
  // The merged file's created_utc; default: now (or $SOURCE_DATE_EPOCH).
  std::string created_utc;
  // `swerve merge`: the inputs are shards (or any split) of one run that
  // together must hold every case of their selection exactly once; the result
  // is the whole selection (shard "all"), the file an unsharded run writes.
  // Otherwise (a run's own journal) the inputs must be of one shard, kept.
  bool complete = false;
};

struct MergeResult {
  std::size_t cases = 0;
  std::size_t inputs = 0;
};

// Writes `output` atomically. Throws InputError when an input is unreadable,
// the inputs were made from different grids, settings or swerve builds, or a
// case appears in two inputs; with `complete`, also when a shard is missing
// or given twice, the shards are of different partitions (N), or a case of
// the selection is in no input; the message names the shards and cases.
MergeResult merge_datasets(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& output,
                           const MergeOptions& options = {});

}  // namespace swerve
