#include "fuzzy/learn/training_set.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <variant>

#include "fuzzy/learn/demand_label.hpp"
#include "generator/io/dataset.hpp"
#include "generator/io/file_origin.hpp"
#include "generator/io/h5.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"
#include "generator/util/version.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve::fuzzy {
namespace {

// Below this the car has (all but) stopped: what follows teaches nothing.
constexpr double stopped_speed_mps = 0.5;

constexpr const char* side_rule_text =
    "every sample is normalised to a left evasion: a case whose solution evades right (largest lateral "
    "excursion below the ego lane centre) has y, heading, lateral speed, obstacle offset and steer negated";

// The vehicle and friction a dataset was made with, from its vehicle_json.
struct DatasetVehicle {
  VehicleParams vehicle;
  TyreParams tyre[4];                            // by Surface
  double slip_90_rad[4] = {0.0, 0.0, 0.0, 0.0};  // slip_at_force_fraction_rad(tyre, 0.9) by Surface
};

DatasetVehicle parse_vehicle(const std::string& text, const std::filesystem::path& file) {
  DatasetVehicle out;
  try {
    const auto j = nlohmann::json::parse(text);
    const auto& v = j.at("vehicle");
    VehicleParams& p = out.vehicle;
    p.mass_kg = v.at("mass_kg");
    p.gravity_mps2 = v.at("gravity_mps2");
    p.cg_to_front_axle_m = v.at("cg_to_front_axle_m");
    p.cg_to_rear_axle_m = v.at("cg_to_rear_axle_m");
    p.front_overhang_m = v.at("front_overhang_m");
    p.rear_overhang_m = v.at("rear_overhang_m");
    p.body_width_m = v.at("body_width_m");
    for (Surface s : all_surfaces) {
      const auto& t = j.at("tyres").at(std::string(to_string(s)));
      TyreParams tyre;
      tyre.B = t.at("B");
      tyre.C = t.at("C");
      tyre.D = t.at("D");
      tyre.E = t.at("E");
      out.tyre[static_cast<int>(s)] = tyre;
      out.slip_90_rad[static_cast<int>(s)] = slip_at_force_fraction_rad(tyre, 0.9);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        fmt::format("{}: root attribute vehicle_json is not the expected JSON ({})", file.string(), e.what()));
  }
  return out;
}

struct SettleThresholds {
  double offset_m = 0.25, lateral_speed_mps = 0.25;
};

SettleThresholds parse_settle(const std::string& text, const std::filesystem::path& file) {
  try {
    const auto o = nlohmann::json::parse(text).at("objective");
    return {o.at("settle_offset_m"), o.at("settle_lateral_speed_mps")};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        fmt::format("{}: root attribute settings_json is not the expected JSON ({})", file.string(), e.what()));
  }
}

template <class T>
std::vector<T> case_column(const h5::Group& root, const std::string& path, const std::filesystem::path& file) {
  if (!root.exists(path)) throw InputError(fmt::format("{}: missing dataset /{}", file.string(), path));
  return h5::read_column<T>(root, path);
}

}  // namespace

void TrainingSet::add(const TrainingSample& s) {
  features.insert(features.end(), s.features.begin(), s.features.end());
  outputs.insert(outputs.end(), {s.steer_rad, s.brake_n});
  output_scales.insert(output_scales.end(), {s.scales.steer_rad, s.scales.brake_n});
  demand.push_back(s.demand);
  push_brake_n.push_back(s.push_brake_n);
  case_index.push_back(s.case_index);
  heldout.push_back(s.heldout ? 1 : 0);
  time_s.push_back(s.time_s);
  iteration.push_back(s.iteration);
  source.push_back(static_cast<std::uint8_t>(s.source));
  weight.push_back(s.weight);
}

void append_training_set(TrainingSet& set, const TrainingSet& more, std::size_t k) {
  if (k == 0) throw InputError("append_training_set: the sets appended count from 1");
  const std::uint64_t offset = k * appended_case_stride;
  const auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
  append(set.features, more.features);
  append(set.outputs, more.outputs);
  append(set.output_scales, more.output_scales);
  append(set.demand, more.demand);
  append(set.push_brake_n, more.push_brake_n);
  for (std::uint64_t c : more.case_index) set.case_index.push_back(offset + c);
  append(set.heldout, more.heldout);
  append(set.time_s, more.time_s);
  append(set.iteration, more.iteration);
  append(set.source, more.source);
  append(set.weight, more.weight);
  for (std::uint64_t c : more.cases) set.cases.push_back(offset + c);
  append(set.case_side, more.case_side);
  append(set.case_heldout, more.case_heldout);
  const auto join = [](std::string& a, const std::string& b) {
    if (a != b) a += " + " + b;
  };
  join(set.source_file, more.source_file);
  join(set.source_grid_name, more.source_grid_name);
  join(set.source_swerve_commit, more.source_swerve_commit);
  set.source_case_count += more.source_case_count;
}

