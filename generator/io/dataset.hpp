#pragma once
// The dataset layout (schema/dataset.md, schema/dataset.schema.json): one
// HDF5 file holds solved cases, a case or a whole grid alike.
//
//   /                 attributes: schema, schema_version, swerve_version, swerve_commit,
//                     settings_json, vehicle_json, grid_toml (grids), case_count
//   /summary          compound table, one row per case (parameters, outcome, terms, limits, seed)
//   /timing           compound table, one row per case: wall and search time (not reproducible)
//   /cases/NNNNNN/    one group per case: genes, inputs/, trajectory/, history/
#include <cstdint>
#include <string>
#include <vector>

#include "generator/io/h5.hpp"
#include "generator/manoeuvre/solve.hpp"

namespace swerve {

inline constexpr const char* dataset_schema_name = "swerve-dataset";
inline constexpr std::int64_t dataset_schema_version = 1;

// The summary table's fields, in order (the schema file lists the same).
std::vector<h5::Field> summary_fields();
std::vector<h5::Field> timing_fields();

// Group name of a case: zero-padded index.
std::string case_group_name(std::size_t case_index);

// The resolved settings as JSON (stored as a root attribute and compared by --resume).
std::string settings_json(const SolveSettings& s);
std::string vehicle_json(const VehicleConfig& v);

// Writes the root attributes and empty tables into a new file.
void begin_dataset(const h5::File& f, const SolveSettings& s, const std::string& grid_toml);

// Appends solved cases: one group each plus their summary and timing rows.
void append_cases(const h5::File& f, const std::vector<std::pair<std::size_t, const SolveResult*>>& cases);

}  // namespace swerve
