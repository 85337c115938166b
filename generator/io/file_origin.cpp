#include "generator/io/file_origin.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <cstdlib>
#include <ctime>

#include "generator/util/version.hpp"

namespace swerve {

void write_file_origin(const h5::Group& root, const FileOrigin& o) {
  if (!o.schema.empty()) {
    root.set_attr("schema", o.schema);
    root.set_attr("schema_version", o.schema_version);
  }
  root.set_attr("swerve_version", o.swerve_version.empty() ? std::string_view(swerve_version()) : o.swerve_version);
  root.set_attr("swerve_commit", o.swerve_commit.empty() ? std::string_view(swerve_commit()) : o.swerve_commit);
  if (o.created_utc)
    root.set_attr("created_utc", o.created_utc->empty() ? creation_time_utc() : std::string(*o.created_utc));
}

std::string creation_time_utc() {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long v = std::strtoll(epoch, &end, 10);
    if (end != epoch && *end == '\0' && v >= 0) t = static_cast<std::time_t>(v);
  }
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", tm);
}

}  // namespace swerve
