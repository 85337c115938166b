#include "generator/io/dataset.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <variant>

#include "generator/io/file_origin.hpp"
#include "generator/io/h5_digest.hpp"
#include "generator/io/settings_io.hpp"
#include "generator/io/trajectory_io.hpp"
#include "generator/manoeuvre/settings_table.hpp"
#include "generator/util/error.hpp"
#include "generator/vehicle/vehicle_table.hpp"

namespace swerve {

using h5::Dtype;

namespace {

// A restart's ranking (solve.cpp) puts members short of the clearance margin above a floor.
constexpr std::string_view kBestViolationDoc =
    "violation of the generation's best member as its search ranks it (0: feasible; in a restart after a first "
    "search that fell 0.1 m or more short of the clearance margin, a member still short of it ranks at 1e6 plus "
    "its shortfall and road terms)";

constexpr std::string_view kHistorySearchDoc =
    "which search of the case: 0 the first, k the k-th restart; the CMA-ES refinement's generations, where it ran, "
    "are the search that the history group's refinement_search attribute names; with [solve] searches above 1, "
    "each further independent search follows as one more search, its own refinement included";

using Value = std::variant<double, std::uint64_t, std::int32_t, std::uint8_t, std::string>;

// One column of /summary: its field, meaning, and where its value comes from.
struct SummaryColumn {
  h5::Field field;
  const char* description;
  Value (*get)(const SolveResult& r, std::size_t index);
};

constexpr const char* timing_description = "wall-clock times per case; not reproducible, kept apart";

std::uint8_t u8(bool b) { return b ? 1 : 0; }

// A baseline's reference-step assessment (a default one if the result has none, e.g. read back from an old file).
Assessment baseline_judgement(const SolveResult& r, LabelSource source) {
  for (const ReferenceJudgement& j : r.judged)
    if (j.source == source) return j.assessment;
  Assessment none;
  none.outcome = Outcome::collision;
  none.objective = std::numeric_limits<double>::quiet_NaN();
  return none;
}

const std::vector<SummaryColumn>& summary_columns() {
  using R = const SolveResult&;
  using I = std::size_t;
  static const std::vector<SummaryColumn> columns{
      {{"case_index", Dtype::u64, "1"},
       "position of the case in the grid's case list",
       [](R, I i) -> Value { return std::uint64_t{i}; }},
      {{"speed_kmh", Dtype::f64, "km/h"}, "initial ego speed", [](R r, I) -> Value { return r.spec.speed_mps * 3.6; }},
      {{"surface", Dtype::str, "", 8},
       "road surface: dry, wet, snow or ice",
       [](R r, I) -> Value { return std::string(to_string(r.spec.surface)); }},
      {{"gap_m", Dtype::f64, "m"},
       "ego front bumper to obstacle rear at t = 0",
       [](R r, I) -> Value { return r.spec.obstacle.gap_m; }},
      {{"obstacle_speed_kmh", Dtype::f64, "km/h"},
       "initial obstacle speed along the road",
       [](R r, I) -> Value { return r.spec.obstacle.speed_mps * 3.6; }},
      {{"obstacle_decel_mps2", Dtype::f64, "m/s^2"},
       "obstacle deceleration to a stop (0: constant speed)",
       [](R r, I) -> Value { return r.spec.obstacle.decel_mps2; }},
      {{"obstacle_offset_m", Dtype::f64, "m"},
       "obstacle centre offset from the ego lane centre, + left",
       [](R r, I) -> Value { return r.spec.obstacle.lateral_offset_m; }},
      {{"obstacle_length_m", Dtype::f64, "m"},
       "obstacle length",
       [](R r, I) -> Value { return r.spec.obstacle.length_m; }},
      {{"obstacle_width_m", Dtype::f64, "m"},
       "obstacle width",
       [](R r, I) -> Value { return r.spec.obstacle.width_m; }},
      {{"success", Dtype::u8, "1"},
       "1: no collision, on the road, settled in the ego lane at the end",
       [](R r, I) -> Value { return u8(r.assessment.outcome == Outcome::success); }},
      {{"outcome", Dtype::str, "", 12},
       "success, collision, off-road, unresolved or not-settled",
       [](R r, I) -> Value { return std::string(to_string(r.assessment.outcome)); }},
      {{"thesis_flag", Dtype::i32, "1"},
       "the thesis's flag 0-4 of the best member",
       [](R r, I) -> Value { return std::int32_t{r.assessment.thesis_flag}; }},
      {{"objective", Dtype::f64, "1"},
       "weighted sum w_time f_time + w_lateral f_lateral + w_position f_position",
       [](R r, I) -> Value { return r.assessment.objective; }},
      {{"f_time", Dtype::f64, "1"},
       "time with the CG in the other lane over the horizon",
       [](R r, I) -> Value { return r.assessment.f_time; }},
      {{"f_lateral", Dtype::f64, "1"},
       "peak |a_y|/g, or peak |body slip| over its reference",
       [](R r, I) -> Value { return r.assessment.f_lateral; }},
      {{"f_position", Dtype::f64, "1"},
       "final |y| over the lane width",
       [](R r, I) -> Value { return r.assessment.f_position; }},
      {{"thesis_objective", Dtype::f64, "1"},
       "objective times the thesis flag's penalty",
       [](R r, I) -> Value { return r.assessment.thesis_objective; }},
      {{"violation", Dtype::f64, "m"},
       "total constraint violation (0 exactly on success)",
       [](R r, I) -> Value { return r.assessment.violation; }},
      {{"min_clearance_m", Dtype::f64, "m"},
       "least signed distance to the obstacle (< 0: penetration)",
       [](R r, I) -> Value { return r.metrics.min_clearance_m; }},
      {{"max_overlap_area_m2", Dtype::f64, "m^2"},
       "largest overlap area of car and obstacle",
       [](R r, I) -> Value { return r.metrics.max_overlap_area_m2; }},
      {{"max_road_excess_m", Dtype::f64, "m"},
       "largest distance of a body corner beyond a road edge (< 0: inside)",
       [](R r, I) -> Value { return r.metrics.max_road_excess_m; }},
      {{"peak_ay_mps2", Dtype::f64, "m/s^2"},
       "peak |lateral acceleration|",
       [](R r, I) -> Value { return r.metrics.peak_ay_mps2; }},
      {{"peak_beta_rad", Dtype::f64, "rad"},
       "peak |body slip angle|",
       [](R r, I) -> Value { return r.metrics.peak_beta_rad; }},
      {{"time_other_lane_s", Dtype::f64, "s"},
       "time with the CG beyond the lane divider",
       [](R r, I) -> Value { return r.metrics.time_other_lane_s; }},
      {{"final_offset_m", Dtype::f64, "m"},
       "CG offset from the ego lane centre at the end",
       [](R r, I) -> Value { return r.metrics.final_y_m; }},
      {{"final_lateral_speed_mps", Dtype::f64, "m/s"},
       "dY/dt at the end",
       [](R r, I) -> Value { return r.metrics.final_lateral_speed_mps; }},
      {{"final_speed_mps", Dtype::f64, "m/s"},
       "speed at the end",
       [](R r, I) -> Value { return r.metrics.final_speed_mps; }},
      {{"stopped", Dtype::u8, "1"}, "1 if the car came to rest", [](R r, I) -> Value { return u8(r.metrics.stopped); }},
      {{"horizon_s", Dtype::f64, "s"}, "simulated time T", [](R r, I) -> Value { return r.horizon_s; }},
      {{"collision_time_s", Dtype::f64, "s"},
       "when the car, holding its speed, would reach the obstacle",
       [](R r, I) -> Value { return r.collision_time_s; }},
      {{"braking_gap_m", Dtype::f64, "m"},
       "least gap braking alone avoids (docs/method.md §8)",
       [](R r, I) -> Value { return r.limits.braking_gap_m; }},
      {{"steering_gap_m", Dtype::f64, "m"},
       "least gap steering alone avoids",
       [](R r, I) -> Value { return r.limits.steering_gap_m; }},
      {{"lane_change_gap_m", Dtype::f64, "m"},
       "least gap for a full lane change ending with no lateral speed",
       [](R r, I) -> Value { return r.limits.lane_change_gap_m; }},
      {{"combined_gap_m", Dtype::f64, "m"},
       "least gap any manoeuvre can avoid (braking and steering at the limit)",
       [](R r, I) -> Value { return r.limits.combined_gap_m; }},
      {{"gap_over_combined", Dtype::f64, "1"},
       "gap over combined_gap_m (< 1: physically unavoidable)",
       [](R r, I) -> Value { return gap_over_combined_limit(r.spec.obstacle.gap_m, r.limits); }},
      {{"braking_suffices", Dtype::u8, "1"},
       "1 if gap > braking_gap_m",
       [](R r, I) -> Value { return u8(limits_beaten(r.spec.obstacle.gap_m, r.limits).braking); }},
      {{"steering_suffices", Dtype::u8, "1"},
       "1 if gap > steering_gap_m",
       [](R r, I) -> Value { return u8(limits_beaten(r.spec.obstacle.gap_m, r.limits).steering); }},
      {{"lane_change_suffices", Dtype::u8, "1"},
       "1 if gap > lane_change_gap_m",
       [](R r, I) -> Value { return u8(limits_beaten(r.spec.obstacle.gap_m, r.limits).lane_change); }},
      {{"combined_possible", Dtype::u8, "1"},
       "1 if gap > combined_gap_m",
       [](R r, I) -> Value { return u8(limits_beaten(r.spec.obstacle.gap_m, r.limits).combined); }},
      {{"evaluations", Dtype::u64, "1"},
       "fitness evaluations of the search",
       [](R r, I) -> Value { return std::uint64_t{r.search.evaluations}; }},
      {{"generations", Dtype::u64, "1"},
       "generations run after the initial population",
       [](R r, I) -> Value { return std::uint64_t{r.search.generations}; }},
      {{"stop_reason", Dtype::str, "", 20},
       "generation_budget, stalled or evaluation_budget",
       [](R r, I) -> Value { return std::string(to_string(r.search.stop)); }},
      {{"seed", Dtype::u64, "1"},
       "the case's own seed, derived from the base seed and its parameters",
       [](R r, I) -> Value { return std::uint64_t{r.seed}; }},
      {{"from_state", Dtype::u8, "1"},
       "1 if the case starts mid-manoeuvre (its group's start_ attributes)",
       [](R r, I) -> Value { return u8(r.spec.start.has_value()); }},
      {{"elapsed_s", Dtype::f64, "s"},
       "manoeuvre time before the case starts (0 unless from_state)",
       [](R r, I) -> Value { return r.spec.accrued().elapsed_s; }},
      {{"label_source", Dtype::str, "", 20},
       "where the result came from: search, the baseline it did not beat (full-brake, steer-only, "
       "brake-then-steer), or continuation (a from_state case going on as planned)",
       [](R r, I) -> Value { return std::string(to_string(r.label_source)); }},
      {{"polished", Dtype::u8, "1"},
       "1 if the local polish improved the result at the reference step",
       [](R r, I) -> Value { return u8(r.polished); }},
      {{"polish_evaluations", Dtype::u64, "1"},
       "evaluations of the local polish",
       [](R r, I) -> Value { return std::uint64_t{r.polish_evaluations}; }},
      {{"full_brake_success", Dtype::u8, "1"},
       "1 if full braking alone succeeds (at the reference step)",
       [](R r, I) -> Value { return u8(baseline_judgement(r, LabelSource::full_brake).outcome == Outcome::success); }},
      {{"full_brake_objective", Dtype::f64, "1"},
       "objective of full braking alone",
       [](R r, I) -> Value { return baseline_judgement(r, LabelSource::full_brake).objective; }},
      {{"steer_only_success", Dtype::u8, "1"},
       "1 if the best steer-only baseline succeeds",
       [](R r, I) -> Value { return u8(baseline_judgement(r, LabelSource::steer_only).outcome == Outcome::success); }},
      {{"steer_only_objective", Dtype::f64, "1"},
       "objective of the best steer-only baseline",
       [](R r, I) -> Value { return baseline_judgement(r, LabelSource::steer_only).objective; }},
      {{"brake_then_steer_success", Dtype::u8, "1"},
       "1 if the best brake-then-steer baseline succeeds",
       [](R r, I) -> Value {
         return u8(baseline_judgement(r, LabelSource::brake_then_steer).outcome == Outcome::success);
       }},
      {{"brake_then_steer_objective", Dtype::f64, "1"},
       "objective of the best brake-then-steer baseline",
       [](R r, I) -> Value { return baseline_judgement(r, LabelSource::brake_then_steer).objective; }},
  };
  return columns;
}

const char* type_of(Dtype t) {
  switch (t) {
    case Dtype::f64: return "f64";
    case Dtype::i64: return "i64";
    case Dtype::u64: return "u64";
    case Dtype::i32: return "i32";
    case Dtype::u8: return "u8";
    case Dtype::str: return "str";
  }
  return "?";
}

h5::Column empty_column(Dtype t) {
  switch (t) {
    case Dtype::f64: return std::vector<double>{};
    case Dtype::i64: return std::vector<std::int64_t>{};
    case Dtype::u64: return std::vector<std::uint64_t>{};
    case Dtype::i32: return std::vector<std::int32_t>{};
    case Dtype::u8: return std::vector<std::uint8_t>{};
    case Dtype::str: return std::vector<std::string>{};
  }
  return std::vector<double>{};
}

void push(h5::Column& c, Value v) {
  std::visit(
      [&](auto& vec) {
        using E = typename std::decay_t<decltype(vec)>::value_type;
        if constexpr (std::is_same_v<E, std::int64_t>)
          vec.push_back(static_cast<std::int64_t>(std::get<double>(v)));
        else
          vec.push_back(std::get<E>(std::move(v)));
      },
      c);
}

// HDF5 attributes through the h5 layer are int64; seeds use all 64 bits.
void set_u64_attr(const h5::Object& o, const char* name, std::uint64_t value) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(o.id(), name, H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t w = attr >= 0 ? H5Awrite(attr, H5T_NATIVE_UINT64, &value) : -1;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  if (w < 0) throw InputError(fmt::format("{}: cannot write attribute '{}'", o.path(), name));
}

}  // namespace

std::vector<h5::Field> summary_fields() {
  std::vector<h5::Field> f;
  for (const SummaryColumn& c : summary_columns()) f.push_back(c.field);
  return f;
}

std::vector<h5::Field> timing_fields() {
  return {{"case_index", Dtype::u64, "1"}, {"wall_time_s", Dtype::f64, "s"}, {"search_time_s", Dtype::f64, "s"}};
}

std::vector<LayoutItem> summary_layout() {
  std::vector<LayoutItem> out;
  for (const SummaryColumn& c : summary_columns())
    out.push_back({c.field.name, type_of(c.field.type), c.field.unit, c.description});
  return out;
}

std::vector<LayoutItem> timing_layout() {
  return {{"case_index", "u64", "1", "position of the case in the grid's case list"},
          {"wall_time_s", "f64", "s", "wall-clock time of the whole case (search and reference run)"},
          {"search_time_s", "f64", "s", "wall-clock time of the search"}};
}

std::vector<LayoutItem> root_attribute_layout() {
  return {
      {"schema", "string", "", "always \"swerve-dataset\""},
      {"schema_version", "int64", "", "version of this layout"},
      {"swerve_version", "string", "", "version of the swerve that wrote the file"},
      {"swerve_commit", "string", "", "git commit of the swerve that wrote the file"},
      {"created_utc", "string", "", "ISO 8601 creation time (not reproducible)"},
      {"settings_json", "string", "", "every resolved solve setting, as JSON"},
      {"vehicle_json", "string", "", "every vehicle, tyre, switch and actuator parameter, as JSON"},
      {"grid_toml", "string", "", "the grid file's exact text (\"\" for a single solved case)"},
      {"grid_name", "string", "", "the grid's name"},
      {"grid_case_count", "int64", "", "cases in the whole grid"},
      {"case_selection", "string", "", "the grid's cases this file is for: all, or START:STOP:STEP"},
      {"shard", "string", "", "all, or K/N: shard K (0-based) of N of the selection (swerve generate --shard)"},
      {"case_count", "int64", "", "cases in this file (rows of /summary, groups in /cases)"},
  };
}

std::vector<LayoutItem> case_attribute_layout() {
  return {
      {"case_index", "int64", "", "position of the case in the grid's case list"},
      {"speed_kmh", "float64", "km/h", "initial ego speed"},
      {"surface", "string", "", "road surface"},
      {"gap_m", "float64", "m", "ego front bumper to obstacle rear at t = 0"},
      {"obstacle_speed_kmh", "float64", "km/h", "initial obstacle speed"},
      {"obstacle_decel_mps2", "float64", "m/s^2", "obstacle deceleration"},
      {"obstacle_offset_m", "float64", "m", "obstacle lateral offset"},
      {"obstacle_length_m", "float64", "m", "obstacle length"},
      {"obstacle_width_m", "float64", "m", "obstacle width"},
      {"from_state", "int64", "", "1 if the case starts mid-manoeuvre (the start_ and accrued_ attributes)"},
      {"start_y_m", "float64", "m", "CG offset from the ego lane centre at t = 0, + left (x is 0)"},
      {"start_psi_rad", "float64", "rad", "heading at t = 0"},
      {"start_vx_mps", "float64", "m/s", "forward body velocity at t = 0"},
      {"start_vy_mps", "float64", "m/s", "lateral body velocity at t = 0"},
      {"start_r_radps", "float64", "rad/s", "yaw rate at t = 0"},
      {"start_steer_rad", "float64", "rad", "road-wheel angle held at t = 0"},
      {"start_brake_n", "float64", "N", "brake force held at t = 0"},
      {"accrued_elapsed_s", "float64", "s", "manoeuvre time before t = 0"},
      {"accrued_min_clearance_m", "float64", "m", "least clearance before t = 0 (inf: none)"},
      {"accrued_max_overlap_area_m2", "float64", "m^2", "largest overlap with the obstacle before t = 0"},
      {"accrued_max_road_excess_m", "float64", "m", "largest excess beyond a road edge before t = 0 (-inf: none)"},
      {"accrued_peak_ay_mps2", "float64", "m/s^2", "peak |a_y| before t = 0"},
      {"accrued_peak_beta_rad", "float64", "rad", "peak |body slip| before t = 0"},
      {"accrued_time_other_lane_s", "float64", "s", "time in the other lane before t = 0"},
      {"outcome", "string", "", "outcome of the best member's reference run"},
      {"thesis_flag", "int64", "", "the thesis's flag"},
      {"objective", "float64", "1", "weighted objective"},
      {"horizon_s", "float64", "s", "simulated time"},
      {"seed", "uint64", "", "the case's seed"},
      {"label_source", "string", "", "search, the baseline the search did not beat, or continuation"},
      {"polished", "int64", "", "1 if the local polish improved the result"},
      {"genes_offset_s", "float64", "s",
       "0, or for label_source continuation: how far the genes' own clock (the encoding of the case it came "
       "from) is ahead of this case's"},
      {"content_digest", "string", "",
       "32 hex digits over everything else in the case group as read back (names, types, shapes, values): "
       "swerve inspect --verify recomputes it"},
      {"trajectory/@stopped", "int64", "", "1 if the car came to rest"},
      {"trajectory/@stop_time_s", "float64", "s", "when it came to rest (NaN: it did not)"},
  };
}

std::vector<LayoutItem> case_dataset_layout() {
  std::vector<LayoutItem> out{
      {"genes", "f64", "1", "best member: [st1, st2 | sp1..spN | bt1, bt2, bt3 | bp1], N = steer_points"},
      {"inputs/t_s", "f64", "s", "time"},
      {"inputs/steer_rad", "f64", "rad", "commanded road-wheel angle (before actuator limits)"},
      {"inputs/brake_n", "f64", "N", "commanded total brake force (before actuator limits)"},
  };
  for (const SampleColumn& c : sample_columns)
    out.push_back({"trajectory/" + std::string(c.name), "f64", std::string(c.unit), std::string(c.description)});
  for (const LayoutItem& h :
       std::vector<LayoutItem>{{"generation", "u64", "1", "generation (0: the initial population)"},
                               {"best_objective", "f64", "1", "objective of the generation's best member"},
                               {"best_violation", "f64", "m", std::string(kBestViolationDoc)},
                               {"best_feasible", "u8", "1", "1 if the best member is feasible"},
                               {"dead", "u64", "1", "dead members (thesis flag 4) in the population"},
                               {"evaluations", "u64", "1", "cumulative fitness evaluations"},
                               {"search", "u64", "1", std::string(kHistorySearchDoc)}})
    out.push_back({"history/" + h.name, h.type, h.unit, h.description});
  return out;
}

std::vector<std::string> non_reproducible_paths() { return {"/timing", "/@created_utc"}; }

std::string case_digest(hid_t case_group) {
  return h5::object_digest(case_group, ".", {std::string(".@") + case_digest_attribute});
}

std::string case_group_name(std::size_t case_index) { return fmt::format("{:06d}", case_index); }

std::string vehicle_json(const VehicleConfig& c) {
  VehicleConfig copy = c;
  SettingsJsonWriter out;
  visit_vehicle_settings(copy, out);
  return out.json.dump();
}

std::string settings_json(const SolveSettings& s) {
  SolveSettings copy = s;
  copy.search_step_s = resolved_search_step_s(s);  // the step the search used, not "the model's default"
  SettingsJsonWriter out;
  visit_solve_settings(copy, out);
  return out.json.dump();
}

DatasetRoot dataset_root(const SolveSettings& s, const DatasetHeader& h) {
  DatasetRoot r;
  r.settings_json = settings_json(s);
  r.vehicle_json = vehicle_json(s.vehicle);
  r.header = h;
  return r;
}

CaseSpec summary_case(const h5::Table& t, std::size_t r, const std::filesystem::path& file) {
  const auto number = [&](std::string_view name) { return summary_column<double>(t, name, file).at(r); };
  CaseSpec c;
  c.speed_mps = number("speed_kmh") / 3.6;
  c.surface = parse_surface(summary_column<std::string>(t, "surface", file).at(r),
                            fmt::format("{}: /summary row {} surface", file.string(), r));
  c.obstacle = Obstacle{number("gap_m"),
                        number("obstacle_length_m"),
                        number("obstacle_width_m"),
                        number("obstacle_offset_m"),
                        number("obstacle_speed_kmh") / 3.6,
                        number("obstacle_decel_mps2")};
  return c;
}

DatasetRoot read_dataset_root(const h5::File& f) {
  const h5::Group& root = f.root();
  auto not_ours = [&](std::string_view why) {
    throw InputError(fmt::format("{}: not a swerve dataset ({})", f.path().string(), why));
  };
  if (!root.has_attr("schema")) not_ours("no 'schema' attribute at the root");
  const std::string schema = root.attr<std::string>("schema");
  if (schema != dataset_schema_name) not_ours(fmt::format("its schema is '{}'", schema));
  const std::int64_t version = root.attr<std::int64_t>("schema_version");
  if (version != dataset_schema_version)
    throw InputError(fmt::format("{}: dataset schema version {}, this swerve reads version {}", f.path().string(),
                                 version, dataset_schema_version));
  DatasetRoot r;
  r.settings_json = root.attr<std::string>("settings_json");
  r.vehicle_json = root.attr<std::string>("vehicle_json");
  r.swerve_version = root.attr<std::string>("swerve_version");
  r.swerve_commit = root.attr<std::string>("swerve_commit");
  r.header.grid_toml = root.attr<std::string>("grid_toml");
  r.header.grid_name = root.attr<std::string>("grid_name");
  r.header.grid_case_count = static_cast<std::uint64_t>(root.attr<std::int64_t>("grid_case_count"));
  r.header.case_selection = root.attr<std::string>("case_selection");
  // Files written before shards existed hold every case of their selection.
  r.header.shard = root.has_attr("shard") ? root.attr<std::string>("shard") : std::string("all");
  r.header.created_utc = root.attr<std::string>("created_utc");
  r.case_count = root.attr<std::int64_t>("case_count");
  return r;
}

void begin_dataset(const h5::File& f, const DatasetRoot& r, bool timing_table) {
  const h5::Group& root = f.root();
  const DatasetHeader& h = r.header;
  write_file_origin(root, {dataset_schema_name, dataset_schema_version, r.swerve_version, r.swerve_commit,
                           std::string_view(h.created_utc)});
  root.set_attr("settings_json", r.settings_json);
  root.set_attr("vehicle_json", r.vehicle_json);
  root.set_attr("grid_toml", h.grid_toml);
  root.set_attr("grid_name", h.grid_name);
  root.set_attr("grid_case_count", h.grid_case_count);
  root.set_attr("case_selection", h.case_selection);
  root.set_attr("shard", h.shard);
  root.set_attr("case_count", std::int64_t{0});
  h5::TableWriter summary(root, "summary", summary_fields(), "one row per solved case, in case order");
  std::vector<std::string> descriptions;
  for (const SummaryColumn& c : summary_columns()) descriptions.emplace_back(c.description);
  root.open_dataset("summary").set_attr("descriptions", std::span<const std::string>(descriptions));
  if (timing_table) h5::TableWriter(root, "timing", timing_fields(), timing_description);
  root.require_group("cases");
}

void write_timing_table(const h5::File& f, const h5::Table& timing) {
  const auto& idx = timing.get<std::uint64_t>("case_index");
  const auto& wall = timing.get<double>("wall_time_s");
  const auto& search = timing.get<double>("search_time_s");
  struct Row {
    std::uint64_t case_index;
    double wall_time_s, search_time_s;
  };
  static_assert(sizeof(Row) == 24);
  std::vector<Row> rows;
  for (std::size_t i = 0; i < idx.size(); ++i) rows.push_back({idx[i], wall[i], search[i]});
  const hid_t loc = f.root().id();
  auto check = [&](auto rc, std::string_view what) {
    if (rc < 0) throw InputError(fmt::format("{}: cannot write /timing: {}", f.path().string(), what));
    return rc;
  };
  const h5::Handle type(check(H5Tcreate(H5T_COMPOUND, sizeof(Row)), "type"), H5Tclose);
  check(H5Tinsert(type.get(), "case_index", offsetof(Row, case_index), H5T_STD_U64LE), "type");
  check(H5Tinsert(type.get(), "wall_time_s", offsetof(Row, wall_time_s), H5T_IEEE_F64LE), "type");
  check(H5Tinsert(type.get(), "search_time_s", offsetof(Row, search_time_s), H5T_IEEE_F64LE), "type");
  const hsize_t n = rows.size();
  const h5::Handle space(check(H5Screate_simple(1, &n, nullptr), "shape"), H5Sclose);
  // One chunk, never compact: its bytes then lie apart from everything reproducible.
  const h5::Handle dcpl = h5::dataset_creation_properties(loc, {n}, sizeof(Row), h5::one_chunk(n));
  h5::Dataset ds(h5::Handle(
      check(H5Dcreate2(loc, "timing", type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), "create"),
      H5Dclose));
  ds.set_attr("description", timing_description);
  std::vector<std::string> units;
  for (const h5::Field& fl : timing_fields()) {
    units.push_back(fl.unit);
    ds.set_attr(fl.name + "_unit", fl.unit);
  }
  ds.set_attr("units", std::span<const std::string>(units));
  if (n > 0) check(H5Dwrite(ds.id(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()), "values");
}

void begin_dataset(const h5::File& f, const SolveSettings& s, const DatasetHeader& h) {
  begin_dataset(f, dataset_root(s, h));
}

void begin_dataset(const h5::File& f, const SolveSettings& s, const std::string& grid_toml) {
  DatasetHeader h;
  h.grid_toml = grid_toml;
  begin_dataset(f, s, h);
}

void write_case_parameters(const h5::Group& g, std::size_t index, const CaseSpec& c) {
  const Obstacle& o = c.obstacle;
  g.set_attr("case_index", index);
  g.set_attr("speed_kmh", c.speed_mps * 3.6);
  g.set_attr("surface", to_string(c.surface));
  g.set_attr("gap_m", o.gap_m);
  g.set_attr("obstacle_speed_kmh", o.speed_mps * 3.6);
  g.set_attr("obstacle_decel_mps2", o.decel_mps2);
  g.set_attr("obstacle_offset_m", o.lateral_offset_m);
  g.set_attr("obstacle_length_m", o.length_m);
  g.set_attr("obstacle_width_m", o.width_m);
  const VehicleStart start = c.start ? c.start->vehicle : lane_start(c.speed_mps);
  const AccruedMetrics& a = c.accrued();
  g.set_attr("from_state", std::int64_t{c.start.has_value()});
  g.set_attr("start_y_m", start.state.y_m);
  g.set_attr("start_psi_rad", start.state.psi_rad);
  g.set_attr("start_vx_mps", start.state.vx_mps);
  g.set_attr("start_vy_mps", start.state.vy_mps);
  g.set_attr("start_r_radps", start.state.r_radps);
  g.set_attr("start_steer_rad", start.applied.steer_rad);
  g.set_attr("start_brake_n", start.applied.brake_n);
  g.set_attr("accrued_elapsed_s", a.elapsed_s);
  g.set_attr("accrued_min_clearance_m", a.min_clearance_m);
  g.set_attr("accrued_max_overlap_area_m2", a.max_overlap_area_m2);
  g.set_attr("accrued_max_road_excess_m", a.max_road_excess_m);
  g.set_attr("accrued_peak_ay_mps2", a.peak_ay_mps2);
  g.set_attr("accrued_peak_beta_rad", a.peak_beta_rad);
  g.set_attr("accrued_time_other_lane_s", a.time_other_lane_s);
}

namespace {

void write_case_group(const h5::Group& g, std::size_t index, const SolveResult& r) {
  write_case_parameters(g, index, r.spec);
  g.set_attr("outcome", to_string(r.assessment.outcome));
  g.set_attr("thesis_flag", std::int64_t{r.assessment.thesis_flag});
  g.set_attr("objective", r.assessment.objective);
  g.set_attr("horizon_s", r.horizon_s);
  set_u64_attr(g, "seed", r.seed);
  g.set_attr("label_source", to_string(r.label_source));
  g.set_attr("polished", std::int64_t{r.polished});
  g.set_attr("genes_offset_s", r.genes_offset_s);
  h5::write_column(g, "genes", r.best_genes, "1", "best member: [st1, st2 | sp1..spN | bt1, bt2, bt3 | bp1]");

  // The decoded commands on the output grid, as the simulator was driven by them.
  const h5::Group in = g.create_group("inputs");
  std::vector<double> t, steer, brake;
  for (const Sample& smp : r.trajectory.samples) {
    t.push_back(smp.t_s);
    steer.push_back(r.manoeuvre.steer_rad(smp.t_s));
    brake.push_back(r.manoeuvre.brake_n(smp.t_s));
  }
  h5::write_column(in, "t_s", t, "s", "time");
  h5::write_column(in, "steer_rad", steer, "rad", "commanded road-wheel angle (before actuator limits)");
  h5::write_column(in, "brake_n", brake, "N", "commanded total brake force (before actuator limits)");

  write_trajectory(g.create_group("trajectory"), r.trajectory);

  const h5::Group h = g.create_group("history");
  std::vector<std::uint64_t> gen, evals, dead, search;
  std::vector<double> obj, vio;
  std::vector<std::uint8_t> feas;
  for (const DeGeneration& d : r.search.history) {
    gen.push_back(d.generation);
    obj.push_back(d.best_objective);
    vio.push_back(d.best_violation);
    feas.push_back(d.best_feasible);
    dead.push_back(d.dead);
    evals.push_back(d.evaluations);
    search.push_back(d.search);
  }
  h5::write_column(h, "generation", gen, "1", "generation (0: the initial population)");
  h5::write_column(h, "best_objective", obj, "1", "objective of the generation's best member");
  h5::write_column(h, "best_violation", vio, "m", kBestViolationDoc);
  h5::write_column(h, "best_feasible", feas, "1", "1 if the best member is feasible");
  h5::write_column(h, "dead", dead, "1", "dead members (thesis flag 4) in the population");
  h5::write_column(h, "evaluations", evals, "1", "cumulative fitness evaluations");
  h5::write_column(h, "search", search, "1", kHistorySearchDoc);
  if (r.refinement_search) h.set_attr("refinement_search", static_cast<std::int64_t>(*r.refinement_search));
  g.set_attr(case_digest_attribute, case_digest(g.id()));
}

}  // namespace

void append_cases(const h5::File& f, const std::vector<std::pair<std::size_t, const SolveResult*>>& cases) {
  const h5::Group& root = f.root();
  const h5::Group groups = root.open_group("cases");
  const std::vector<SummaryColumn>& columns = summary_columns();
  std::vector<h5::Column> summary;
  for (const SummaryColumn& c : columns) summary.push_back(empty_column(c.field.type));
  std::vector<std::uint64_t> idx;
  std::vector<double> wall, search;
  for (const auto& [index, r] : cases) {
    write_case_group(groups.create_group(case_group_name(index)), index, *r);
    for (std::size_t k = 0; k < columns.size(); ++k) push(summary[k], columns[k].get(*r, index));
    idx.push_back(index);
    wall.push_back(r->wall_time_s);
    search.push_back(r->search_time_s);
  }
  std::vector<h5::ColumnView> views;
  for (const h5::Column& c : summary) views.push_back(h5::view(c));
  h5::TableWriter table = h5::TableWriter::open(root, "summary");
  table.append(views);
  h5::TableWriter::open(root, "timing").append({idx, wall, search});
  root.set_attr("case_count", table.rows());
}

}  // namespace swerve
