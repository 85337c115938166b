#pragma once
// What `swerve inspect` reports about a dataset: its identity and settings,
// outcome counts, success rates by surface and by speed band, the schema
// check and the content digest.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generator/io/dataset.hpp"
#include "generator/sweep/dataset_schema.hpp"

namespace swerve {

struct SuccessRate {
  std::size_t cases = 0, success = 0;
};

struct DatasetOverview {
  std::filesystem::path path;
  DatasetRoot root;
  std::size_t cases = 0;
  std::map<std::string, std::size_t> outcomes;
  std::map<std::string, SuccessRate> by_surface;
  std::vector<std::pair<std::string, SuccessRate>> by_speed;  // 10 km/h bands, ascending
  SchemaReport schema;
  std::string digest;
};

// Throws InputError for a missing, damaged or non-swerve file.
DatasetOverview inspect_dataset(const std::filesystem::path& path);

nlohmann::ordered_json overview_json(const DatasetOverview& o);
std::string overview_text(const DatasetOverview& o);

}  // namespace swerve
