#include "generator/sweep/inspect.hpp"

#include <fmt/format.h>

#include <cmath>

#include "generator/sweep/digest.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

using json = nlohmann::ordered_json;

double pct(const SuccessRate& r) {
  return r.cases ? 100.0 * static_cast<double>(r.success) / static_cast<double>(r.cases) : 0.0;
}

json rate_json(const SuccessRate& r) {
  return {{"cases", r.cases}, {"success", r.success}, {"success_rate", r.cases ? pct(r) / 100.0 : 0.0}};
}

json settings_of(const DatasetRoot& r) {
  try {
    return json::parse(r.settings_json);
  } catch (const std::exception&) {
    return r.settings_json;
  }
}

}  // namespace

DatasetOverview inspect_dataset(const std::filesystem::path& path) {
  DatasetOverview o;
  o.path = path;
  const h5::File f = h5::File::open_read(path);
  o.root = read_dataset_root(f);
  o.schema = check_dataset(f);
  if (f.root().exists("summary")) {
    try {
      const h5::Table t = h5::read_table(f.root(), "summary");
      const auto& outcome = t.get<std::string>("outcome");
      const auto& surface = t.get<std::string>("surface");
      const auto& speed = t.get<double>("speed_kmh");
      const auto& success = t.get<std::uint8_t>("success");
      o.cases = t.rows();
      std::map<long, SuccessRate> bands;
      for (std::size_t i = 0; i < o.cases; ++i) {
        ++o.outcomes[outcome[i]];
        SuccessRate& s = o.by_surface[surface[i]];
        ++s.cases;
        s.success += success[i];
        SuccessRate& b = bands[static_cast<long>(std::floor(speed[i] / 10.0))];
        ++b.cases;
        b.success += success[i];
      }
      for (const auto& [band, r] : bands)
        o.by_speed.emplace_back(fmt::format("{}-{} km/h", band * 10, band * 10 + 10), r);
    } catch (const std::exception& e) {
      if (o.schema.ok()) throw InputError(fmt::format("{}: cannot read /summary: {}", path.string(), e.what()));
    }
  }
  o.digest = content_digest(path);
  return o;
}

nlohmann::ordered_json overview_json(const DatasetOverview& o) {
  json j;
  j["file"] = o.path.string();
  j["schema"] = dataset_schema_name;
  j["schema_version"] = dataset_schema_version;
  j["swerve_version"] = o.root.swerve_version;
  j["swerve_commit"] = o.root.swerve_commit;
  j["created_utc"] = o.root.header.created_utc;
  j["grid_name"] = o.root.header.grid_name;
  j["grid_case_count"] = o.root.header.grid_case_count;
  j["case_selection"] = o.root.header.case_selection;
  j["shard"] = o.root.header.shard;
  j["cases"] = o.cases;
  j["outcomes"] = o.outcomes;
  SuccessRate all;
  for (const auto& [name, n] : o.outcomes) {
    all.cases += n;
    if (name == "success") all.success += n;
  }
  j["success"] = rate_json(all);
  j["by_surface"] = json::object();
  for (const auto& [s, r] : o.by_surface) j["by_surface"][s] = rate_json(r);
  j["by_speed"] = json::object();
  for (const auto& [band, r] : o.by_speed) j["by_speed"][band] = rate_json(r);
  j["settings"] = settings_of(o.root);
  j["schema_check"] = {{"ok", o.schema.ok()},
                       {"cases_checked", o.schema.cases_checked},
                       {"problem_count", o.schema.problem_count},
                       {"problems", o.schema.problems}};
  j["content_digest"] = o.digest;
  return j;
}

std::string overview_text(const DatasetOverview& o) {
  const DatasetHeader& h = o.root.header;
  std::string s =
      fmt::format("file      {}: {} v{}, written by swerve {} ({}) at {}\n", o.path.string(), dataset_schema_name,
                  dataset_schema_version, o.root.swerve_version, o.root.swerve_commit, h.created_utc);
  s += fmt::format("grid      {}: {} cases of {} (selection {}{})\n", h.grid_name.empty() ? "(unnamed)" : h.grid_name,
                   o.cases, h.grid_case_count, h.case_selection,
                   h.shard == "all" ? "" : fmt::format(", shard {}", h.shard));
  SuccessRate all;
  std::string counts;
  for (const auto& [name, n] : o.outcomes) {
    all.cases += n;
    if (name == "success") all.success += n;
    counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", name, n);
  }
  s += fmt::format("outcomes  {} ({:.1f}% success)\n", counts.empty() ? "none" : counts, pct(all));
  std::string surfaces, speeds;
  for (const auto& [name, r] : o.by_surface)
    surfaces += fmt::format("{}{} {:.1f}% of {}", surfaces.empty() ? "" : ", ", name, pct(r), r.cases);
  for (const auto& [band, r] : o.by_speed)
    speeds += fmt::format("\n          {:>12}  {:5.1f}% of {}", band, pct(r), r.cases);
  s += fmt::format("surface   {}\nspeed{}\n", surfaces.empty() ? "-" : surfaces, speeds);
  const json st = settings_of(o.root);
  if (st.is_object()) {
    auto str = [](const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
    s += fmt::format(
        "settings  {} model, {} objective, horizon {}, {} steer points, population {}, generations {}, "
        "stall {}, seed {}\n",
        str(st.value("model", json())), str(st["objective"].value("kind", json())), str(st.value("horizon_s", json())),
        str(st["encoding"].value("steer_points", json())), str(st["optimiser"].value("population", json())),
        str(st["optimiser"].value("generations", json())), str(st["optimiser"].value("stall_generations", json())),
        str(st.value("seed", json())));
  }
  if (o.schema.ok()) {
    s += fmt::format("schema    ok ({} case groups checked)\n", o.schema.cases_checked);
  } else {
    s += fmt::format("schema    {} problem{}:\n", o.schema.problem_count, o.schema.problem_count == 1 ? "" : "s");
    for (const std::string& p : o.schema.problems) s += "          " + p + "\n";
  }
  s += fmt::format("digest    {} (content without /timing)\n", o.digest);
  return s;
}

}  // namespace swerve
