// The settings table (generator/manoeuvre/settings_table.hpp) is the one place
// a setting's key, range, storage and option are written: its rows must be
// unique, and what settings_sections_toml writes must read back as the same
// settings, for the defaults and for settings where every row differs.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <utility>

#include "generator/io/dataset.hpp"
#include "generator/io/toml_reader.hpp"
#include "generator/io/vehicle_toml.hpp"
#include "generator/manoeuvre/settings_table.hpp"
#include "generator/replay/replay_file.hpp"
#include "generator/replay/sensing_table.hpp"
#include "generator/sweep/grid_settings.hpp"
#include "generator/vehicle/vehicle_table.hpp"

using namespace swerve;

namespace {

struct Rows {
  std::set<std::pair<std::string, std::string>> keys, stored;
  std::set<std::string> flags;
  std::size_t rows = 0;
  void add(const SettingInfo& i) {
    ++rows;
    CHECK(keys.emplace(i.section, i.key).second);
    CHECK(stored.emplace(i.group, i.stored).second);
    CHECK(!i.doc.empty());
    if (!i.flag.empty()) CHECK(flags.emplace(i.flag).second);
  }
  template <class T>
  void operator()(const SettingInfo& i, T&) {
    add(i);
  }
  void operator()(const SettingInfo& i, Penalties) { add(i); }
  template <class E>
  void operator()(const SettingInfo& i, Choice<E> c) {
    add(i);
    for (std::string_view name : c.names()) {  // the help names every choice
      INFO(i.key << ": " << name);
      CHECK(i.doc.find(name) != std::string_view::npos);
    }
  }
};

SolveSettings read_back(const std::string& text) {
  const toml::table t = parse_toml_text(text, "written.toml");
  TomlSection root(t, "", "written.toml");
  SolveSettings s;
  read_settings_sections(root, s);
  root.finish();
  return s;
}

// The values (leaves) of a stored JSON object.
std::size_t leaves(const nlohmann::json& j) {
  if (!j.is_object()) return 1;
  std::size_t n = 0;
  for (const nlohmann::json& value : j) n += leaves(value);
  return n;
}

}  // namespace

TEST_CASE("settings table: every row once, its choices named in its help", "[settings]") {
  SolveSettings s;
  Rows rows;
  visit_solve_settings(s, rows);
  // As many rows as the stored JSON has values: nothing stored without a row.
  CHECK(rows.rows == leaves(nlohmann::json::parse(settings_json(s))));
  CHECK_NOTHROW(validate(SolveSettings{}));
  Rows vehicle_rows;
  visit_vehicle_settings(s.vehicle, vehicle_rows);
  CHECK(vehicle_rows.rows == leaves(nlohmann::json::parse(vehicle_json(s.vehicle))));
}

TEST_CASE("settings table: the defaults written as TOML read back the same", "[settings]") {
  const std::string text = settings_sections_toml(SolveSettings{});
  CHECK(settings_json(read_back(text)) == settings_json(SolveSettings{}));
  // The optional rows are commented out, saying what their absence means.
  CHECK(text.find("# horizon_s =   (absent: estimated)") != std::string::npos);
}

TEST_CASE("settings table: settings that differ in every row read back the same", "[settings]") {
  SolveSettings s;
  s.model = Model::double_track;
  ObjectiveSettings& o = s.objective;
  o.kind = ObjectiveKind::thesis;
  o.weight_time = 0.3;
  o.weight_lateral = 0.1;
  o.weight_position = 0.55;
  o.lateral_term = LateralTerm::body_slip;
  o.body_slip_reference_rad = 4.5 * rad_per_deg;
  o.clearance_margin_m = 0.15;
  o.settle_offset_m = 0.4;
  o.settle_lateral_speed_mps = 0.25;
  o.settle_heading_rad = 2.0 * rad_per_deg;
  o.thesis_small_overlap_m2 = 0.7;
  o.thesis_far_off_road_m = 0.6;
  o.thesis_penalties = {2.0, 3.0, 4.0};
  s.horizon_s = 6.5;
  s.steer_points = 4;
  s.steer_shape = SteerShape::thesis_polynomial;
  s.steer_balance = SteerBalance::none;
  s.brake_release_s = 0.3;
  s.steer_amplitude_factor = 2.0;
  s.warm_start = false;
  s.restarts = 2;
  DeSettings& d = s.de;
  d.population = 30;
  d.generations = 90;
  d.weight_f = 0.7;
  d.dither = !d.dither;
  d.weight_f_lo = 0.4;
  d.weight_f_hi = 0.9;
  d.crossover_rate = 0.8;
  d.mutation_rate = 0.05;
  d.death_replacement = 0.1;
  d.stall_generations = 25;
  d.stall_tolerance = 1e-5;
  d.stall_violation_fraction = 0.02;
  d.feasible_generations = 180;
  d.feasible_stall_generations = 45;
  d.max_evaluations = 5000;
  s.search_step_s = 0.002;
  s.step_s = 0.0005;
  s.output_interval_s = 0.02;
  s.search_margins = {0.03, 0.01, 0.2};
  s.reference_candidates = 5;
  s.polish.method = PolishMethod::bobyqa;
  s.polish.max_evaluations = 77;
  s.polish.initial_step = 0.05;
  s.polish.step_s = 0.002;
  s.seed = 12345;
  REQUIRE(settings_json(s) != settings_json(SolveSettings{}));
  const SolveSettings back = read_back(settings_sections_toml(s));
  CHECK(settings_json(back) == settings_json(s));
  // Each row alone: a row whose reader or writer lost its field would leave the default.
  CHECK(back.objective.body_slip_reference_rad == Approx(o.body_slip_reference_rad).epsilon(1e-14));
  CHECK(back.objective.thesis_penalties == o.thesis_penalties);
  CHECK(back.seed == 12345);
  CHECK(!back.warm_start);
}

