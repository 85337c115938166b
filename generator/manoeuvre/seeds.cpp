#include "generator/manoeuvre/seeds.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swerve {

double out_and_back(double u) {
  const double s = std::sin(4.0 * std::numbers::pi * u);
  return u < 0.5 ? s : -s;
}

std::vector<double> manoeuvre_seeds(const EncodingSettings& e, double friction_steer_rad, PassSide pass_side) {
  const GeneLayout g = gene_layout(e);
  const double collision = e.collision_time_s / e.horizon_s;  // P, a fraction of T; inf if none
  const double reach = std::isfinite(collision) ? std::clamp(collision, 0.02, 0.5) : 0.25;
  const double side = side_sign(pass_side);

  // Window ends (multiples of the collision time), steer amplitudes (of the
  // friction-limited angle) and brake levels (of the brake cap): the search
  // learns which suits the case; these only give it the right shape to start.
  // Longer windows throughout (a gentler return) solve fewer band cases; a
  // fourth at 4.4 x P, for the long return on snow at speed, solves more
  // (docs/studies/2026-12-22-optimiser-figures.md, "Optimiser figures").
  const double window_multiples[] = {1.8, 2.4, 3.2, 4.4};
  const double amplitudes[] = {0.7, 1.0};
  const double brake_levels[] = {0.0, 0.6};

  std::vector<double> seeds;
  std::vector<double> m(g.count);
  for (double window : window_multiples)
    for (double amplitude : amplitudes)
      for (double brake : brake_levels) {
        m[g.st1] = 0.0;
        m[g.st2] = std::min(0.98, window * reach);
        for (std::size_t k = 0; k < g.sp_count; ++k) {
          const double u = static_cast<double>(k + 1) / static_cast<double>(g.sp_count + 1);
          const double steer = side * amplitude * friction_steer_rad * out_and_back(u);
          m[g.sp_begin + k] = std::clamp(0.5 * (steer / e.steer_max_rad + 1.0), 0.0, 1.0);
        }
        // Brake from the start until the car is alongside the obstacle.
        m[g.bt1] = 0.0;
        m[g.bt2] = 0.0;
        m[g.bt3] = reach;
        m[g.bp1] = brake;
        hold_start_genes(m, e);
        repair(m, e);
        seeds.insert(seeds.end(), m.begin(), m.end());
      }
  return seeds;
}

}  // namespace swerve
