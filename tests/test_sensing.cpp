// The sensing model of replay: exact by default, and each perturbation doing
// what it says (latency, noise statistics, the friction estimate, nominal
// tyres, the lead's deceleration estimate).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "generator/replay/closed_loop.hpp"
#include "generator/replay/sensing.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/util/error.hpp"

using namespace swerve;

namespace {
Scenario braking_lead() {
  Scenario s;
  s.speed_mps = 25.0;
  s.obstacle = Obstacle{.gap_m = 40.0, .speed_mps = 15.0, .decel_mps2 = 4.0};
  return s;
}
}  // namespace

TEST_CASE("sensing: the defaults are the truth", "[sensing]") {
  const Scenario sc = braking_lead();
  const VehicleParams v;
  ObstacleSensor sensor({}, 7);
  for (double t = 0.0; t < 6.0; t += 0.01) {
    const SensedObstacle seen = sensor.sense(sc, v, t), truth = sense_obstacle(sc, v, t);
    REQUIRE(seen.rear_x_m == truth.rear_x_m);
    REQUIRE(seen.centre_y_m == truth.centre_y_m);
    REQUIRE(seen.speed_mps == truth.speed_mps);
    REQUIRE(seen.decel_mps2 == truth.decel_mps2);
  }
  const VehicleConfig cfg;
  const VehicleConfig believed = believed_vehicle(cfg, {});
  for (Surface s : all_surfaces) {
    CHECK(believed.surfaces.tyre(s, cfg.switches).D == cfg.surfaces.tyre(s, cfg.switches).D);
    CHECK(believed.surfaces.tyre(s, cfg.switches).B == cfg.surfaces.tyre(s, cfg.switches).B);
  }
}

TEST_CASE("sensing: latency reports the obstacle as it was", "[sensing]") {
  const Scenario sc = braking_lead();
  const VehicleParams v;
  SensingSettings s;
  s.obstacle_latency_s = 0.15;
  ObstacleSensor sensor(s, 7);
  CHECK(sensor.sense(sc, v, 0.05).rear_x_m == sense_obstacle(sc, v, 0.0).rear_x_m);
  CHECK(sensor.sense(sc, v, 2.0).rear_x_m == sense_obstacle(sc, v, 1.85).rear_x_m);
  CHECK(sensor.sense(sc, v, 2.0).speed_mps == Approx(15.0 - 4.0 * 1.85));
}

TEST_CASE("sensing: obstacle noise has the stated spread, is seeded, and keeps speeds >= 0", "[sensing]") {
  Scenario sc = braking_lead();
  sc.obstacle->decel_mps2 = 0.0;
  const VehicleParams v;
  SensingSettings s;
  s.obstacle_noise = 2.0;
  ObstacleSensor a(s, 11), b(s, 11), c(s, 12);
  double sum_x = 0, sum_xx = 0, sum_y = 0, sum_yy = 0, sum_v = 0, sum_vv = 0;
  const int n = 20000;
  bool differs = false;
  for (int k = 0; k < n; ++k) {
    const double t = 0.01 * k;
    const SensedObstacle truth = sense_obstacle(sc, v, t), sa = a.sense(sc, v, t), sb = b.sense(sc, v, t);
    REQUIRE(sa.rear_x_m == sb.rear_x_m);  // same seed, same draws
    differs |= c.sense(sc, v, t).rear_x_m != sa.rear_x_m;
    const double ex = sa.rear_x_m - truth.rear_x_m, ey = sa.centre_y_m - truth.centre_y_m,
                 ev = sa.speed_mps - truth.speed_mps;
    sum_x += ex, sum_xx += ex * ex, sum_y += ey, sum_yy += ey * ey, sum_v += ev, sum_vv += ev * ev;
  }
  CHECK(differs);
  const ObstacleNoiseSigmas sd;
  CHECK(std::abs(sum_x / n) < 0.05 * 2.0 * sd.x_m);
  CHECK(std::sqrt(sum_xx / n) == Approx(2.0 * sd.x_m).epsilon(0.03));
  CHECK(std::sqrt(sum_yy / n) == Approx(2.0 * sd.y_m).epsilon(0.03));
  CHECK(std::sqrt(sum_vv / n) == Approx(2.0 * sd.speed_mps).epsilon(0.03));
  CHECK(std::abs(sum_y / n) < 0.05 * 2.0 * sd.y_m);
  CHECK(std::abs(sum_v / n) < 0.05 * 2.0 * sd.speed_mps);
}

TEST_CASE("sensing: the controller's friction estimate and nominal tyre shape", "[sensing]") {
  VehicleConfig truth;
  truth.surfaces.wet = {9.0, 1.8, 0.7, 0.9};  // another car's tyre on wet
  SensingSettings s;
  s.friction_bias = -0.2;
  const VehicleConfig low = believed_vehicle(truth, s);
  CHECK(low.surfaces.wet.D == Approx(0.8 * 0.7));
  CHECK(low.surfaces.wet.B == 9.0);  // shape still the car's own
  CHECK(low.surfaces.ice.D == Approx(0.8 * truth.surfaces.ice.D));
  s.nominal_tyres = true;
  s.friction_bias = 0.2;
  const VehicleConfig nominal = believed_vehicle(truth, s);
  const SurfaceTable table;
  CHECK(nominal.surfaces.wet.B == table.wet.B);
  CHECK(nominal.surfaces.wet.C == table.wet.C);
  CHECK(nominal.surfaces.wet.E == table.wet.E);
  CHECK(nominal.surfaces.wet.D == Approx(1.2 * 0.7));  // the peak is still the surface's, biased
}

