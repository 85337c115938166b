#include "generator/replay/replay_file.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <variant>

#include "generator/io/atomic_file.hpp"
#include "generator/io/file_origin.hpp"
#include "generator/io/settings_io.hpp"
#include "generator/io/trajectory_io.hpp"
#include "generator/replay/sensing_table.hpp"
#include "generator/util/error.hpp"
#include "generator/util/version.hpp"

namespace swerve {

using h5::Dtype;

namespace {

using Value = std::variant<double, std::uint64_t, std::uint8_t, std::string>;

struct ScenarioColumn {
  h5::Field field;
  const char* description;
  Value (*get)(const ScenarioResult& r);
};

struct DriverColumn {
  h5::Field field;  // name without the driver prefix
  const char* description;
  Value (*get)(const DriverRun& r);
};

std::uint8_t u8(bool b) { return b ? 1 : 0; }

const std::vector<ScenarioColumn>& scenario_columns() {
  using R = const ScenarioResult&;
  static const std::vector<ScenarioColumn> c{
      {{"case_index", Dtype::u64, "1"},
       "position of the scenario in the grid's case list",
       [](R r) -> Value { return std::uint64_t{r.index}; }},
      {{"speed_kmh", Dtype::f64, "km/h"}, "initial ego speed", [](R r) -> Value { return r.spec.speed_mps * 3.6; }},
      {{"surface", Dtype::str, "", 8},
       "road surface: dry, wet, snow or ice",
       [](R r) -> Value { return std::string(to_string(r.spec.surface)); }},
      {{"gap_m", Dtype::f64, "m"},
       "ego front bumper to obstacle rear at t = 0",
       [](R r) -> Value { return r.spec.obstacle.gap_m; }},
      {{"obstacle_speed_kmh", Dtype::f64, "km/h"},
       "initial obstacle speed along the road",
       [](R r) -> Value { return r.spec.obstacle.speed_mps * 3.6; }},
      {{"obstacle_decel_mps2", Dtype::f64, "m/s^2"},
       "obstacle deceleration to a stop (0: constant speed)",
       [](R r) -> Value { return r.spec.obstacle.decel_mps2; }},
      {{"obstacle_offset_m", Dtype::f64, "m"},
       "obstacle centre offset from the ego lane centre, + left",
       [](R r) -> Value { return r.spec.obstacle.lateral_offset_m; }},
      {{"obstacle_length_m", Dtype::f64, "m"},
       "obstacle length",
       [](R r) -> Value { return r.spec.obstacle.length_m; }},
      {{"obstacle_width_m", Dtype::f64, "m"}, "obstacle width", [](R r) -> Value { return r.spec.obstacle.width_m; }},
      {{"horizon_s", Dtype::f64, "s"},
       "simulated time T of every driver (the case's estimate, as solve)",
       [](R r) -> Value { return r.horizon_s; }},
      {{"braking_gap_m", Dtype::f64, "m"},
       "least gap braking alone avoids (docs/method.md §8)",
       [](R r) -> Value { return r.limits.braking_gap_m; }},
      {{"combined_gap_m", Dtype::f64, "m"},
       "least gap any manoeuvre can avoid (docs/method.md §8)",
       [](R r) -> Value { return r.limits.combined_gap_m; }},
      {{"gap_over_combined", Dtype::f64, "1"},
       "gap over combined_gap_m",
       [](R r) -> Value { return gap_over_combined_limit(r.spec.obstacle.gap_m, r.limits); }},
      {{"optimiser_evaluations", Dtype::u64, "1"},
       "fitness evaluations of the optimiser's search",
       [](R r) -> Value { return std::uint64_t{r.optimiser.evaluations}; }},
      {{"optimiser_seed", Dtype::u64, "1"},
       "the optimiser's case seed",
       [](R r) -> Value { return std::uint64_t{r.optimiser.seed}; }},
  };
  return c;
}

const std::vector<DriverColumn>& driver_columns() {
  using D = const DriverRun&;
  static const std::vector<DriverColumn> c{
      {{"success", Dtype::u8, "1"},
       "1: no contact within the clearance margin, on the road, settled in the ego lane (docs/method.md §10)",
       [](D d) -> Value { return u8(d.assessment.outcome == Outcome::success); }},
      {{"outcome", Dtype::str, "", 12},
       "success, collision, off-road, unresolved or not-settled",
       [](D d) -> Value { return std::string(to_string(d.assessment.outcome)); }},
      {{"min_clearance_m", Dtype::f64, "m"},
       "least signed distance to the obstacle (< 0: penetration)",
       [](D d) -> Value { return d.metrics.min_clearance_m; }},
      {{"max_overlap_area_m2", Dtype::f64, "m^2"},
       "largest overlap area of car and obstacle",
       [](D d) -> Value { return d.metrics.max_overlap_area_m2; }},
      {{"max_road_excess_m", Dtype::f64, "m"},
       "largest distance of a body corner beyond a road edge (< 0: inside)",
       [](D d) -> Value { return d.metrics.max_road_excess_m; }},
      {{"peak_ay_mps2", Dtype::f64, "m/s^2"},
       "peak |lateral acceleration|",
       [](D d) -> Value { return d.metrics.peak_ay_mps2; }},
      {{"peak_beta_rad", Dtype::f64, "rad"},
       "peak |body slip angle|",
       [](D d) -> Value { return d.metrics.peak_beta_rad; }},
      {{"time_other_lane_s", Dtype::f64, "s"},
       "time with the CG beyond the lane divider",
       [](D d) -> Value { return d.metrics.time_other_lane_s; }},
      {{"final_offset_m", Dtype::f64, "m"},
       "CG offset from the ego lane centre at the end",
       [](D d) -> Value { return d.metrics.final_y_m; }},
      {{"final_lateral_speed_mps", Dtype::f64, "m/s"},
       "dY/dt at the end",
       [](D d) -> Value { return d.metrics.final_lateral_speed_mps; }},
      {{"final_heading_rad", Dtype::f64, "rad"},
       "yaw angle at the end",
       [](D d) -> Value { return d.metrics.final_psi_rad; }},
      {{"final_speed_mps", Dtype::f64, "m/s"},
       "speed at the end",
       [](D d) -> Value { return d.metrics.final_speed_mps; }},
      {{"objective", Dtype::f64, "1"},
       "the optimiser's weighted objective of this run",
       [](D d) -> Value { return d.assessment.objective; }},
      {{"violation", Dtype::f64, "m"},
       "total constraint violation (0 exactly on success)",
       [](D d) -> Value { return d.assessment.violation; }},
  };
  return c;
}

const DriverRun& driver(const ScenarioResult& r, std::size_t k) {
  return k == 0 ? r.controller : k == 1 ? r.optimiser.run : r.brake;
}

h5::Column empty_column(Dtype t) {
  switch (t) {
    case Dtype::u64: return std::vector<std::uint64_t>{};
    case Dtype::u8: return std::vector<std::uint8_t>{};
    case Dtype::str: return std::vector<std::string>{};
    default: return std::vector<double>{};
  }
}

void push(h5::Column& c, Value v) {
  std::visit(
      [&](auto& vec) {
        using E = typename std::decay_t<decltype(vec)>::value_type;
        if constexpr (std::is_same_v<E, double> || std::is_same_v<E, std::uint64_t> ||
                      std::is_same_v<E, std::uint8_t> || std::is_same_v<E, std::string>)
          vec.push_back(std::get<E>(std::move(v)));
      },
      c);
}

constexpr const char* driver_meaning[3] = {
    "the fuzzy controller in closed loop",
    "the optimiser's best manoeuvre (swerve solve at the grid's settings)",
    "full braking and no steer from t = 0",
};

void write_driver(const h5::Group& g, std::size_t k, const DriverRun& d) {
  g.set_attr("description", driver_meaning[k]);
  g.set_attr("outcome", to_string(d.assessment.outcome));
  g.set_attr("objective", d.assessment.objective);
  write_trajectory(g.create_group("trajectory"), d.trajectory);
}

// Feature names carry their unit as a suffix (gap_m, vy_mps, ...).
std::string unit_of_name(const std::string& name) {
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_mps2", "m/s^2"}, {"_mps", "m/s"}, {"_radps", "rad/s"}, {"_rad", "rad"}, {"_deg", "deg"},
      {"_m", "m"},        {"_s", "s"},     {"_n", "N"},         {"_kmh", "km/h"}};
  for (const auto& [suffix, unit] : suffixes)
    if (name.ends_with(suffix)) return unit;
  return "1";
}

void write_controls(const h5::Group& g, const ControlLog& log) {
  g.set_attr("description", "the controller's inputs and commands at each control instant (held until the next)");
  h5::write_column(g, "t_s", log.t_s, "s", "control instant");
  h5::write_column(g, "steer_cmd_rad", log.steer_rad, "rad", "commanded road-wheel angle (before actuator limits)");
  h5::write_column(g, "brake_cmd_n", log.brake_n, "N", "commanded total brake force (before actuator limits)");
  const std::size_t n = log.names.size();
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> col(log.t_s.size());
    for (std::size_t i = 0; i < col.size(); ++i) col[i] = log.values[i * n + j];
    h5::write_column(g, "feature_" + log.names[j], col, unit_of_name(log.names[j]),
                     "controller input as sensed (side-normalised)");
  }
}

}  // namespace