TEST_CASE("vehicle table: the defaults and a car that differs in every row read back the same", "[settings]") {
  const auto back = [](const VehicleConfig& c) {
    VehicleConfig read;
    apply_vehicle_text(vehicle_sections_toml(c), "written.toml", read);
    return read;
  };
  CHECK(vehicle_json(back(VehicleConfig{})) == vehicle_json(VehicleConfig{}));
  VehicleConfig c;
  VehicleParams& v = c.vehicle;
  for (double* f : {&v.mass_kg,
                    &v.gravity_mps2,
                    &v.yaw_inertia_kgm2,
                    &v.cg_to_front_axle_m,
                    &v.cg_to_rear_axle_m,
                    &v.cg_height_m,
                    &v.cg_to_pressure_centre_m,
                    &v.track_width_m,
                    &v.roll_stiffness_front_share,
                    &v.wheel_radius_m,
                    &v.drag_coefficient,
                    &v.air_density_kgpm3,
                    &v.frontal_area_m2,
                    &v.rolling_fr0,
                    &v.rolling_fr1,
                    &v.rolling_fr4,
                    &v.brake_front_share,
                    &v.front_overhang_m,
                    &v.rear_overhang_m,
                    &v.body_width_m})
    *f *= 0.9;
  v.tyre_load_sensitivity = -0.1;
  for (TyreParams* t : {&c.surfaces.dry, &c.surfaces.wet, &c.surfaces.snow, &c.surfaces.ice}) {
    t->B *= 1.1;
    t->C *= 0.9;
    t->D *= 0.95;
    t->E -= 0.1;
  }
  c.surfaces.wet_thesis_c = 1.4;
  c.switches = ModelSwitches::thesis();
  c.switches.lateral_load_transfer = false;
  c.actuators = {12.0 * rad_per_deg, 30.0 * rad_per_deg, 9000.0, 0.1, 0.05, 0.08};
  REQUIRE(vehicle_json(c) != vehicle_json(VehicleConfig{}));
  const VehicleConfig read = back(c);
  CHECK(vehicle_json(read) == vehicle_json(c));
  CHECK(read.actuators.steer_max_rad == Approx(c.actuators.steer_max_rad).epsilon(1e-14));
  CHECK(read.surfaces.ice.E == c.surfaces.ice.E);
}

TEST_CASE("sensing table: settings that differ in every row read back the same", "[settings]") {
  ClosedLoopSettings loop;
  SensingSettings& k = loop.sensing;
  k.obstacle_noise = 1.5;
  k.obstacle_sigmas = {0.3, 0.2, 0.15};
  k.obstacle_latency_s = 0.1;
  k.friction_bias = -0.2;
  k.nominal_tyres = true;
  k.estimate_lead_decel = true;
  k.decel_filter_time_constant_s = 0.5;
  const toml::table t = parse_toml_text(sensing_section_toml(k), "sensing.toml");
  TomlSection root(t, "", "sensing.toml");
  ClosedLoopSettings back;
  read_sensing_section(root, back.sensing);
  root.finish();
  CHECK(replay_settings_json(back) == replay_settings_json(loop));
  Rows rows;
  visit_sensing_settings(k, rows);
  CHECK(rows.rows == leaves(nlohmann::json::parse(replay_settings_json(loop))["sensing"]));
}

TEST_CASE("swerve settings: its whole output is a grid's settings that read back as the defaults", "[settings]") {
  const SolveSettings d;
  CHECK(settings_json(read_back(settings_sections_toml(d) + vehicle_sections_toml(d.vehicle))) == settings_json(d));
  const toml::table t = parse_toml_text(settings_sections_toml(d) + vehicle_sections_toml(d.vehicle), "all.toml");
  TomlSection root(t, "", "all.toml");
  SolveSettings s;
  read_settings_sections(root, s);
  root.finish();
  CHECK(vehicle_json(s.vehicle) == vehicle_json(d.vehicle));
}

TEST_CASE("settings table: an out-of-range value names its key", "[settings]") {
  SolveSettings s;
  s.steer_points = 30;
  CHECK_THROWS_WITH(validate(s), "solve.steer_points: must be between 1 and 20 (got 30)");
  CHECK_THROWS_WITH(
      read_back("[optimiser]\npopulation = 2\n"),
      Catch::Contains("written.toml:2: key 'optimiser.population': must be between 3 and 100000 (got 2)"));
}
