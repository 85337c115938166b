// The fuzzy controller as a driver: what its brake fractions command, and
// that with a dead time it reads the state its command will meet.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "fuzzy/controller/closed_loop.hpp"
#include "generator/replay/sensing.hpp"
#include "tests/constant_controller.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;

namespace {

fz::Engine constant_brake(double brake_fraction) { return test::constant_controller(0.0, brake_fraction); }

Scenario stopped_car_ahead(double gap_m) {
  Scenario sc;
  sc.speed_mps = 20.0;
  sc.surface = Surface::dry;
  Obstacle o;
  o.gap_m = gap_m;
  sc.obstacle = o;
  return sc;
}

}  // namespace

TEST_CASE("fuzzy controller: a brake fraction of 1 or more is the actuator's full braking", "[fuzzy][controller]") {
  const VehicleConfig cfg;
  const Scenario sc = stopped_car_ahead(40.0);
  const double mu = cfg.surfaces.tyre(sc.surface, cfg.switches).D;
  const double mu_m_g = mu * cfg.vehicle.mass_kg * cfg.vehicle.gravity_mps2;
  const double full_n = resolved_brake_max_n(cfg.actuators, cfg.vehicle, cfg.switches, mu);
  REQUIRE(full_n > mu_m_g);  // the brake split needs more than mu m g for both axles to reach their limit
  const State s{0.0, 0.0, 0.0, sc.speed_mps, 0.0, 0.0};
  for (const double fraction : {0.5, 0.98, 1.0, 1.25}) {
    INFO(fraction);
    const fz::Engine e = constant_brake(fraction);
    fz::FuzzyController c(e, fz::bind_features(e, "constant.fll"));
    c.start(sc, cfg);
    const Input u = c.command(0.0, s, {}, sense_obstacle(sc, cfg.vehicle, 0.0), nullptr);
    if (fraction < 1.0) {
      CHECK(u.brake_n == Approx(fraction * mu_m_g).epsilon(1e-3));
    } else {
      // Full pressure: at least the ABS cap, which the actuator then clamps to.
      CHECK(u.brake_n >= full_n);
      CHECK(u.brake_n >= fraction * mu_m_g);
    }
    CHECK(u.steer_rad == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("fuzzy controller: full braking does not depend on its friction estimate", "[fuzzy][controller]") {
  // The car's ABS clamps a full-pressure command at the true friction's cap,
  // so a controller that believes the road slipperier still brakes fully.
  const VehicleConfig truth;
  const Scenario sc = stopped_car_ahead(40.0);
  const double full_n = resolved_brake_max_n(truth.actuators, truth.vehicle, truth.switches,
                                             truth.surfaces.tyre(sc.surface, truth.switches).D);
  const State s{0.0, 0.0, 0.0, sc.speed_mps, 0.0, 0.0};
  const fz::Engine e = constant_brake(1.0);
  for (const double bias : {-0.5, -0.2, 0.0, 0.2}) {
    INFO(bias);
    SensingSettings sensing;
    sensing.friction_bias = bias;
    fz::FuzzyController c(e, fz::bind_features(e, "constant.fll"));
    c.start(sc, believed_vehicle(truth, sensing));
    const Input u = c.command(0.0, s, {}, sense_obstacle(sc, truth.vehicle, 0.0), nullptr);
    CHECK(u.brake_n >= full_n);
  }
  // A configured cap (here above mu m g) is the command, whatever the estimate.
  VehicleConfig capped = truth;
  capped.actuators.brake_max_n = 20000.0;
  SensingSettings low;
  low.friction_bias = -0.2;
  fz::FuzzyController c(e, fz::bind_features(e, "constant.fll"));
  c.start(sc, believed_vehicle(capped, low));
  CHECK(c.command(0.0, s, {}, sense_obstacle(sc, capped.vehicle, 0.0), nullptr).brake_n == Approx(20000.0));
}

TEST_CASE("fuzzy controller: with a dead time its features are those of the state one dead time on",
          "[fuzzy][controller][dead_time]") {
  VehicleConfig cfg;
  const Scenario sc = stopped_car_ahead(40.0);
  const fz::Engine e = constant_brake(0.5);
  const State s{0.0, 0.0, 0.0, sc.speed_mps, 0.0, 0.0};
  const SensedObstacle o = sense_obstacle(sc, cfg.vehicle, 0.0);
  const auto gap_seen = [&](const VehicleConfig& believed) {
    fz::FuzzyController c(e, fz::bind_features(e, "constant.fll"));
    std::vector<double> log(c.log_names().size());
    c.start(sc, believed);
    c.command(0.0, s, {}, o, log.data());
    return log[fz::feature_index("gap_m")];
  };
  const double now = gap_seen(cfg);
  cfg.actuators.delay_s = 0.1;
  // Nothing commanded before t = 0 reaches the wheels in the next 0.1 s: the car cruises on.
  CHECK(gap_seen(cfg) == Approx(now - 0.1 * sc.speed_mps).margin(0.01));
}