std::vector<std::uint8_t> heldout_split(std::span<const std::uint64_t> cases, double fraction, std::uint64_t seed) {
  if (!(fraction >= 0.0 && fraction < 1.0))
    throw InputError(fmt::format("held-out fraction {} is not in [0, 1)", fraction));
  const std::size_t n = cases.size();
  std::size_t k = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(n)));
  if (fraction > 0.0 && n >= 2) k = std::clamp<std::size_t>(k, 1, n - 1);
  if (n < 2) k = 0;
  // Rank cases by a hash of (seed, case index): the split is a property of
  // each case, not of the list it arrives in.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto key = [&](std::size_t i) { return mix64(mix64(seed ^ 0x4E1D0u) ^ cases[i]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : cases[a] < cases[b];
  });
  std::vector<std::uint8_t> held(n, 0);
  for (std::size_t i = 0; i < k; ++i) held[order[i]] = 1;
  return held;
}

Side solution_side(std::span<const double> y_m, double lane_centre_y_m) {
  double extreme = 0.0;
  for (double y : y_m) {
    if (std::fabs(y - lane_centre_y_m) > std::fabs(extreme)) extreme = y - lane_centre_y_m;
  }
  return extreme >= 0.0 ? Side::left : Side::right;
}

TrainingSet extract_training_set(const std::filesystem::path& file, const TrainingOptions& options) {
  if (!(options.sample_interval_s > 0.0)) throw InputError("sample interval must be > 0");
  const h5::File f = h5::File::open_read(file);
  const DatasetRoot root = read_dataset_root(f);
  if (!f.root().exists("summary")) throw InputError(fmt::format("{}: no /summary table", file.string()));
  const h5::Table summary = h5::read_table(f.root(), "summary");
  const DatasetVehicle dv = parse_vehicle(root.vehicle_json, file);
  const SettleThresholds settle = parse_settle(root.settings_json, file);

  const auto& index = summary_column<std::uint64_t>(summary, "case_index", file);
  const auto& success = summary_column<std::uint8_t>(summary, "success", file);

  TrainingSet set;
  set.options = options;
  set.source_file = file.string();
  set.source_grid_name = root.header.grid_name;
  set.source_swerve_commit = root.swerve_commit;
  set.source_case_count = summary.rows();
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    if (success[r]) set.cases.push_back(index[r]);
  }
  if (set.cases.empty()) {
    throw InputError(
        fmt::format("{}: no successful case among its {} (nothing to learn from)", file.string(), summary.rows()));
  }
  set.case_heldout = heldout_split(set.cases, options.heldout_fraction, options.seed);

  std::size_t c = 0;
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    if (!success[r]) continue;
    const bool held = set.case_heldout[c++] != 0;
    const Scenario sc = summary_case(summary, r, file).scenario();
    const TyreParams& tyre = dv.tyre[static_cast<int>(sc.surface)];
    const double mu = tyre.D;

    const std::string g = "cases/" + case_group_name(index[r]) + "/trajectory/";
    const auto t = case_column<double>(f.root(), g + "t_s", file);
    const auto x = case_column<double>(f.root(), g + "x_m", file);
    const auto y = case_column<double>(f.root(), g + "y_m", file);
    const auto psi = case_column<double>(f.root(), g + "psi_rad", file);
    const auto vx = case_column<double>(f.root(), g + "vx_mps", file);
    const auto vy = case_column<double>(f.root(), g + "vy_mps", file);
    const auto r_col = case_column<double>(f.root(), g + "r_radps", file);
    const auto steer = case_column<double>(f.root(), g + "steer_rad", file);
    const auto brake = case_column<double>(f.root(), g + "brake_n", file);
    const std::size_t n = t.size();
    for (const auto* col : {&x, &y, &psi, &vx, &vy, &r_col, &steer, &brake}) {
      if (col->size() != n) throw InputError(fmt::format("{}: /{} columns differ in length", file.string(), g));
    }
    if (n == 0) continue;

    const double lane_y = ego_lane_centre_y_m(sc.road);
    const Side side = solution_side(y, lane_y);
    set.case_side.push_back(side == Side::left ? 0 : 1);

    // Last instant that is not yet "stopped, or passed and settled": from
    // then on the car is at rest, or beyond the obstacle and inside the
    // settle thresholds, for good.
    std::vector<Features> feats(n);
    std::size_t last_unsettled = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const State s{x[i], y[i], psi[i], vx[i], vy[i], r_col[i]};
      feats[i] = features(s, sense_obstacle(sc, dv.vehicle, t[i]), sc.road, dv.vehicle, tyre, side);
      const bool stopped = vx[i] < stopped_speed_mps;
      const bool settled = stopped || (feats[i][0] < 0.0 && std::fabs(feats[i][2]) <= settle.offset_m &&
                                       std::fabs(feats[i][4]) <= settle.lateral_speed_mps);
      if (!settled) last_unsettled = i;
    }
    std::vector<double> turn(n);
    constexpr std::size_t turn_column = feature_index("turn_ratio");
    for (std::size_t i = 0; i < n; ++i) turn[i] = feats[i][turn_column];
    const PushLabels push = next_push_labels(turn, brake, demand_limit(mu));
    const double t_end = t[last_unsettled] + options.settled_tail_s;
    double next_t = t[0];
    for (std::size_t i = 0; i < n && t[i] <= t_end + 1e-9; ++i) {
      if (t[i] + 1e-9 < next_t) continue;
      next_t += options.sample_interval_s;
      TrainingSample sample;
      sample.features = feats[i];
      sample.steer_rad = side_sign(side) * steer[i];
      sample.brake_n = brake[i];
      sample.demand = push.demand[i];
      sample.push_brake_n = push.brake_n[i];
      sample.scales = output_scales(vx[i], mu, dv.slip_90_rad[static_cast<int>(sc.surface)], dv.vehicle);
      sample.case_index = index[r];
      sample.heldout = held;
      sample.time_s = t[i];
      set.add(sample);
    }
  }
  return set;
}