std::string replay_settings_json(const ClosedLoopSettings& l) {
  nlohmann::ordered_json j;
  j["control_rate_hz"] = l.control_rate_hz;
  j["delay_s"] = l.delay_s;
  j["sensor_noise"] = l.sensor_noise;
  j["sensor_noise_sigmas"] = {
      {"x_m", l.sigmas.x_m},         {"y_m", l.sigmas.y_m},         {"psi_rad", l.sigmas.psi_rad},
      {"vx_mps", l.sigmas.vx_mps},   {"vy_mps", l.sigmas.vy_mps},   {"r_radps", l.sigmas.r_radps},
      {"ax_mps2", l.sigmas.ax_mps2}, {"ay_mps2", l.sigmas.ay_mps2}, {"steer_rad", l.sigmas.steer_rad}};
  SensingSettings sensing = l.sensing;
  SettingsJsonWriter stored;
  visit_sensing_settings(sensing, stored);
  j["sensing"] = stored.json["sensing"];
  j["seed"] = l.seed;
  return j.dump();
}

std::vector<LayoutItem> replay_summary_layout() {
  auto type = [](Dtype t) { return t == Dtype::f64 ? "f64" : t == Dtype::u64 ? "u64" : t == Dtype::u8 ? "u8" : "str"; };
  std::vector<LayoutItem> out;
  for (const ScenarioColumn& c : scenario_columns())
    out.push_back({c.field.name, type(c.field.type), c.field.unit, c.description});
  for (std::size_t k = 0; k < 3; ++k)
    for (const DriverColumn& c : driver_columns())
      out.push_back({fmt::format("{}_{}", driver_names[k], c.field.name), type(c.field.type), c.field.unit,
                     fmt::format("{}: {}", driver_names[k], c.description)});
  return out;
}

