#include "generator/io/vehicle_toml.hpp"

#include <fmt/format.h>

#include "generator/io/settings_io.hpp"
#include "generator/vehicle/vehicle_table.hpp"

namespace swerve {

void read_vehicle_sections(TomlSection& root, VehicleConfig& cfg) {
  SettingsTomlReader reader(root);
  // A tyre set is given whole: mixing a user's B with a default C makes a curve nobody measured.
  for (const char* surface : {"tyres.dry", "tyres.wet", "tyres.snow", "tyres.ice"})
    if (TomlSection* s = reader.section(surface))
      for (const char* k : {"B", "C", "D", "E"})
        if (!s->has(k)) s->fail(k, "missing (a tyre set needs all of B, C, D and E)");
  visit_vehicle_settings(cfg, reader);
  reader.finish();
  const VehicleParams& v = cfg.vehicle;
  if (TomlSection* s = reader.section("vehicle")) {
    if (v.brake_front_share >= 1.0) s->fail("brake_front_share", "must be below 1 (the rear axle brakes too)");
    // The yaw inertia against m a b (the dynamic index, about 1 for cars): far
    // from it the yaw mode is too fast or too slow for any real vehicle.
    const double index = v.yaw_inertia_kgm2 / (v.mass_kg * v.cg_to_front_axle_m * v.cg_to_rear_axle_m);
    if (!(index >= 0.2 && index <= 5.0))
      s->fail(s->has("yaw_inertia_kgm2") ? "yaw_inertia_kgm2" : "mass_kg",
              fmt::format("yaw_inertia_kgm2 / (mass_kg x cg_to_front_axle_m x cg_to_rear_axle_m) is {:.3g}, outside "
                          "0.2-5 (about 1 for road vehicles)",
                          index));
  }
}

std::string vehicle_sections_toml(const VehicleConfig& cfg) {
  VehicleConfig copy = cfg;
  SettingsTomlWriter writer;
  visit_vehicle_settings(copy, writer);
  return writer.text();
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