bool is_training_set_file(const std::filesystem::path& file) {
  const h5::File f = h5::File::open_read(file);
  return f.root().has_attr("schema") && f.root().attr<std::string>("schema") == training_set_schema_name;
}

namespace {
std::vector<std::string> strings(std::span<const std::string_view> v) { return {v.begin(), v.end()}; }
}  // namespace

void write_training_set(const std::filesystem::path& file, const TrainingSet& s) {
  h5::File f = h5::File::create(file);
  {
    const h5::Group& r = f.root();
    write_file_origin(r, {training_set_schema_name, training_set_schema_version, {}, {}, std::nullopt});
    const auto fn = strings(feature_names), fu = strings(feature_units), on = strings(output_names),
               ou = strings(output_units);
    r.set_attr("feature_names", std::span<const std::string>(fn));
    r.set_attr("feature_units", std::span<const std::string>(fu));
    r.set_attr("output_names", std::span<const std::string>(on));
    r.set_attr("output_units", std::span<const std::string>(ou));
    r.set_attr("side_rule", side_rule_text);
    r.set_attr("source_file", s.source_file);
    r.set_attr("source_grid_name", s.source_grid_name);
    r.set_attr("source_swerve_commit", s.source_swerve_commit);
    r.set_attr("source_case_count", s.source_case_count);
    r.set_attr("sample_interval_s", s.options.sample_interval_s);
    r.set_attr("settled_tail_s", s.options.settled_tail_s);
    r.set_attr("heldout_fraction", s.options.heldout_fraction);
    r.set_attr("seed", static_cast<std::int64_t>(s.options.seed));
    const h5::Storage big{s.count() > 4096, 0};
    auto feats =
        h5::write_matrix(r, "features", s.features, s.count(), feature_count, "1",
                         "side-normalised features, one row per sample; columns and units in @columns/@units", big);
    feats.set_attr("columns", std::span<const std::string>(fn));
    feats.set_attr("units", std::span<const std::string>(fu));
    auto outs =
        h5::write_matrix(r, "outputs", s.outputs, s.count(), output_count, "1",
                         "side-normalised outputs (steer towards the evasion side, brake), one row per sample", big);
    outs.set_attr("columns", std::span<const std::string>(on));
    outs.set_attr("units", std::span<const std::string>(ou));
    auto scales = h5::write_matrix(r, "output_scales", s.output_scales, s.count(), output_count, "1",
                                   "per sample, what steer_fraction and brake_fraction are fractions of: L mu g / v^2 "
                                   "(capped at 15 deg) and mu m g (fuzzy/controller/features.hpp output_scales)",
                                   big);
    const std::vector<std::string> scale_units{"rad", "N"};
    scales.set_attr("columns", std::span<const std::string>(on));
    scales.set_attr("units", std::span<const std::string>(scale_units));
    h5::write_column(r, "demand", s.demand, "1",
                     "the lateral acceleration over mu g the sample's plan reaches in its next push (side-normalised; "
                     "fuzzy/learn/demand_label.hpp): the labels structure's label",
                     big);
    h5::write_column(r, "push_brake_n", s.push_brake_n, "N",
                     "the mean brake force of the sample's plan over the same push: the labels structure's brake label",
                     big);
    h5::write_column(r, "case_index", s.case_index, "1", "case of the sample (its /cases/NNNNNN in the source dataset)",
                     big);
    h5::write_column(r, "heldout", s.heldout, "1", "1: the sample's case is held back from training", big);
    h5::write_column(r, "time_s", s.time_s, "s", "time of the sample in its case (bookkeeping, not a feature)", big);
    h5::write_column(r, "iteration", s.iteration, "1",
                     "0: sampled from the source dataset; k: labelled by DAgger iteration k", big);
    h5::write_column(r, "source", s.source, "1",
                     "0: a point of an optimal trajectory; 1: a state a controller visited, solved again from there",
                     big);
    h5::write_column(r, "weight", s.weight, "1", "how much the sample counts in a weighted fit (1: a trajectory point)",
                     big);
    const h5::Group cases = r.create_group("cases");
    h5::write_column(cases, "case_index", s.cases, "1", "successful cases of the source dataset");
    h5::write_column(cases, "side", s.case_side, "1", "0: the solution evades left, 1: right (mirrored)");
    h5::write_column(cases, "heldout", s.case_heldout, "1", "1: held back from training");
  }
  f.close();
}

