#pragma once
// The small grids the tests run, kept as TOML files in tests/grids/.
#include <filesystem>
#include <string>
#include <string_view>

#include "generator/sweep/grid.hpp"

namespace swerve::test {

inline std::filesystem::path fixture_grid_path(std::string_view name) {
  return std::filesystem::path(SWERVE_SOURCE_DIR) / "tests" / "grids" / (std::string(name) + ".toml");
}

inline Grid fixture_grid(std::string_view name) { return read_grid_file(fixture_grid_path(name).string()); }

}  // namespace swerve::test
