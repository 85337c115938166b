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
};

struct MergeResult {
  std::size_t cases = 0;
  std::size_t inputs = 0;
};

// Writes `output` atomically. Throws InputError when an input is unreadable,
// the inputs were made from different grids, settings or swerve builds, or a
// case appears in two inputs.
MergeResult merge_datasets(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& output,
                           const MergeOptions& options = {});

}  // namespace swerve