TrainingSet read_training_set(const std::filesystem::path& file) {
  const h5::File f = h5::File::open_read(file);
  const h5::Group& r = f.root();
  if (!r.has_attr("schema") || r.attr<std::string>("schema") != training_set_schema_name)
    throw InputError(fmt::format("{}: not a swerve training set (no schema attribute '{}')", file.string(),
                                 training_set_schema_name));
  if (r.attr<std::int64_t>("schema_version") != training_set_schema_version)
    throw InputError(fmt::format("{}: training set schema version {} (this swerve reads {})", file.string(),
                                 r.attr<std::int64_t>("schema_version"), training_set_schema_version));
  if (r.attr<std::vector<std::string>>("feature_names") != strings(feature_names))
    throw InputError(
        fmt::format("{}: its features are not this swerve's ({})", file.string(), fmt::join(feature_names, " ")));
  TrainingSet s;
  const auto feats = h5::read_matrix<double>(r, "features");
  const auto outs = h5::read_matrix<double>(r, "outputs");
  s.features = feats.values;
  s.outputs = outs.values;
  const auto scales = h5::read_matrix<double>(r, "output_scales");
  s.output_scales = scales.values;
  s.demand = h5::read_column<double>(r, "demand");
  s.push_brake_n = h5::read_column<double>(r, "push_brake_n");
  s.case_index = h5::read_column<std::uint64_t>(r, "case_index");
  s.heldout = h5::read_column<std::uint8_t>(r, "heldout");
  s.time_s = h5::read_column<double>(r, "time_s");
  s.iteration = h5::read_column<std::uint64_t>(r, "iteration");
  s.source = h5::read_column<std::uint8_t>(r, "source");
  s.weight = h5::read_column<double>(r, "weight");
  s.cases = h5::read_column<std::uint64_t>(r, "cases/case_index");
  s.case_side = h5::read_column<std::uint8_t>(r, "cases/side");
  s.case_heldout = h5::read_column<std::uint8_t>(r, "cases/heldout");
  const std::size_t n = s.case_index.size();
  if (feats.cols != feature_count || outs.cols != output_count || feats.rows != n || outs.rows != n ||
      scales.cols != output_count || scales.rows != n || s.demand.size() != n || s.push_brake_n.size() != n ||
      s.heldout.size() != n || s.time_s.size() != n || s.iteration.size() != n || s.source.size() != n ||
      s.weight.size() != n || s.case_side.size() != s.cases.size() || s.case_heldout.size() != s.cases.size())
    throw InputError(fmt::format("{}: training set arrays have inconsistent shapes", file.string()));
  s.source_file = r.attr<std::string>("source_file");
  s.source_grid_name = r.attr<std::string>("source_grid_name");
  s.source_swerve_commit = r.attr<std::string>("source_swerve_commit");
  s.source_case_count = static_cast<std::uint64_t>(r.attr<std::int64_t>("source_case_count"));
  s.options.sample_interval_s = r.attr<double>("sample_interval_s");
  s.options.settled_tail_s = r.attr<double>("settled_tail_s");
  s.options.heldout_fraction = r.attr<double>("heldout_fraction");
  s.options.seed = static_cast<std::uint64_t>(r.attr<std::int64_t>("seed"));
  return s;
}

}  // namespace swerve::fuzzy