void write_replay_file(const std::filesystem::path& path, const ReplayHeader& h, const ReplayRun& run) {
  AtomicOutput out(path);
  {
    h5::File f = h5::File::create(out.temp());
    const h5::Group& root = f.root();
    write_file_origin(root, {replay_schema_name, replay_schema_version, {}, {}, std::string_view(h.created_utc)});
    root.set_attr("rulebase_file", h.rulebase_file);
    root.set_attr("rulebase_fll", h.rulebase_fll);
    root.set_attr("feature_names", std::span<const std::string>(h.feature_names));
    root.set_attr("scenarios_toml", h.scenarios_toml);
    root.set_attr("grid_name", h.grid_name);
    root.set_attr("settings_json", settings_json(h.settings));
    root.set_attr("vehicle_json", vehicle_json(h.settings.vehicle));
    root.set_attr("replay_settings_json", replay_settings_json(h.loop));
    root.set_attr("case_count", run.scenarios.size());

    // /summary
    h5::Table summary;
    std::vector<std::string> descriptions;
    for (const ScenarioColumn& c : scenario_columns()) {
      summary.fields.push_back(c.field);
      summary.columns.push_back(empty_column(c.field.type));
      descriptions.emplace_back(c.description);
    }
    for (std::size_t k = 0; k < 3; ++k)
      for (const DriverColumn& c : driver_columns()) {
        h5::Field f2 = c.field;
        f2.name = fmt::format("{}_{}", driver_names[k], c.field.name);
        summary.fields.push_back(f2);
        summary.columns.push_back(empty_column(c.field.type));
        descriptions.push_back(fmt::format("{}: {}", driver_names[k], c.description));
      }
    for (const ScenarioResult& r : run.scenarios) {
      std::size_t col = 0;
      for (const ScenarioColumn& c : scenario_columns()) push(summary.columns[col++], c.get(r));
      for (std::size_t k = 0; k < 3; ++k)
        for (const DriverColumn& c : driver_columns()) push(summary.columns[col++], c.get(driver(r, k)));
    }
    h5::write_table(root, "summary", summary, "one row per scenario, in case order: three drivers side by side");
    root.open_dataset("summary").set_attr("descriptions", std::span<const std::string>(descriptions));

    // /cases
    const h5::Group cases = root.create_group("cases");
    for (const ScenarioResult& r : run.scenarios) {
      const h5::Group g = cases.create_group(case_group_name(r.index));
      write_case_parameters(g, r.index, r.spec);
      g.set_attr("horizon_s", r.horizon_s);
      for (std::size_t k = 0; k < 3; ++k) {
        const h5::Group d = g.create_group(driver_names[k]);
        write_driver(d, k, driver(r, k));
        if (k == 0) write_controls(d.create_group("controls"), r.controller.controls);
        if (k == 1)
          h5::write_column(d, "genes", r.optimiser.genes, "1",
                           "the optimiser's best member: [st1, st2 | sp1..spN | bt1, bt2, bt3 | bp1]");
      }
    }

    // /timing, last, each column one chunk (never compact, which would put the
    // values in its header): two runs differ only in these chunks' bytes.
    std::vector<std::uint64_t> idx;
    std::vector<double> fz, br, op;
    std::vector<std::uint8_t> cached;
    for (const ScenarioResult& r : run.scenarios) {
      idx.push_back(r.index);
      fz.push_back(r.timing.fuzzy_cpu_s);
      br.push_back(r.timing.brake_cpu_s);
      op.push_back(r.timing.optimiser_wall_s);
      cached.push_back(u8(r.timing.optimiser_cached));
    }
    const h5::Group timing = root.create_group("timing");
    timing.set_attr("description", "per scenario, in case order; not reproducible, kept apart");
    const h5::Storage apart = h5::one_chunk(idx.size());
    h5::write_column(timing, "case_index", idx, "1", "position of the scenario in the grid's case list", apart);
    h5::write_column(timing, "fuzzy_cpu_s", fz, "s", "CPU time of the closed-loop run (one thread)", apart);
    h5::write_column(timing, "brake_cpu_s", br, "s", "CPU time of the brake-only run", apart);
    h5::write_column(timing, "optimiser_wall_s", op, "s", "wall time of the optimiser reference (search or cache hit)",
                     apart);
    h5::write_column(timing, "optimiser_cached", cached, "1", "1 if the optimiser reference came from the cache",
                     apart);
    f.close();
  }
  out.commit();
}

}  // namespace swerve
