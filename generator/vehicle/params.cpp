#include "generator/vehicle/params.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "generator/util/error.hpp"

namespace swerve {

std::string_view to_string(Surface s) {
  switch (s) {
    case Surface::dry: return "dry";
    case Surface::wet: return "wet";
    case Surface::snow: return "snow";
    case Surface::ice: return "ice";
  }
  return "?";
}

Surface parse_surface(std::string_view name, std::string_view where) {
  for (Surface s : all_surfaces)
    if (name == to_string(s)) return s;
  throw InputError(fmt::format("{}: unknown surface '{}' (expected dry, wet, snow or ice)", where, name));
}

TyreParams SurfaceTable::tyre(Surface s, const ModelSwitches& sw) const {
  switch (s) {
    case Surface::dry: return dry;
    case Surface::wet: {
      TyreParams t = wet;
      if (!sw.wet_published_c) t.C = wet_thesis_c;
      return t;
    }
    case Surface::snow: return snow;
    case Surface::ice: return ice;
  }
  return dry;
}

double resolved_brake_max_n(const ActuatorLimits& a, const VehicleParams& v, const ModelSwitches& sw,
                            double peak_friction) {
  if (a.brake_max_n > 0.0) return a.brake_max_n;
  const AxleLoads s = static_axle_loads(v, sw);
  const double front_share = v.brake_front_share, rear_share = 1.0 - v.brake_front_share;
  double need = std::max(s.front_n / front_share, s.rear_n / rear_share);
  if (sw.load_transfer) {
    const double transfer = v.mass_kg * peak_friction * v.gravity_mps2 * v.cg_height_m / v.wheelbase_m();
    need = std::max({need, (s.front_n + transfer) / front_share, std::max(0.0, s.rear_n - transfer) / rear_share});
  }
  return peak_friction * need;
}

AxleLoads static_axle_loads(const VehicleParams& v, const ModelSwitches& sw) {
  const double weight = v.mass_kg * v.gravity_mps2, L = v.wheelbase_m();
  // The axle nearer the CG carries more; the thesis's eqs. 2.17-2.18 have a and b swapped.
  if (sw.corrected_static_loads) return {weight * v.cg_to_rear_axle_m / L, weight * v.cg_to_front_axle_m / L};
  return {weight * v.cg_to_front_axle_m / L, weight * v.cg_to_rear_axle_m / L};
}

}  // namespace swerve
