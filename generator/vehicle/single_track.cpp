#include "generator/vehicle/single_track.hpp"

namespace swerve {

ModelParams resolve_model_params(const VehicleConfig& cfg, Surface surface, double initial_speed_mps) {
  const VehicleParams& v = cfg.vehicle;
  ModelParams p{};
  p.mass_kg = v.mass_kg;
  p.yaw_inertia_kgm2 = v.yaw_inertia_kgm2;
  p.a_m = v.cg_to_front_axle_m;
  p.b_m = v.cg_to_rear_axle_m;
  p.cg_height_m = v.cg_height_m;
  p.gravity_mps2 = v.gravity_mps2;
  p.half_track_m = 0.5 * v.track_width_m;
  p.roll_stiffness_front_share = v.roll_stiffness_front_share;
  p.tyre_load_sensitivity = v.tyre_load_sensitivity;
  p.nominal_wheel_load_n = 0.25 * v.mass_kg * v.gravity_mps2;
  p.aero_n_per_mps2 = 0.5 * v.air_density_kgpm3 * v.frontal_area_m2 * v.drag_coefficient;
  p.fr0 = v.rolling_fr0;
  p.fr1 = v.rolling_fr1;
  p.fr4 = v.rolling_fr4;
  p.brake_front_share = v.brake_front_share;
  p.static_loads = static_axle_loads(v, cfg.switches);
  p.tyre = cfg.surfaces.tyre(surface, cfg.switches);
  p.switches = cfg.switches;
  p.drive_force_n = v.mass_kg * v.gravity_mps2 * rolling_coefficient(initial_speed_mps, p) +
                    p.aero_n_per_mps2 * initial_speed_mps * initial_speed_mps;
  return p;
}

}  // namespace swerve
