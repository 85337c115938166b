// The actuator model: rate-limited steer is exact for a command linear over the step.
#include <catch2/catch.hpp>

#include <cmath>

#include "generator/sim/actuators.hpp"
#include "generator/util/random.hpp"

using namespace swerve;

namespace {
// The same follower integrated with a tiny step: the reference.
double fine_follower(double d0, double c0, double c1, double rate, double dt) {
  const int n = 200000;
  const double h = dt / n;
  double d = d0;
  for (int k = 1; k <= n; ++k) {
    const double c = c0 + (c1 - c0) * k / n;
    d += std::clamp(c - d, -rate * h, rate * h);
  }
  return d;
}
}  // namespace

TEST_CASE("rate-limited steer equals the continuous follower", "[actuators]") {
  Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    const double d0 = rng.uniform(-0.2, 0.2), c0 = rng.uniform(-0.2, 0.2), c1 = rng.uniform(-0.2, 0.2);
    const double rate = rng.uniform(0.1, 1.0), dt = rng.uniform(0.001, 0.2);
    INFO(d0 << " " << c0 << " " << c1 << " " << rate << " " << dt);
    REQUIRE(rate_limited(d0, c0, c1, rate, dt) == Approx(fine_follower(d0, c0, c1, rate, dt)).margin(1e-5));
  }
  CHECK(rate_limited(0.1, 0.1, 0.12, 1.0, 0.1) == 0.12);        // tracking a slow command
  CHECK(rate_limited(0.0, 0.0, 0.5, 1.0, 0.1) == Approx(0.1));  // lagging a fast one
  CHECK(rate_limited(0.3, 0.0, 0.0, 1.0, 0.1) == Approx(0.2));  // chasing a still one
}

TEST_CASE("actuator: clamps, delays and starts from rest", "[actuators]") {
  const ActuatorModel m{0.25, 0.7, 5000.0, 0.01, 3};
  Actuator a(m);
  Input applied{};
  for (int k = 0; k < 3; ++k) {
    applied = a.step(m, {1.0, 9000.0}, applied);
    CHECK(applied.steer_rad == 0.0);  // still the three zero commands of the delay
    CHECK(applied.brake_n == 0.0);
  }
  for (int k = 0; k < 100; ++k) applied = a.step(m, {1.0, 9000.0}, applied);
  CHECK(applied.steer_rad == Approx(0.25));
  CHECK(applied.brake_n == 5000.0);
  for (int k = 0; k < 3; ++k) applied = a.step(m, {-1.0, -5.0}, applied);  // in the delay line
  CHECK(applied.steer_rad == Approx(0.25));
  applied = a.step(m, {-1.0, -5.0}, applied);
  CHECK(applied.steer_rad == Approx(0.25 - 0.7 * 0.01));
  CHECK(applied.brake_n == 0.0);
}

TEST_CASE("actuator lags: exact first-order brake build-up and steer response after the delay", "[actuators]") {
  const double dt = 0.004, tau_brake = 0.15, tau_steer = 0.04;
  const ActuatorModel m{0.25, 100.0, 8000.0, dt, 25, lag_retained(tau_steer, dt), lag_retained(tau_brake, dt)};
  Actuator a(m);
  Input applied{};
  for (int k = 1; k <= 400; ++k) {
    applied = a.step(m, {0.1, 6000.0}, applied);
    const double t = (k - 25) * dt;  // time since the command left the 0.1 s delay
    if (k <= 25) {
      REQUIRE(applied.brake_n == 0.0);
      REQUIRE(applied.steer_rad == 0.0);
    } else {
      REQUIRE(applied.brake_n == Approx(6000.0 * (1.0 - std::exp(-t / tau_brake))).epsilon(1e-12));
      // The rate limit (100 rad/s) never binds: the wheel is the lagged command.
      REQUIRE(applied.steer_rad == Approx(0.1 * (1.0 - std::exp(-t / tau_steer))).epsilon(1e-12));
    }
  }
  // Release: the brake decays with the same time constant.
  const double held = applied.brake_n;
  for (int k = 0; k < 25; ++k) applied = a.step(m, {0.0, 0.0}, applied);  // still in the delay line
  CHECK(applied.brake_n == Approx(6000.0 + (held - 6000.0) * std::pow(lag_retained(tau_brake, dt), 25)));
  applied = a.step(m, {0.0, 0.0}, applied);
  CHECK(applied.brake_n < held);
  CHECK(lag_retained(0.0, dt) == 0.0);  // ideal: the command itself
}

TEST_CASE("actuator lags: a start mid-manoeuvre holds what the wheels have", "[actuators]") {
  const ActuatorModel m{0.25, 0.7, 8000.0, 0.004, 0, lag_retained(0.05, 0.004), lag_retained(0.2, 0.004)};
  Actuator a(m, {0.05, 3000.0});
  Input applied{0.05, 3000.0};
  for (int k = 0; k < 50; ++k) applied = a.step(m, {0.05, 3000.0}, applied);
  CHECK(applied.steer_rad == Approx(0.05).epsilon(1e-14));
  CHECK(applied.brake_n == Approx(3000.0).epsilon(1e-14));
}
