#pragma once
// Which swerve made a file: the release and the git commit of the build.
// Defined in one translation unit so that a new commit rebuilds one file, not all.
#include <string>

namespace swerve {

const std::string& swerve_version();
const std::string& swerve_commit();

}  // namespace swerve
