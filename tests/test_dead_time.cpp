// The dead-time predictor: with the controller's model equal to the car, its
// prediction is the state the car reaches one dead time later, whatever was
// commanded meanwhile; with no dead time it is what is sensed.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "generator/replay/dead_time.hpp"
#include "generator/sim/simulator.hpp"

using namespace swerve;

namespace {

// A swerve-like command sequence: steer one way, then back, braking in between.
Input wish(double t_s) {
  return {0.06 * std::sin(2.0 * 3.14159265358979 * 0.7 * t_s), t_s > 0.5 && t_s < 1.5 ? 6000.0 : 0.0};
}

}  // namespace

TEST_CASE("dead-time predictor: the car's state one dead time on, exactly, for a car it models", "[dead_time]") {
  VehicleConfig cfg;
  cfg.actuators.delay_s = 0.1;
  cfg.actuators.brake_time_constant_s = 0.15;
  cfg.actuators.steer_time_constant_s = 0.03;
  Scenario sc;
  sc.speed_mps = 25.0;
  sc.surface = Surface::wet;
  Simulator car(Model::single_track, cfg, sc.surface, sc.speed_mps, default_step_s);
  DeadTimePredictor predictor(sc, cfg);
  REQUIRE(predictor.horizon_s() == 0.1);
  const std::size_t period = 10, ahead = 100;  // 100 Hz control, 100 ms dead time at 1 ms steps
  std::vector<State> predicted, actual;
  Input held{};
  for (std::size_t k = 0; k * period < 2500; ++k) {
    actual.push_back(car.state());
    predicted.push_back(predictor.predict(car.time_s(), car.state(), held));
    held = wish(car.time_s());
    for (std::size_t i = 0; i < period; ++i) car.step(held);
  }
  double worst_y = 0.0, worst_r = 0.0, moved_r = 0.0;
  for (std::size_t k = 0; k + ahead / period < actual.size(); ++k) {
    const State& later = actual[k + ahead / period];
    worst_y = std::max(worst_y, std::fabs(predicted[k].y_m - later.y_m));
    worst_r = std::max(worst_r, std::fabs(predicted[k].r_radps - later.r_radps));
    moved_r = std::max(moved_r, std::fabs(actual[k].r_radps - later.r_radps));
  }
  CHECK(worst_y < 1e-9);
  CHECK(worst_r < 1e-9);
  CHECK(moved_r > 0.05);  // the yaw rate does change over a dead time: the prediction is not the identity
}

TEST_CASE("dead-time predictor: no dead time, no prediction", "[dead_time]") {
  const VehicleConfig cfg;
  Scenario sc;
  DeadTimePredictor predictor(sc, cfg);
  const State s{1.0, 0.2, 0.01, 20.0, 0.3, 0.1};
  const State p = predictor.predict(0.5, s, {0.05, 100.0});
  CHECK(p.x_m == s.x_m);
  CHECK(p.r_radps == s.r_radps);
}

TEST_CASE("obstacle ahead: moves at its speed, brakes to a stop and stays there", "[dead_time]") {
  SensedObstacle o;
  o.present = true;
  o.rear_x_m = 30.0;
  o.speed_mps = 10.0;
  CHECK(obstacle_ahead(o, 0.1).rear_x_m == Approx(31.0));
  o.decel_mps2 = 5.0;
  const SensedObstacle a = obstacle_ahead(o, 0.1);
  CHECK(a.rear_x_m == Approx(30.0 + 1.0 - 0.025));
  CHECK(a.speed_mps == Approx(9.5));
  const SensedObstacle stopped = obstacle_ahead(o, 5.0);
  CHECK(stopped.rear_x_m == Approx(40.0));
  CHECK(stopped.speed_mps == Approx(0.0).margin(1e-12));
  CHECK(stopped.decel_mps2 == 0.0);
}
