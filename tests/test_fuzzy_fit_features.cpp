// The controller's features: side normalisation mirrors exactly, nothing
// depends on the clock, and the side rule picks the wider corridor.
#include <catch2/catch.hpp>

#include <cmath>

#include "fuzzy/features.hpp"

namespace fz = swerve::fuzzy;
using swerve::Obstacle;
using swerve::Scenario;
using swerve::State;
using swerve::VehicleParams;

namespace {

Scenario moving_scenario(double offset_m) {
  Scenario sc;
  sc.speed_mps = 25.0;
  Obstacle o;
  o.gap_m = 40.0;
  o.speed_mps = 12.0;
  o.decel_mps2 = 2.0;
  o.lateral_offset_m = offset_m;
  sc.obstacle = o;
  return sc;
}

State some_state() {
  State s;
  s.x_m = 17.0;
  s.y_m = 0.8;
  s.psi_rad = 0.07;
  s.vx_mps = 23.0;
  s.vy_mps = -0.4;
  s.r_radps = 0.1;
  return s;
}

State mirrored(State s) {
  s.y_m = -s.y_m;
  s.psi_rad = -s.psi_rad;
  s.vy_mps = -s.vy_mps;
  s.r_radps = -s.r_radps;
  return s;
}

}  // namespace

TEST_CASE("features: a mirrored case gives the same side-normalised features", "[fuzzy][fit]") {
  const VehicleParams v;
  const Scenario left = moving_scenario(0.3), right = moving_scenario(-0.3);
  const State s = some_state();
  const auto fl = fz::features(s, fz::sense_obstacle(left, v, 1.3), left.road, v, 0.82, fz::Side::left);
  const auto fr = fz::features(mirrored(s), fz::sense_obstacle(right, v, 1.3), right.road, v, 0.82, fz::Side::right);
  for (std::size_t i = 0; i < fz::feature_count; ++i) {
    INFO(fz::feature_names[i]);
    CHECK(fr[i] == Approx(fl[i]).margin(1e-12));
  }
  // Unnormalised (same side), the lateral features change sign.
  const auto fr_left = fz::features(mirrored(s), fz::sense_obstacle(right, v, 1.3), right.road, v, 0.82, fz::Side::left);
  CHECK(fr_left[2] == Approx(-fl[2]));
  CHECK(fr_left[3] == Approx(-fl[3]));
  CHECK(fr_left[4] == Approx(-fl[4]));
  CHECK(fr_left[7] == Approx(-fl[7]));
  CHECK(fr_left[0] == Approx(fl[0]));
  // Outputs map back mirrored.
  CHECK(fz::to_input(0.1, 500.0, fz::Side::left).steer_rad == 0.1);
  CHECK(fz::to_input(0.1, 500.0, fz::Side::right).steer_rad == -0.1);
  CHECK(fz::to_input(0.1, -3.0, fz::Side::right).brake_n == 0.0);
}

TEST_CASE("features: no dependence on the time since the start", "[fuzzy][fit]") {
  // The same physical situation reached from different starts: the case
  // started dt earlier with the obstacle correspondingly further away, and
  // the whole world translated along x. Features must be equal.
  const VehicleParams v;
  Scenario a;
  Obstacle o;
  o.gap_m = 30.0;
  o.speed_mps = 10.0;  // constant speed, so an earlier start is the same world
  a.obstacle = o;
  const double t = 2.0, dt = 1.5;
  Scenario b = a;
  b.obstacle->gap_m = o.gap_m - o.speed_mps * dt;  // obstacle was dt earlier at this position
  State s = some_state();
  const auto fa = fz::features(s, fz::sense_obstacle(a, v, t), a.road, v, 1.0, fz::Side::left);
  const auto fb = fz::features(s, fz::sense_obstacle(b, v, t + dt), b.road, v, 1.0, fz::Side::left);
  State shifted = s;
  shifted.x_m += 123.0;
  Scenario c = a;
  c.obstacle->gap_m += 123.0;
  const auto fc = fz::features(shifted, fz::sense_obstacle(c, v, t), c.road, v, 1.0, fz::Side::left);
  for (std::size_t i = 0; i < fz::feature_count; ++i) {
    INFO(fz::feature_names[i]);
    CHECK(fb[i] == Approx(fa[i]).margin(1e-9));
    CHECK(fc[i] == Approx(fa[i]).margin(1e-9));
  }
  // The gap keeps falling past the obstacle, so a controller knows to return.
  State past = s;
  past.x_m = 200.0;
  CHECK(fz::features(past, fz::sense_obstacle(a, v, t), a.road, v, 1.0, fz::Side::left)[0] < 0.0);
}

TEST_CASE("features: side rule takes the wider corridor, left on ties", "[fuzzy][fit]") {
  const VehicleParams v;
  CHECK(fz::evasion_side(moving_scenario(0.0), v) == fz::Side::left);
  CHECK(fz::evasion_side(moving_scenario(0.6), v) == fz::Side::left);   // right corridor 1.45 m < a car
  CHECK(fz::evasion_side(moving_scenario(-0.6), v) == fz::Side::left);
  CHECK(fz::evasion_side(moving_scenario(3.5), v) == fz::Side::right);  // obstacle in the other lane
  Scenario none;
  CHECK(fz::evasion_side(none, v) == fz::Side::left);
  const auto f = fz::features(some_state(), fz::sense_obstacle(none, v, 0.0), none.road, v, 1.0, fz::Side::left);
  CHECK(f[0] == fz::no_obstacle_gap_m);
  CHECK(f[1] == Approx(23.0 * std::cos(0.07) + 0.4 * std::sin(0.07)));
}
