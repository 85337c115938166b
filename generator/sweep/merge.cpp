#include "generator/sweep/merge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <list>
#include <map>
#include <tuple>

#include "generator/io/atomic_file.hpp"
#include "generator/io/dataset.hpp"
#include "generator/sweep/h5_copy.hpp"
#include "generator/sweep/selection.hpp"
#include "generator/sweep/shard.hpp"
#include "generator/sweep/verify.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

namespace fs = std::filesystem;

// Where a row of the merged tables comes from.
struct RowRef {
  std::uint64_t case_index;
  std::size_t input, row;
  bool operator<(const RowRef& o) const { return std::tie(case_index, input) < std::tie(o.case_index, o.input); }
};

// Inputs interleave in case order; keep a bounded number open at once.
class FileCache {
 public:
  explicit FileCache(const std::vector<fs::path>& paths) : paths_(paths) {}
  const h5::File& get(std::size_t i) {
    auto it = open_.find(i);
    if (it != open_.end()) {
      order_.remove(i);
      order_.push_front(i);
      return it->second;
    }
    if (open_.size() >= 16) {
      open_.erase(order_.back());
      order_.pop_back();
    }
    order_.push_front(i);
    return open_.emplace(i, h5::File::open_read(paths_[i])).first->second;
  }

 private:
  const std::vector<fs::path>& paths_;
  std::map<std::size_t, h5::File> open_;
  std::list<std::size_t> order_;
};

h5::Column gather(const std::vector<h5::Table>& tables, std::size_t field, const std::vector<RowRef>& rows) {
  return std::visit(
      [&](const auto& first) -> h5::Column {
        using V = std::decay_t<decltype(first)>;
        V out;
        out.reserve(rows.size());
        for (const RowRef& r : rows) out.push_back(std::get<V>(tables[r.input].columns[field])[r.row]);
        return out;
      },
      tables.front().columns[field]);
}

// Rows of the table `name` of every input, sorted by case index.
std::vector<RowRef> sorted_rows(const std::vector<h5::Table>& tables, const std::vector<fs::path>& inputs,
                                std::string_view name) {
  std::vector<RowRef> rows;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const auto& fa = tables[i].fields;
    const auto& fb = tables.front().fields;
    bool same = fa.size() == fb.size();
    for (std::size_t k = 0; same && k < fa.size(); ++k)
      same = fa[k].name == fb[k].name && fa[k].type == fb[k].type && fa[k].unit == fb[k].unit;
    if (!same)
      throw InputError(fmt::format("cannot merge '{}' and '{}': their /{} tables have different fields",
                                   inputs[i].string(), inputs.front().string(), name));
    const auto& idx = tables[i].get<std::uint64_t>("case_index");
    for (std::size_t r = 0; r < idx.size(); ++r) rows.push_back({idx[r], i, r});
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

void append_gathered(const h5::Group& root, std::string_view name, const std::vector<h5::Table>& tables,
                     const std::vector<RowRef>& rows) {
  std::vector<h5::Column> cols;
  for (std::size_t k = 0; k < tables.front().fields.size(); ++k) cols.push_back(gather(tables, k, rows));
  std::vector<h5::ColumnView> views;
  for (const h5::Column& c : cols) views.push_back(h5::view(c));
  h5::TableWriter::open(root, name).append(views);
}

void check_same_run(const DatasetRoot& a, const DatasetRoot& b, const fs::path& pa, const fs::path& pb,
                    bool selection_must_match, bool shard_must_match) {
  auto differ = [&](std::string_view what) {
    throw InputError(fmt::format("cannot merge '{}' and '{}': they differ in {}", pa.string(), pb.string(), what));
  };
  if (a.header.grid_toml != b.header.grid_toml) differ("the grid file (grid_toml)");
  if (a.settings_json != b.settings_json) differ("the settings (settings_json)");
  if (a.vehicle_json != b.vehicle_json) differ("the vehicle (vehicle_json)");
  if (a.swerve_version != b.swerve_version || a.swerve_commit != b.swerve_commit)
    differ(fmt::format("the swerve build ({} {} against {} {})", a.swerve_version, a.swerve_commit, b.swerve_version,
                       b.swerve_commit));
  if (a.header.grid_name != b.header.grid_name || a.header.grid_case_count != b.header.grid_case_count)
    differ("the grid (grid_name, grid_case_count)");
  if (selection_must_match && a.header.case_selection != b.header.case_selection)
    differ("case_selection (give the merged file's selection explicitly)");
  if (shard_must_match && a.header.shard != b.header.shard)
    differ(fmt::format("shard ({} and {}: join shards with `swerve merge`)", a.header.shard, b.header.shard));
}

// "3, 7, 12 and 40 more"
std::string list_cases(const std::vector<std::size_t>& cases) {
  std::string s;
  const std::size_t shown = std::min<std::size_t>(cases.size(), 10);
  for (std::size_t k = 0; k < shown; ++k) s += fmt::format("{}{}", k ? ", " : "", cases[k]);
  if (cases.size() > shown) s += fmt::format(" and {} more", cases.size() - shown);
  return s;
}

// Shards of one partition, each once; returns the shards none of the inputs is.
std::vector<Shard> check_shards(const std::vector<DatasetRoot>& roots, const std::vector<fs::path>& inputs) {
  std::map<std::size_t, std::size_t> by_index;  // K -> input
  std::optional<std::size_t> count_input;
  std::size_t count = 0;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const std::string& label = roots[i].header.shard;
    if (label == "all") continue;
    const Shard sh = parse_shard(label, fmt::format("{}: attribute shard", inputs[i].string()));
    if (count_input && sh.count != count)
      throw InputError(
          fmt::format("cannot merge: '{}' is shard {} but '{}' is shard {}: shards of different "
                      "partitions (N)",
                      inputs[*count_input].string(), roots[*count_input].header.shard, inputs[i].string(), label));
    count = sh.count;
    count_input = i;
    if (auto [it, fresh] = by_index.emplace(sh.index, i); !fresh)
      throw InputError(fmt::format("cannot merge: shard {} is given twice, as '{}' and '{}'", label,
                                   inputs[it->second].string(), inputs[i].string()));
  }
  std::vector<Shard> absent;
  for (std::size_t k = 0; count_input && k < count; ++k)
    if (!by_index.contains(k)) absent.push_back({k, count});
  return absent;
}

