#include "generator/replay/sensing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "generator/geometry/road.hpp"
#include "generator/replay/sensing_table.hpp"
#include "generator/util/error.hpp"

namespace swerve {

SensedObstacle sense_obstacle(const Scenario& scenario, const VehicleParams& vehicle, double t_s) {
  if (!scenario.obstacle) return {};
  const Obstacle& o = *scenario.obstacle;
  const Rect r = obstacle_rect(o, vehicle, scenario.road, t_s);
  const double speed_mps = obstacle_speed_mps(o, t_s);
  return {true,      r.centre_x_m - r.half_length_m,      r.centre_y_m, 2.0 * r.half_width_m, 2.0 * r.half_length_m,
          speed_mps, speed_mps > 0.0 ? o.decel_mps2 : 0.0};
}

void validate(const SensingSettings& s) {
  SensingSettings copy = s;
  visit_sensing_settings(copy, RangeCheck{});
}

void validate(const SensingRandomisation& r) {
  if (!(r.friction_bias_max >= 0.0 && r.friction_bias_max < 1.0))
    throw InputError(fmt::format("--dagger-friction-bias-max: must be in [0, 1) (got {:g})", r.friction_bias_max));
  if (!(r.noise_max >= 0.0 && r.noise_max <= 100.0))
    throw InputError(fmt::format("--dagger-noise-max: must be between 0 and 100 (got {:g})", r.noise_max));
  if (!(r.latency_max_s >= 0.0 && r.latency_max_s <= 2.0))
    throw InputError(fmt::format("--dagger-latency-max-s: must be between 0 and 2 s (got {:g})", r.latency_max_s));
  if (!(r.lead_decel_share >= 0.0 && r.lead_decel_share <= 1.0))
    throw InputError(fmt::format("--dagger-lead-decel-share: must be in [0, 1] (got {:g})", r.lead_decel_share));
}

VehicleConfig believed_vehicle(const VehicleConfig& truth, const SensingSettings& s) {
  VehicleConfig b = truth;
  const SurfaceTable nominal;
  const auto believe = [&](TyreParams& t, const TyreParams& shape) {
    if (s.nominal_tyres) {
      t.B = shape.B;
      t.C = shape.C;
      t.E = shape.E;
    }
    t.D *= 1.0 + s.friction_bias;
  };
  believe(b.surfaces.dry, nominal.dry);
  believe(b.surfaces.wet, nominal.wet);
  believe(b.surfaces.snow, nominal.snow);
  believe(b.surfaces.ice, nominal.ice);
  if (s.nominal_tyres) b.surfaces.wet_thesis_c = nominal.wet_thesis_c;
  return b;
}

SensedObstacle ObstacleSensor::sense(const Scenario& sc, const VehicleParams& v, double t_s) {
  SensedObstacle o = sense_obstacle(sc, v, std::max(0.0, t_s - s_.obstacle_latency_s));
  if (!o.present) return o;
  if (s_.obstacle_noise > 0.0) {
    const double k = s_.obstacle_noise;
    o.rear_x_m += k * s_.obstacle_sigmas.x_m * gaussian_();
    o.centre_y_m += k * s_.obstacle_sigmas.y_m * gaussian_();
    o.speed_mps = std::max(0.0, o.speed_mps + k * s_.obstacle_sigmas.speed_mps * gaussian_());
  }
  if (s_.estimate_lead_decel) {
    // The differentiated sensed speed through a first-order low-pass,
    // stepped exactly over the interval since the last sample.
    if (started_ && t_s > last_t_s_) {
      const double dt = t_s - last_t_s_;
      const double raw = (last_speed_mps_ - o.speed_mps) / dt;
      decel_mps2_ = raw + (decel_mps2_ - raw) * std::exp(-dt / s_.decel_filter_time_constant_s);
    }
    started_ = true;
    last_t_s_ = t_s;
    last_speed_mps_ = o.speed_mps;
    o.decel_mps2 = o.speed_mps > 0.0 ? std::max(0.0, decel_mps2_) : 0.0;
  }
  return o;
}

}  // namespace swerve
