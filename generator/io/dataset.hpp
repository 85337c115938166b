#pragma once
// The dataset layout (schema/dataset.md, schema/dataset.schema.json): one
// HDF5 file holds solved cases, a case or a whole grid alike.
//
//   /                 attributes: schema, schema_version, swerve_version, swerve_commit,
//                     created_utc, settings_json, vehicle_json, grid_toml, grid_name,
//                     grid_case_count, case_selection, shard, case_count
//   /summary          compound table, one row per case in case order (parameters,
//                     outcome, objective terms, motion, limits, search, seed)
//   /timing           compound table, one row per case: wall and search time (not reproducible)
//   /cases/NNNNNN/    one group per case (NNNNNN = case index in the grid): attributes,
//                     genes, inputs/, trajectory/, history/
//
// Everything except /timing and the created_utc attribute depends only on the
// grid, the settings and the code, so two runs can be compared byte for byte
// (content_digest in generator/sweep/digest.hpp).
//
// The tables below are the one description of the layout: the writer uses
// them, the schema file is generated from them, and the checker reads files against them.
#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "generator/io/h5.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/error.hpp"
#include "generator/util/version.hpp"

namespace swerve {

inline constexpr const char* dataset_schema_name = "swerve-dataset";
inline constexpr std::int64_t dataset_schema_version = 4;

// One attribute, table field or dataset of the layout. `type`: for datasets
// and table fields one of f64 i64 u64 i32 u8 str; for attributes one of
// string, int64, uint64, float64.
struct LayoutItem {
  std::string name;  // datasets: path relative to the case group ("trajectory/x_m")
  std::string type;
  std::string unit;  // "" for strings and for attributes without a unit
  std::string description;
};

std::vector<LayoutItem> root_attribute_layout();
std::vector<LayoutItem> summary_layout();
std::vector<LayoutItem> timing_layout();
std::vector<LayoutItem> case_attribute_layout();  // "a/@b": attribute b of subgroup a
std::vector<LayoutItem> case_dataset_layout();    // every dataset is 1-D
// Objects whose content is not reproducible: "/timing" and "/@created_utc".
std::vector<std::string> non_reproducible_paths();

// The summary and timing tables' fields, in order.
std::vector<h5::Field> summary_fields();
std::vector<h5::Field> timing_fields();

// Group name of a case: zero-padded index.
std::string case_group_name(std::size_t case_index);
// Every case group carries the digest of the rest of its content
// (h5_digest.hpp) in this attribute; `swerve inspect --verify` recomputes it.
inline constexpr const char* case_digest_attribute = "content_digest";
std::string case_digest(hid_t case_group);

// The resolved settings as JSON (stored as a root attribute and compared by --resume).
std::string settings_json(const SolveSettings& s);
std::string vehicle_json(const VehicleConfig& v);

// What a file holds besides its cases.
struct DatasetHeader {
  std::string grid_toml;  // "" for a case from `swerve solve`
  std::string grid_name;
  std::uint64_t grid_case_count = 1;
  std::string case_selection = "all";  // the cases of the grid this file is for
  std::string shard = "all";           // "K/N": only shard K of N of those (generator/sweep/shard.hpp)
  std::string created_utc;             // "" = now, or $SOURCE_DATE_EPOCH when set
};

// The root attributes as stored: what identifies a run (compared by --resume,
// copied by a merge).
struct DatasetRoot {
  std::string settings_json, vehicle_json;
  std::string swerve_version = swerve::swerve_version(), swerve_commit = swerve::swerve_commit();
  DatasetHeader header;
  std::int64_t case_count = 0;
};
DatasetRoot dataset_root(const SolveSettings& s, const DatasetHeader& h);
// Throws InputError "FILE: not a swerve dataset (...)" when the schema attributes are
// missing or name another layout or version.
DatasetRoot read_dataset_root(const h5::File& f);

// A field of a dataset's /summary; InputError naming `file` and the field
// when it is missing or of another type.
template <class T>
const std::vector<T>& summary_column(const h5::Table& summary, std::string_view name,
                                     const std::filesystem::path& file) {
  try {
    return summary.get<T>(name);
  } catch (const std::out_of_range&) {
    throw InputError(fmt::format("{}: /summary has no field '{}'", file.string(), name));
  } catch (const std::bad_variant_access&) {
    throw InputError(fmt::format("{}: /summary field '{}' has the wrong type", file.string(), name));
  }
}

// The case of row `row` of /summary: speed, surface and obstacle (the start
// of a from_state case is in its group, not here).
CaseSpec summary_case(const h5::Table& summary, std::size_t row, const std::filesystem::path& file);

// Writes the root attributes and empty tables into a new file. With
// `timing_table` false there is no /timing yet: write_timing_table adds it.
void begin_dataset(const h5::File& f, const DatasetRoot& root, bool timing_table = true);
void begin_dataset(const h5::File& f, const SolveSettings& s, const DatasetHeader& h);
void begin_dataset(const h5::File& f, const SolveSettings& s, const std::string& grid_toml);

// /timing written whole, contiguous and uncompressed, as the last object of a
// file (a merge does this): the only bytes in which two runs of the same grid
// then differ are its values (and created_utc unless $SOURCE_DATE_EPOCH fixes it).
// `timing` has the fields of timing_fields().
void write_timing_table(const h5::File& f, const h5::Table& timing);

// The case's parameters as attributes of its group (case_index, speed_kmh,
// surface, gap_m, obstacle_*), as every case group of the layout carries them.
void write_case_parameters(const h5::Group& g, std::size_t index, const CaseSpec& c);

// Appends solved cases: one group each plus their summary and timing rows,
// and updates case_count.
void append_cases(const h5::File& f, const std::vector<std::pair<std::size_t, const SolveResult*>>& cases);

}  // namespace swerve