// Every case of the selection, each once (duplicates are caught before).
void check_coverage(const DatasetRoot& root, const std::vector<RowRef>& rows, const std::vector<Shard>& absent,
                    const fs::path& output) {
  const DatasetHeader& h = root.header;
  const std::vector<std::size_t> wanted =
      selected_cases(parse_case_selection(h.case_selection, "case_selection"), h.grid_case_count, "case_selection");
  std::vector<std::size_t> have, missing, extra;
  for (const RowRef& r : rows) have.push_back(r.case_index);
  std::set_difference(wanted.begin(), wanted.end(), have.begin(), have.end(), std::back_inserter(missing));
  std::set_difference(have.begin(), have.end(), wanted.begin(), wanted.end(), std::back_inserter(extra));
  if (!extra.empty())
    throw InputError(fmt::format("cannot merge into '{}': case{} {} {} not in the selection '{}' of {} cases",
                                 output.string(), extra.size() == 1 ? "" : "s", list_cases(extra),
                                 extra.size() == 1 ? "is" : "are", h.case_selection, h.grid_case_count));
  if (missing.empty()) return;
  std::string shards;
  for (const Shard& s : absent) shards += fmt::format("{}{}", shards.empty() ? "" : ", ", shard_label(s));
  throw InputError(
      fmt::format("cannot merge into '{}': {}{}case{} {} ({} of the {} cases of selection '{}') {} in "
                  "no input",
                  output.string(), shards.empty() ? "" : "missing shard",
                  shards.empty() ? "" : fmt::format("{} {}: ", absent.size() == 1 ? "" : "s", shards),
                  missing.size() == 1 ? "" : "s", list_cases(missing), missing.size(), wanted.size(), h.case_selection,
                  missing.size() == 1 ? "is" : "are"));
}

}  // namespace

MergeResult merge_datasets(const std::vector<fs::path>& inputs, const fs::path& output, const MergeOptions& options) {
  if (inputs.empty()) throw InputError(fmt::format("nothing to merge into '{}'", output.string()));
  std::vector<h5::Table> summaries, timings;
  std::vector<DatasetRoot> roots;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (const VerifyReport v = verify_dataset(inputs[i]); !v.ok())
      throw InputError(fmt::format("cannot merge '{}': {}", inputs[i].string(), damage_summary(v)));
    const h5::File f = h5::File::open_read(inputs[i]);
    roots.push_back(read_dataset_root(f));
    if (i > 0)
      check_same_run(roots.front(), roots[i], inputs.front(), inputs[i], !options.case_selection, !options.complete);
    summaries.push_back(h5::read_table(f.root(), "summary"));
    timings.push_back(h5::read_table(f.root(), "timing"));
  }
  DatasetRoot root = roots.front();
  const std::vector<Shard> absent = options.complete ? check_shards(roots, inputs) : std::vector<Shard>{};
  const std::vector<RowRef> rows = sorted_rows(summaries, inputs, "summary");
  const std::vector<RowRef> timing_rows = sorted_rows(timings, inputs, "timing");
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k].case_index == rows[k - 1].case_index)
      throw InputError(fmt::format("cannot merge: case {} is in both '{}' and '{}'", rows[k].case_index,
                                   inputs[rows[k - 1].input].string(), inputs[rows[k].input].string()));
  if (timing_rows.size() != rows.size())
    throw InputError(
        fmt::format("cannot merge into '{}': the inputs' /timing and /summary row counts differ", output.string()));
  if (options.case_selection) root.header.case_selection = *options.case_selection;
  if (options.complete) {
    check_coverage(root, rows, absent, output);
    root.header.shard = "all";
  }

  root.header.created_utc = options.created_utc;
  AtomicOutput out(output);
  {
    h5::File f = h5::File::create(out.temp());
    begin_dataset(f, root, false);
    const h5::Group cases = f.root().open_group("cases");
    FileCache cache(inputs);
    for (const RowRef& r : rows) {
      const std::string name = case_group_name(r.case_index);
      const h5::File& src = cache.get(r.input);
      copy_object(src.root().open_group("cases"), name, cases);
    }
    append_gathered(f.root(), "summary", summaries, rows);
    f.root().set_attr("case_count", rows.size());
    h5::Table timing;
    timing.fields = timings.front().fields;
    for (std::size_t k = 0; k < timing.fields.size(); ++k) timing.columns.push_back(gather(timings, k, timing_rows));
    write_timing_table(f, timing);
    f.close();
  }
  out.commit();
  return {rows.size(), inputs.size()};
}

}  // namespace swerve
