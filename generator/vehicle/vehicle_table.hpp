#pragma once
// Every setting of a vehicle file's (and a grid's) [vehicle], [tyres.*],
// [switches] and [actuators] sections (rows as in generator/util/setting.hpp),
// in the order vehicle_json stores them. The defaults are VehicleConfig{}'s
// (the Audi TT of docs/method.md §3, with the sources there). The ranges are
// those of road vehicles, from a small car to a loaded truck, and of their
// tyres: far outside them the model is stiffer than any step swerve integrates
// at (a yaw inertia of 1 kg m^2, a tyre with B = 10^6) and the run ends in NaN
// (found by fuzz/fuzz_vehicle). Read by generator/io/vehicle_toml (files),
// generator/io/dataset (vehicle_json) and `swerve settings`.
#include <string_view>

#include "generator/util/setting.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

// A walk that only reads walks a copy.
template <class V>
void visit_vehicle_settings(VehicleConfig& c, V&& v) {
  const auto in = NumberCheck::between;
  VehicleParams& p = c.vehicle;
  const auto vehicle = rows_of(v, "vehicle", "vehicle");
  vehicle("mass_kg", "kg", "mass", in(100.0, 50000.0), p.mass_kg);
  vehicle("gravity_mps2", "m/s2", "gravitational acceleration (the thesis uses 9.8)", in(1.0, 30.0), p.gravity_mps2);
  vehicle("yaw_inertia_kgm2", "kg m2", "yaw moment of inertia", in(10.0, 1e6), p.yaw_inertia_kgm2);
  vehicle("cg_to_front_axle_m", "m", "centre of gravity to the front axle (a)", in(0.1, 10.0), p.cg_to_front_axle_m);
  vehicle("cg_to_rear_axle_m", "m", "centre of gravity to the rear axle (b)", in(0.1, 10.0), p.cg_to_rear_axle_m);
  vehicle("cg_height_m", "m", "height of the centre of gravity", in(0.0, 5.0), p.cg_height_m);
  vehicle("cg_to_pressure_centre_m", "m", "centre of gravity to the aerodynamic pressure centre", in(0.0, 10.0),
          p.cg_to_pressure_centre_m);
  vehicle("track_width_m", "m", "track width (double-track model)", in(0.5, 5.0), p.track_width_m);
  vehicle("roll_stiffness_front_share", "",
          "the front axle's share of the roll stiffness, which splits the lateral load transfer (double-track model)",
          in(0.0, 1.0), p.roll_stiffness_front_share);
  vehicle("tyre_load_sensitivity", "",
          "peak friction's load sensitivity s in D (1 + s (Fz - Fz0) / Fz0) (double-track model; published tyres: -0.3 "
          "to 0)",
          in(-0.9, 0.0), p.tyre_load_sensitivity);
  vehicle("wheel_radius_m", "m", "wheel radius", in(0.1, 2.0), p.wheel_radius_m);
  vehicle("drag_coefficient", "", "aerodynamic drag coefficient c_w", in(0.0, 3.0), p.drag_coefficient);
  vehicle("air_density_kgpm3", "kg/m3", "air density", in(0.0, 3.0), p.air_density_kgpm3);
  vehicle("frontal_area_m2", "m2", "frontal area", in(0.0, 20.0), p.frontal_area_m2);
  vehicle("rolling_fr0", "", "rolling resistance f_R(V) = fr0 + fr1 (V/100) + fr4 (V/100)^4, V in km/h: fr0",
          in(0.0, 0.1), p.rolling_fr0);
  vehicle("rolling_fr1", "", "rolling resistance: fr1", in(0.0, 0.01), p.rolling_fr1);
  vehicle("rolling_fr4", "", "rolling resistance: fr4", in(0.0, 1e-4), p.rolling_fr4);
  vehicle("brake_front_share", "", "the front axle's share of the brake force (below 1)", NumberCheck{0.0, 1.0, true},
          p.brake_front_share);
  vehicle("front_overhang_m", "m", "front axle to the front bumper", in(0.0, 10.0), p.front_overhang_m);
  vehicle("rear_overhang_m", "m", "rear axle to the rear bumper", in(0.0, 10.0), p.rear_overhang_m);
  vehicle("body_width_m", "m", "body width", in(0.5, 5.0), p.body_width_m);

  SurfaceTable& t = c.surfaces;
  for (auto [name, set] : {std::pair<std::string_view, TyreParams*>{"tyres.dry", &t.dry},
                           {"tyres.wet", &t.wet},
                           {"tyres.snow", &t.snow},
                           {"tyres.ice", &t.ice}}) {
    const auto tyre = rows_of(v, name, name);
    // A set is given whole (vehicle_toml.cpp): a user's B with a default C makes a curve nobody measured.
    tyre("B", "", "Pacejka stiffness factor B", in(0.5, 50.0), set->B);
    tyre("C", "", "Pacejka shape factor C", in(0.5, 5.0), set->C);
    tyre("D", "", "Pacejka peak factor D: the peak friction coefficient", NumberCheck{0.0, 2.0, true}, set->D);
    tyre("E", "", "Pacejka curvature factor E", in(-10.0, 1.0), set->E);
  }
  const auto tyres = rows_of(v, "tyres", "tyres");
  tyres("wet_thesis_c", "", "wet C with switches.wet_published_c off (the thesis's)", in(0.5, 5.0), t.wet_thesis_c);

  ModelSwitches& w = c.switches;
  const auto switches = rows_of(v, "switches", "switches");
  switches("corrected_static_loads", "", "static axle loads with a and b the right way round (the thesis swaps them)",
           {}, w.corrected_static_loads);
  switches("load_transfer", "", "longitudinal load transfer m a_x h / L", {}, w.load_transfer);
  switches("friction_ellipse", "", "|Fx| <= D Fz, the lateral force scaled by sqrt(1 - (Fx / D Fz)^2)", {},
           w.friction_ellipse);
  switches("drive_release", "", "the drive force released while braking", {}, w.drive_release);
  switches("wet_published_c", "", "wet C as published (tyres.wet.C) rather than the thesis's (tyres.wet_thesis_c)", {},
           w.wet_published_c);
  switches("lateral_load_transfer", "", "lateral load transfer through the roll stiffnesses (double-track model)", {},
           w.lateral_load_transfer);

  ActuatorLimits& a = c.actuators;
  const auto actuators = rows_of(v, "actuators", "actuators");
  v(in_degrees("actuators", "steer_max_deg", "steer_max_rad", "deg", "road-wheel steer limit",
               NumberCheck{0.0, 60.0, true}),
    a.steer_max_rad);
  v(in_degrees("actuators", "steer_rate_max_degps", "steer_rate_max_radps", "deg/s", "road-wheel steer rate limit",
               NumberCheck{0.0, 1000.0, true}),
    a.steer_rate_max_radps);
  actuators("brake_max_n", "N", "brake force cap (0: ideal ABS, both axles at their friction caps)", in(0.0, 1e6),
            a.brake_max_n);
  actuators("delay_s", "s", "pure delay on both actuators (reaction time, dead time)", in(0.0, 5.0), a.delay_s);
  actuators("brake_time_constant_s", "s", "first-order lag of the brake after the delay (0: ideal)", in(0.0, 2.0),
            a.brake_time_constant_s);
  actuators("steer_time_constant_s", "s", "first-order lag of the steer after the delay (0: ideal)", in(0.0, 2.0),
            a.steer_time_constant_s);
}

}  // namespace swerve