TEST_CASE("sensing: the lead's deceleration estimated from its sensed speed", "[sensing]") {
  const Scenario sc = braking_lead();  // brakes at 4 m/s^2 from 15 m/s: stopped at 3.75 s
  const VehicleParams v;
  SensingSettings s;
  s.estimate_lead_decel = true;
  ObstacleSensor sensor(s, 1);
  CHECK(sensor.sense(sc, v, 0.0).decel_mps2 == 0.0);  // nothing to differentiate yet
  double at_2s = 0.0, at_5s = 1.0;
  for (int k = 1; k <= 500; ++k) {
    const SensedObstacle o = sensor.sense(sc, v, 0.01 * k);
    if (k == 200) at_2s = o.decel_mps2;
    if (k == 500) at_5s = o.decel_mps2;
  }
  // A first-order filter (0.3 s) on an exact ramp: within 0.2% after 2 s.
  CHECK(at_2s == Approx(4.0).epsilon(2e-3));
  CHECK(at_5s == 0.0);  // stopped
}

TEST_CASE("sensing: bad settings name the setting", "[sensing]") {
  SensingSettings s;
  s.friction_bias = 1.0;
  CHECK_THROWS_WITH(validate(s), "sensing.friction_bias: must be in (-1, 1) (got 1)");
  s = {};
  s.obstacle_latency_s = -0.1;
  CHECK_THROWS_WITH(validate(s), "sensing.obstacle_latency_s: must be between 0 and 2 (got -0.1)");
  s = {};
  s.obstacle_noise = -1.0;
  CHECK_THROWS_WITH(validate(s), "sensing.obstacle_noise: must be between 0 and 100 (got -1)");
}

TEST_CASE("sensing: domain randomisation draws within its bounds, by seed", "[sensing]") {
  ClosedLoopSettings base;
  base.seed = 5;
  CHECK(randomised(base, {}, 1).sensing.friction_bias == 0.0);  // inactive: the base itself
  CHECK(randomised(base, {}, 1).seed == 5);
  SensingRandomisation r{0.2, 1.0, 0.05, 0.5};
  std::size_t estimating = 0;
  double lowest = 1.0, highest = -1.0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const ClosedLoopSettings l = randomised(base, r, seed);
    REQUIRE(std::abs(l.sensing.friction_bias) <= 0.2);
    REQUIRE(l.sensor_noise >= 0.0);
    REQUIRE(l.sensor_noise <= 1.0);
    REQUIRE(l.sensing.obstacle_noise == l.sensor_noise);
    REQUIRE(l.sensing.obstacle_latency_s <= 0.05);
    REQUIRE(randomised(base, r, seed).sensing.friction_bias == l.sensing.friction_bias);  // same seed, same draw
    lowest = std::min(lowest, l.sensing.friction_bias);
    highest = std::max(highest, l.sensing.friction_bias);
    estimating += l.sensing.estimate_lead_decel ? 1 : 0;
  }
  CHECK(lowest < -0.19);
  CHECK(highest > 0.19);
  CHECK(estimating == Approx(1000).margin(100));
  CHECK_THROWS_WITH(validate(SensingRandomisation{1.0, 0, 0, 0}),
                    "--dagger-friction-bias-max: must be in [0, 1) (got 1)");
}

TEST_CASE("sensing: a grid's [sensing] section", "[sensing]") {
  const std::string cases = "[cases]\nspeed_kmh = 80\ngap_m = 40\n";
  const Grid plain = parse_grid(cases, "plain.toml");
  CHECK(plain.sensing.friction_bias == 0.0);
  CHECK_FALSE(plain.sensing.estimate_lead_decel);
  const Grid g = parse_grid(
      "[sensing]\nfriction_bias = -0.2\nobstacle_latency_s = 0.05\nobstacle_noise = 1\n"
      "estimate_lead_decel = true\nnominal_tyres = true\n" +
          cases,
      "g.toml");
  CHECK(g.sensing.friction_bias == -0.2);
  CHECK(g.sensing.obstacle_latency_s == 0.05);
  CHECK(g.sensing.obstacle_noise == 1.0);
  CHECK(g.sensing.estimate_lead_decel);
  CHECK(g.sensing.nominal_tyres);
  CHECK_THROWS_WITH(parse_grid("[sensing]\nfriction_bias = 1\n" + cases, "bad.toml"),
                    Catch::Contains("bad.toml") && Catch::Contains("friction_bias") && Catch::Contains("(-1, 1)"));
  CHECK_THROWS_WITH(parse_grid("[sensing]\nlatency = 1\n" + cases, "bad.toml"), Catch::Contains("latency"));
}
