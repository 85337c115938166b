#pragma once
// The attributes that say what an HDF5 file is and which swerve wrote it, in
// one place for every kind of file swerve writes (datasets, replays, training
// sets, simulated trajectories).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "generator/io/h5.hpp"

namespace swerve {

struct FileOrigin {
  std::string_view schema;  // empty: a file without a schema (simulate's trajectory)
  std::int64_t schema_version = 0;
  std::string_view swerve_version;  // empty: this build's
  std::string_view swerve_commit;   // empty: this build's
  // Absent: no creation time (a file whose bytes must repeat, as a training
  // set's). Empty: now (creation_time_utc()).
  std::optional<std::string_view> created_utc;
};

// schema and schema_version (with a schema), swerve_version, swerve_commit,
// and created_utc when asked for.
void write_file_origin(const h5::Group& root, const FileOrigin& origin);

// ISO 8601 UTC time of now, or of $SOURCE_DATE_EPOCH (reproducible builds' convention).
std::string creation_time_utc();

}  // namespace swerve
