#pragma once
// The replay file (schema "swerve-replay"), in the dataset layout's conventions
// (generator/io/h5.hpp: units on everything, no timestamps, HDF5 1.8 format):
//
//   /                attributes: schema, schema_version, swerve_version, swerve_commit,
//                    created_utc, rulebase_file, rulebase_fll, feature_names,
//                    scenarios_toml, grid_name, settings_json, vehicle_json,
//                    replay_settings_json, case_count
//   /summary         compound table, one row per scenario in case order: the scenario,
//                    its limits, and per driver (fuzzy_, optimiser_, brake_) the
//                    outcome and metrics
//   /timing          group of columns, one row per scenario: CPU and wall times and
//                    whether the optimiser came from the cache (not reproducible;
//                    written last and contiguous, so runs differ only in those bytes)
//   /cases/NNNNNN/   attributes of the scenario; fuzzy/ optimiser/ brake/ each with
//                    trajectory/ (the columns of generator/sim/trajectory.hpp) and the
//                    driver's outcome as attributes; fuzzy/controls/ the controller's
//                    commands and features at each control instant; optimiser/genes
//
// Everything but /timing and created_utc depends only on the inputs and the
// build: content_digest() of two runs is equal whatever the thread count.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "generator/io/dataset.hpp"
#include "generator/replay/replay.hpp"

namespace swerve {

inline constexpr const char* replay_schema_name = "swerve-replay";
inline constexpr std::int64_t replay_schema_version = 1;

// The three drivers' group names and summary prefixes, in file order.
inline constexpr const char* driver_names[3] = {"fuzzy", "optimiser", "brake"};

struct ReplayHeader {
  std::string rulebase_file;  // as given
  std::string rulebase_fll;   // the rulebase's text
  std::vector<std::string> feature_names;
  std::string scenarios_toml, grid_name;
  SolveSettings settings;
  ClosedLoopSettings loop;
  std::string created_utc;  // "" = now or $SOURCE_DATE_EPOCH
};

std::string replay_settings_json(const ClosedLoopSettings& loop);

// The /summary layout (name, type, unit, description), in field order.
std::vector<LayoutItem> replay_summary_layout();

// Writes the whole file atomically (AtomicOutput); throws InputError.
void write_replay_file(const std::filesystem::path& path, const ReplayHeader& header, const ReplayRun& run);

}  // namespace swerve
