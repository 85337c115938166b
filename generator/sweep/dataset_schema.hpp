#pragma once
// The dataset layout as a machine-readable schema (schema/dataset.schema.json
// is this function's output, and a test keeps the two equal), and a check of
// a real file against it. The Python checker in tests/python reads the same
// JSON with h5py, independently of this code.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generator/io/h5.hpp"

namespace swerve {

nlohmann::ordered_json dataset_schema_json();

struct SchemaReport {
  std::vector<std::string> problems;  // the first max_reported, one line each
  std::size_t problem_count = 0;
  std::size_t cases_checked = 0;
  bool ok() const { return problem_count == 0; }
};

// Checks root attributes, both tables (fields, types, units), case count
// agreement, and every case group (attributes, datasets, types, units, lengths).
SchemaReport check_dataset(const h5::File& f, std::size_t max_reported = 20);

}  // namespace swerve
