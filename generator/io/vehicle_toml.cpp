#include "generator/io/vehicle_toml.hpp"

#include <fmt/format.h>

#include "generator/util/units.hpp"

namespace swerve {

namespace {

// The ranges below are those of road vehicles, from a small car to a loaded
// truck, and of their tyres. They are not taste: far outside them the model is
// stiffer than any step swerve integrates at (a yaw inertia of 1 kg m^2, a
// tyre with B = 10^6) and the run ends in NaN (found by fuzz/fuzz_vehicle).
NumberCheck between(double lo, double hi) { return NumberCheck::between(lo, hi); }

// A tyre set is given whole: mixing a user's B with a default C makes a curve nobody measured.
void read_tyre(TomlSection& s, TyreParams& t) {
  for (const char* k : {"B", "C", "D", "E"})
    if (!s.has(k)) s.fail(k, "missing (a tyre set needs all of B, C, D and E)");
  s.read("B", t.B, between(0.5, 50.0));
  s.read("C", t.C, between(0.5, 5.0));
  s.read("D", t.D, NumberCheck{0.0, 2.0, true});
  s.read("E", t.E, NumberCheck::between(-10.0, 1.0));
  s.finish();
}

void read_vehicle(TomlSection& s, VehicleParams& v) {
  s.read("mass_kg", v.mass_kg, between(100.0, 50000.0));
  s.read("gravity_mps2", v.gravity_mps2, between(1.0, 30.0));
  s.read("yaw_inertia_kgm2", v.yaw_inertia_kgm2, between(10.0, 1e6));
  s.read("cg_to_front_axle_m", v.cg_to_front_axle_m, between(0.1, 10.0));
  s.read("cg_to_rear_axle_m", v.cg_to_rear_axle_m, between(0.1, 10.0));
  s.read("cg_height_m", v.cg_height_m, between(0.0, 5.0));
  s.read("cg_to_pressure_centre_m", v.cg_to_pressure_centre_m, between(0.0, 10.0));
  s.read("track_width_m", v.track_width_m, between(0.5, 5.0));
  s.read("wheel_radius_m", v.wheel_radius_m, between(0.1, 2.0));
  s.read("drag_coefficient", v.drag_coefficient, between(0.0, 3.0));
  s.read("air_density_kgpm3", v.air_density_kgpm3, between(0.0, 3.0));
  s.read("frontal_area_m2", v.frontal_area_m2, between(0.0, 20.0));
  s.read("rolling_fr0", v.rolling_fr0, between(0.0, 0.1));
  s.read("rolling_fr1", v.rolling_fr1, between(0.0, 0.01));
  s.read("rolling_fr4", v.rolling_fr4, between(0.0, 1e-4));
  s.read("brake_front_share", v.brake_front_share, NumberCheck{0.0, 1.0, true});
  if (v.brake_front_share >= 1.0) s.fail("brake_front_share", "must be below 1 (the rear axle brakes too)");
  s.read("front_overhang_m", v.front_overhang_m, between(0.0, 10.0));
  s.read("rear_overhang_m", v.rear_overhang_m, between(0.0, 10.0));
  s.read("body_width_m", v.body_width_m, between(0.5, 5.0));
  s.read("roll_stiffness_front_share", v.roll_stiffness_front_share, NumberCheck::between(0.0, 1.0));
  // Published load sensitivities of the peak friction lie between about -0.3
  // and 0; a positive one (grip growing faster than the load) no tyre shows.
  s.read("tyre_load_sensitivity", v.tyre_load_sensitivity, NumberCheck::between(-0.9, 0.0));
  // The yaw inertia against m a b (the dynamic index, about 1 for cars): far
  // from it the yaw mode is too fast or too slow for any real vehicle.
  const double index = v.yaw_inertia_kgm2 / (v.mass_kg * v.cg_to_front_axle_m * v.cg_to_rear_axle_m);
  if (!(index >= 0.2 && index <= 5.0))
    s.fail(s.has("yaw_inertia_kgm2") ? "yaw_inertia_kgm2" : "mass_kg",
           fmt::format("yaw_inertia_kgm2 / (mass_kg x cg_to_front_axle_m x cg_to_rear_axle_m) is {:.3g}, outside "
                       "0.2-5 (about 1 for road vehicles)",
                       index));
  s.finish();
}

void read_switches(TomlSection& s, ModelSwitches& sw) {
  s.read("corrected_static_loads", sw.corrected_static_loads);
  s.read("load_transfer", sw.load_transfer);
  s.read("friction_ellipse", sw.friction_ellipse);
  s.read("drive_release", sw.drive_release);
  s.read("wet_published_c", sw.wet_published_c);
  s.read("lateral_load_transfer", sw.lateral_load_transfer);
  s.finish();
}

void read_actuators(TomlSection& s, ActuatorLimits& a) {
  constexpr double deg = rad_per_deg;
  double steer_max_deg = a.steer_max_rad / deg, rate_deg = a.steer_rate_max_radps / deg;
  s.read("steer_max_deg", steer_max_deg, NumberCheck{0.0, 60.0, true});
  s.read("steer_rate_max_degps", rate_deg, NumberCheck{0.0, 1000.0, true});
  s.read("brake_max_n", a.brake_max_n, between(0.0, 1e6));
  s.read("delay_s", a.delay_s, NumberCheck::between(0.0, 5.0));
  s.read("brake_time_constant_s", a.brake_time_constant_s, NumberCheck::between(0.0, 2.0));
  s.read("steer_time_constant_s", a.steer_time_constant_s, NumberCheck::between(0.0, 2.0));
  a.steer_max_rad = steer_max_deg * deg;
  a.steer_rate_max_radps = rate_deg * deg;
  s.finish();
}

}  // namespace

void read_vehicle_sections(TomlSection& root, VehicleConfig& cfg) {
  if (auto s = root.section("vehicle")) read_vehicle(*s, cfg.vehicle);
  if (auto tyres = root.section("tyres")) {
    if (auto s = tyres->section("dry")) read_tyre(*s, cfg.surfaces.dry);
    if (auto s = tyres->section("wet")) read_tyre(*s, cfg.surfaces.wet);
    if (auto s = tyres->section("snow")) read_tyre(*s, cfg.surfaces.snow);
    if (auto s = tyres->section("ice")) read_tyre(*s, cfg.surfaces.ice);
    tyres->read("wet_thesis_c", cfg.surfaces.wet_thesis_c, between(0.5, 5.0));
    tyres->finish();
  }
  if (auto s = root.section("switches")) read_switches(*s, cfg.switches);
  if (auto s = root.section("actuators")) read_actuators(*s, cfg.actuators);
}

namespace {

void apply_vehicle_document(const toml::table& doc, const std::string& file, VehicleConfig& cfg) {
  TomlSection root(doc, "", file);
  read_vehicle_sections(root, cfg);
  root.finish();
}

}  // namespace

void apply_vehicle_file(const std::string& path, VehicleConfig& cfg) {
  apply_vehicle_document(parse_toml_file(path), path, cfg);
}

void apply_vehicle_text(std::string_view text, const std::string& file, VehicleConfig& cfg) {
  apply_vehicle_document(parse_toml_text(text, file), file, cfg);
}

VehicleConfig load_vehicle_file(const std::string& path) {
  VehicleConfig cfg;
  apply_vehicle_file(path, cfg);
  return cfg;
}

}  // namespace swerve
