#include "generator/io/trajectory_io.hpp"

#include <fmt/format.h>

#include "generator/io/atomic_file.hpp"
#include "generator/io/csv.hpp"
#include "generator/util/error.hpp"

namespace swerve {

std::vector<ColumnData> trajectory_columns(const Trajectory& tr) {
  std::vector<ColumnData> out;
  for (const SampleColumn& c : sample_columns) {
    if (c.obstacle_only && !tr.has_obstacle) continue;
    ColumnData d{&c, {}};
    d.values.reserve(tr.samples.size());
    for (const Sample& s : tr.samples) d.values.push_back(s.*c.member);
    out.push_back(std::move(d));
  }
  return out;
}

void write_trajectory(const h5::Group& g, const Trajectory& tr) {
  const h5::Storage storage{tr.samples.size() > 10000, 0};
  for (const ColumnData& d : trajectory_columns(tr))
    h5::write_column(g, d.column->name, d.values, d.column->unit, d.column->description, storage);
  g.set_attr("stopped", static_cast<std::int64_t>(tr.stopped));
  g.set_attr("stop_time_s", tr.stop_time_s);
}

void write_trajectory_file(const std::filesystem::path& path, const Trajectory& tr,
                           const std::function<void(const h5::Group&)>& describe) {
  const std::string ext = path.extension().string();
  if (ext == ".csv") {
    CsvTable t;
    for (ColumnData& d : trajectory_columns(tr)) {
      t.names.emplace_back(d.column->name);
      t.columns.push_back(std::move(d.values));
    }
    write_numeric_csv(path, t);
    return;
  }
  if (ext != ".h5" && ext != ".hdf5")
    throw InputError(fmt::format("{}: output must end in .csv or .h5", path.string()));
  AtomicOutput out(path);
  {
    h5::File f = h5::File::create(out.temp());
    if (describe) describe(f.root());
    write_trajectory(f.root().require_group("trajectory"), tr);
    f.close();
  }
  out.commit();
}

}  // namespace swerve
