#pragma once
// Vehicle, tyre and model-switch parameters: plain data. Defaults are the
// Audi TT of the thesis (tables 2.1-2.4) with the corrections of docs/method.md §3.3; a TOML
// file can override any field (generator/io/vehicle_toml.hpp).
#include <array>
#include <string>
#include <string_view>

#include "generator/util/units.hpp"

namespace swerve {

struct VehicleParams {
  double mass_kg = 1648.0;
  double gravity_mps2 = 9.81;  // the thesis uses 9.8
  double yaw_inertia_kgm2 = 2452.0;
  double cg_to_front_axle_m = 1.04;
  double cg_to_rear_axle_m = 1.42;
  double cg_height_m = 0.75;
  double cg_to_pressure_centre_m = 0.75;
  double track_width_m = 1.55;
  double wheel_radius_m = 0.33;
  double drag_coefficient = 0.30;
  double air_density_kgpm3 = 1.24;
  double frontal_area_m2 = 2.09;
  // Rolling resistance f_R(V) = fr0 + fr1 (V/100) + fr4 (V/100)^4 with V in km/h.
  double rolling_fr0 = 9.91e-3;
  double rolling_fr1 = 1.95e-5;
  double rolling_fr4 = 1.76e-9;
  double brake_front_share = 2.0 / 3.0;
  // Body outline: 4.18 m x 1.83 m, placed on the CG by the axle distances plus overhangs.
  double front_overhang_m = 0.90;
  double rear_overhang_m = 0.82;
  double body_width_m = 1.83;
  // Double-track model only (docs/double-track.md). The share of the total
  // roll stiffness on the front axle decides how the lateral load transfer
  // m a_y h / t splits between the axles: 0.59 is the springs and anti-roll
  // bars of CommonRoad's vehicle 2, a BMW 320i (K_sf T_f^2 / 2 + |K_tsf| over
  // both axles; docs/double-track.md).
  double roll_stiffness_front_share = 0.59;
  // Tyre load sensitivity of the peak friction, D(Fz) = D (1 + s (Fz - Fz0) / Fz0)
  // with Fz0 the car's mean static wheel load: s = p_Dy2 / p_Dy1 of the MF-Tyre
  // set of the same car's multi-body model (-0.18033 / 1.0489). Negative: a
  // loaded tyre grips less per newton, so load transfer costs grip.
  double tyre_load_sensitivity = -0.17192;

  double wheelbase_m() const { return cg_to_front_axle_m + cg_to_rear_axle_m; }
  double body_length_m() const { return cg_to_front_axle_m + front_overhang_m + cg_to_rear_axle_m + rear_overhang_m; }
  // Distance from the CG forward to the front bumper (the gap is measured from it).
  double cg_to_front_bumper_m() const { return cg_to_front_axle_m + front_overhang_m; }
  double cg_to_rear_bumper_m() const { return cg_to_rear_axle_m + rear_overhang_m; }
};

// Pacejka magic-formula coefficients (lateral, no shifts); D is the peak friction coefficient.
struct TyreParams {
  double B = 10.0;
  double C = 1.9;
  double D = 1.0;
  double E = 0.97;
};

enum class Surface { dry, wet, snow, ice };
inline constexpr std::array<Surface, 4> all_surfaces{Surface::dry, Surface::wet, Surface::snow, Surface::ice};

std::string_view to_string(Surface s);
// Throws InputError naming `where` when the name is not a surface.
Surface parse_surface(std::string_view name, std::string_view where);

// The corrections to the thesis (docs/method.md §3.3), each a switch so the thesis's own variant stays runnable.
struct ModelSwitches {
  bool corrected_static_loads = true;  // thesis eqs. 2.17-2.18 swap a and b
  bool load_transfer = true;           // longitudinal transfer m a_x h / L
  bool friction_ellipse = true;        // |Fx| <= D Fz, lateral scaled by sqrt(1 - (Fx/DFz)^2)
  bool drive_release = true;           // drive force released while braking
  bool wet_published_c = true;         // wet C = 2.3 (published) instead of the thesis's 1.3
  // Double-track model only: lateral transfer between the left and right
  // wheels through the roll stiffnesses (off, with a zero track and no load
  // sensitivity, the model reduces to the single-track model).
  bool lateral_load_transfer = true;
  // The thesis's own variant: every correction off (the thesis has no double-track model).
  static ModelSwitches thesis() { return {false, false, false, false, false, true}; }
};

// Tyre coefficients of each surface; per-surface overrides live in SurfaceTable.
struct SurfaceTable {
  TyreParams dry{10.0, 1.9, 1.0, 0.97};
  TyreParams wet{12.0, 2.3, 0.82, 1.0};
  double wet_thesis_c = 1.3;
  TyreParams snow{5.0, 2.0, 0.3, 1.0};
  TyreParams ice{4.0, 2.0, 0.1, 1.0};

  TyreParams tyre(Surface s, const ModelSwitches& sw) const;
};

struct ActuatorLimits {
  double steer_max_rad = 15.0 * rad_per_deg;         // road-wheel angle
  double steer_rate_max_radps = 40.0 * rad_per_deg;  // road-wheel rate
  // <= 0 means "ideal ABS": large enough for both axles to reach their friction caps
  // under the brake split (see resolved_brake_max_n).
  double brake_max_n = 0.0;
  double delay_s = 0.0;  // pure delay on both actuators (reaction time, actuator dead time)
  // First-order lags after the delay, 0 = ideal. A hydraulic brake builds its
  // pressure over 100-300 ms (time constant ~ a third of the rise time); an
  // electric steering actuator follows with a bandwidth of a few hertz
  // (bandwidth 1 / (2 pi tau)).
  double brake_time_constant_s = 0.0;
  double steer_time_constant_s = 0.0;
};

struct AxleLoads {
  double front_n;
  double rear_n;
};
AxleLoads static_axle_loads(const VehicleParams& v, const ModelSwitches& sw);

// F_B,max in newtons: the configured cap or, when none is set, the least force at
// which both axles reach their friction caps D Fz under the brake split, at the
// static loads and (with load transfer) at the loads of a D g stop: the ideal ABS.
double resolved_brake_max_n(const ActuatorLimits& a, const VehicleParams& v, const ModelSwitches& sw,
                            double peak_friction);

// Everything a vehicle simulation is configured by, as one plain value.
struct VehicleConfig {
  VehicleParams vehicle;
  SurfaceTable surfaces;
  ModelSwitches switches;
  ActuatorLimits actuators;
};

}  // namespace swerve
