#pragma once
// Trajectories out: the sample columns of generator/sim/trajectory.hpp as CSV
// or as HDF5 datasets (one per column, units as attributes).
#include <filesystem>
#include <functional>

#include "generator/io/h5.hpp"
#include "generator/sim/trajectory.hpp"

namespace swerve {

// Column names and values of a trajectory (obstacle-only columns only with an obstacle).
struct ColumnData {
  const SampleColumn* column;
  std::vector<double> values;
};
std::vector<ColumnData> trajectory_columns(const Trajectory& tr);

// One dataset per column in `g`, plus attributes `stopped` and `stop_time_s`.
void write_trajectory(const h5::Group& g, const Trajectory& tr);

// By extension: .csv or .h5; written atomically. `describe` adds attributes
// (the run's settings) to the HDF5 root; it is not called for CSV.
void write_trajectory_file(const std::filesystem::path& path, const Trajectory& tr,
                           const std::function<void(const h5::Group&)>& describe = {});

}  // namespace swerve
