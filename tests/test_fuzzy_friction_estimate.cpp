// The controller's friction estimate: a steer on the simulator raises a low
// belief to within the discount of the road's friction on every surface, and
// it never lowers a belief, reads nothing while the car brakes or barely
// steers.
#include <catch2/catch.hpp>

#include <cmath>

#include "fuzzy/controller/friction_estimate.hpp"
#include "generator/sim/simulator.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;

namespace {

// Drive `steer_rad` (and `brake_n`) for 1 s at 25 m/s and feed the estimate
// what exact sensors would report every 10 ms.
double estimate_after(Surface surface, double belief_factor, double steer_rad, double brake_n = 0.0) {
  const VehicleConfig cfg;
  TyreParams believed = cfg.surfaces.tyre(surface, cfg.switches);
  believed.D *= belief_factor;
  fz::FrictionEstimate est(cfg.vehicle, believed);
  Simulator sim(Model::single_track, cfg, surface, 25.0, 1e-3);
  const Input u{steer_rad, brake_n};
  for (int k = 0; k < 1000; ++k) {
    sim.step(u);
    if (sim.steps() % 10 != 0) continue;
    const Forces f = sim.forces();
    est.update(sim.state(), SensedMotion{f.ax_mps2, f.ay_mps2, sim.applied().steer_rad}, brake_n);
  }
  return est.mu();
}

}  // namespace

TEST_CASE("friction estimate: a steer raises a belief 20% low to within 10% of the road's friction",
          "[fuzzy][friction]") {
  const VehicleConfig cfg;
  for (const Surface s : all_surfaces) {
    const double mu = cfg.surfaces.tyre(s, cfg.switches).D;
    // A steer that works the tyres hard on this surface: about the friction-limit angle at 25 m/s.
    const double steer = 2.5 * mu * cfg.vehicle.gravity_mps2 / (25.0 * 25.0) + 0.02;
    INFO(to_string(s));
    const double got = estimate_after(s, 0.8, steer);
    // Within the discount on dry, wet and snow; on ice the drive force that
    // holds the speed takes a share of the rear tyres' friction (the
    // ellipse), which the estimate reads as less friction: low, never high.
    CHECK(got >= (s == Surface::ice ? 0.9 : 0.95) * mu);
    CHECK(got <= mu);
  }
}

TEST_CASE("friction estimate: never lowers a belief, and reads nothing with little slip or braking",
          "[fuzzy][friction]") {
  const VehicleConfig cfg;
  const double mu = cfg.surfaces.tyre(Surface::dry, cfg.switches).D;
  CHECK(estimate_after(Surface::dry, 1.0, 0.03) == mu);         // right: kept
  CHECK(estimate_after(Surface::dry, 1.2, 0.03) == 1.2 * mu);   // high: kept
  CHECK(estimate_after(Surface::dry, 0.8, 0.003) == 0.8 * mu);  // too little slip to read (|S| < 0.2 m g)
  const double m_g = cfg.vehicle.mass_kg * cfg.vehicle.gravity_mps2;
  CHECK(estimate_after(Surface::dry, 0.8, 0.03, 0.5 * m_g) == 0.8 * mu);  // braking: the ellipse takes side force
}
