#include "generator/util/version.hpp"

namespace swerve {

const std::string& swerve_version() {
  static const std::string v = SWERVE_VERSION;
  return v;
}

const std::string& swerve_commit() {
  static const std::string c = SWERVE_GIT_COMMIT;
  return c;
}

}  // namespace swerve
