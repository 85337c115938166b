// The physical limits of docs/method.md §8: worked numbers, closed forms, a brute-force
// time-stepped check of the exact piecewise kinematics, and monotonicity.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "generator/manoeuvre/case.hpp"
#include "generator/manoeuvre/limits.hpp"
#include "generator/util/error.hpp"

using namespace swerve;

namespace {

constexpr double kG = 9.81;
constexpr double kKmh = 1.0 / 3.6;
constexpr double kHalfPi = std::numbers::pi / 2;
constexpr double kInf = std::numeric_limits<double>::infinity();

LimitInputs dry_static(double v0_mps, double s_m = 1.8) {
  LimitInputs in;
  in.v0_mps = v0_mps;
  in.mu = 1.0;
  in.gravity_mps2 = kG;
  in.s_m = s_m;
  return in;
}

// Time-stepped reference of the same point-mass kinematics: ego holds v0 for
// the delay, then decelerates at decel until stopped; the obstacle brakes from
// t = 0. Returns the largest ego-minus-obstacle travel up to horizon_s.
double stepped_max_relative_m(const LimitInputs& in, double ego_decel_mps2, double horizon_s, double dt_s) {
  double t = 0.0, xe = 0.0, ve = in.v0_mps, xo = 0.0, vo = in.v_obj_mps, best = 0.0;
  const double end_s = std::min(horizon_s, 200.0);
  while (t < end_s) {
    const double h = std::min(dt_s, end_s - t);
    const double ve1 = t >= in.delay_s ? std::max(0.0, ve - ego_decel_mps2 * h) : ve;
    const double vo1 = std::max(0.0, vo - in.a_obj_mps2 * h);
    xe += 0.5 * (ve + ve1) * h;
    xo += 0.5 * (vo + vo1) * h;
    ve = ve1;
    vo = vo1;
    t += h;
    best = std::max(best, xe - xo);
    if (ve == 0.0 && vo == 0.0) break;
  }
  return best;
}

}  // namespace

TEST_CASE("limits: the worked numbers of docs/method.md §8 on dry tarmac", "[limits]") {
  const LimitInputs in = dry_static(80 * kKmh);
  CHECK(braking_only_gap_m(in) == Approx(25.17).margin(0.01));
  CHECK(steering_only_gap_m(in) == Approx(13.46).margin(0.01));
  CHECK(lane_change_gap_m(in) == Approx(13.46 * std::sqrt(2.0)).margin(0.02));
  CHECK(steer_beats_brake_speed_mps(in) / kKmh == Approx(42.79).margin(0.01));
  CHECK(steer_beats_brake_speed_mps(in) == Approx(2 * std::sqrt(2 * 1.8 * kG)).epsilon(1e-9));
  const double combined = combined_gap_m(in);
  CHECK(combined < steering_only_gap_m(in));
  CHECK(combined > 0.8 * steering_only_gap_m(in));
}

TEST_CASE("limits: the passing side and its shift stay on the road", "[limits]") {
  VehicleConfig cfg;
  cfg.vehicle.body_width_m = 1.83;
  CaseSpec c;
  c.speed_mps = 25.0;
  c.obstacle.width_m = 1.8;
  const auto at = [&](double offset_m, double margin_m) {
    c.obstacle.lateral_offset_m = offset_m;
    return passing_shift(c, cfg, margin_m);
  };
  // Centred: both sides need 1.815 m, but the right one leaves the road; left.
  CHECK(at(0.0, 0.0).side == PassSide::left);
  CHECK(at(0.0, 0.0).shift_m == Approx(1.815));
  // 0.5 m to the right: the left shift is the smaller, and it fits.
  CHECK(at(-0.5, 0.2).side == PassSide::left);
  CHECK(at(-0.5, 0.2).shift_m == Approx(1.515));
  // 0.6 m to the left: 1.415 m to the right would put the car's right side at
  // -2.33 m, beyond the edge at -1.75 m; the left takes 2.615 m and fits.
  CHECK(at(0.6, 0.2).side == PassSide::left);
  CHECK(at(0.6, 0.2).shift_m == Approx(2.615));
  // 1.5 m to the left: 0.515 m to the right fits (the car's right side at
  // -1.43 m) and is smaller than the left's 3.515 m.
  CHECK(at(1.5, 0.2).side == PassSide::right);
  CHECK(at(1.5, 0.2).shift_m == Approx(0.515));
  // Clear of the path on the right: no shift at all.
  CHECK(at(-3.5, 0.2).shift_m == 0.0);
  // The limits use it: an obstacle 0.6 m left needs the longer left shift.
  c.obstacle.lateral_offset_m = 0.6;
  const double left_limit = case_limits(c, cfg, 0.2).combined_gap_m;
  c.obstacle.lateral_offset_m = -0.6;
  CHECK(left_limit > case_limits(c, cfg, 0.2).combined_gap_m);
}

TEST_CASE("limits: static obstacle closed forms, with and without delay", "[limits]") {
  for (const double delay_s : {0.0, 0.3}) {
    for (const double mu : {1.0, 0.3}) {
      LimitInputs in = dry_static(25.0);
      in.mu = mu;
      in.delay_s = delay_s;
      const double a = mu * kG, lead_m = in.v0_mps * delay_s;
      CHECK(braking_only_gap_m(in) == Approx(lead_m + in.v0_mps * in.v0_mps / (2 * a)));
      CHECK(steering_only_gap_m(in) == Approx(lead_m + in.v0_mps * std::sqrt(2 * in.s_m / a)));
      CHECK(lane_change_gap_m(in) == Approx(lead_m + in.v0_mps * std::sqrt(4 * in.s_m / a)));
      // gap(theta) = v0 sqrt(2 s/(a sin)) − s cot while still moving at t_s;
      // the stopping distance v0²/(2 a cos) once the car stops first.
      double brute_min = kInf;
      for (int i = 1; i < 20000; ++i) {
        const double th = kHalfPi * i / 20000;
        const double t_s = std::sqrt(2 * in.s_m / (a * std::sin(th)));
        const bool moving = t_s <= in.v0_mps / (a * std::cos(th));
        const double closed = lead_m + (moving ? in.v0_mps * t_s - in.s_m / std::tan(th)
                                               : in.v0_mps * in.v0_mps / (2 * a * std::cos(th)));
        if (i % 97 == 0) REQUIRE(combined_gap_at_m(in, th) == Approx(closed).epsilon(1e-12));
        brute_min = std::min(brute_min, closed);
      }
      const CombinedOptimum opt = combined_optimum(in);
      CHECK(opt.gap_m <= brute_min + 1e-12);
      CHECK(opt.gap_m == Approx(brute_min).epsilon(1e-7));
      CHECK(combined_gap_at_m(in, opt.theta_rad) == Approx(opt.gap_m));
    }
  }
}

TEST_CASE("limits: combined never exceeds braking or steering (random cases)", "[limits]") {
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> v(0.0, 45.0), mu(0.05, 1.1), s(0.0, 3.0), delay(0.0, 0.8), decel(0.0, 8.0),
      theta(0.0, kHalfPi), coin(0.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    LimitInputs in;
    in.v0_mps = v(rng);
    in.v_obj_mps = coin(rng) < 0.4 ? 0.0 : v(rng);
    in.a_obj_mps2 = coin(rng) < 0.5 ? 0.0 : decel(rng);
    in.mu = mu(rng);
    in.s_m = s(rng);
    in.delay_s = delay(rng);
    const Limits l = limits_for(in);
    REQUIRE(l.combined_gap_m >= 0.0);
    REQUIRE(l.combined_gap_m <= std::min(l.braking_gap_m, l.steering_gap_m) + 1e-12);
    REQUIRE(l.lane_change_gap_m >= l.steering_gap_m - 1e-12);
    REQUIRE(l.combined_gap_m <= combined_gap_at_m(in, theta(rng)) + 1e-12);
    REQUIRE(l.combined_theta_rad >= 0.0);
    REQUIRE(l.combined_theta_rad <= kHalfPi);
  }
}

TEST_CASE("limits: constant-speed obstacle equals static at the closing speed", "[limits]") {
  for (const double delay_s : {0.0, 0.5}) {
    LimitInputs moving = dry_static(30.0);
    moving.v_obj_mps = 12.0;
    moving.delay_s = delay_s;
    moving.mu = 0.6;
    LimitInputs fixed = moving;
    fixed.v0_mps = moving.v0_mps - moving.v_obj_mps;
    fixed.v_obj_mps = 0.0;
    const Limits m = limits_for(moving), f = limits_for(fixed);
    CHECK(m.braking_gap_m == Approx(f.braking_gap_m));
    CHECK(m.steering_gap_m == Approx(f.steering_gap_m));
    CHECK(m.lane_change_gap_m == Approx(f.lane_change_gap_m));
    CHECK(m.combined_gap_m == Approx(f.combined_gap_m).epsilon(1e-9));
    CHECK(m.steer_beats_brake_speed_mps == Approx(moving.v_obj_mps + 2 * std::sqrt(2 * moving.s_m * moving.mu * kG)));
  }
  LimitInputs slower = dry_static(10.0);
  slower.v_obj_mps = 15.0;  // an obstacle pulling away is never reached
  const Limits l = limits_for(slower);
  CHECK(l.braking_gap_m == 0.0);
  CHECK(l.steering_gap_m == 0.0);
  CHECK(l.combined_gap_m == 0.0);
  CHECK(gap_over_combined_limit(5.0, l) == kInf);
}

TEST_CASE("limits: braking lead car against a time-stepped simulation", "[limits]") {
  struct Case {
    double v0, v_obj, a_obj, mu, delay;
  };
  // Max while both still move, max at the end (lead stops first), and a delay.
  const Case cases[] = {{20, 15, 4, 1.0, 0.0}, {25, 15, 8, 1.0, 0.0}, {30, 20, 6, 0.5, 0.6}, {15, 12, 9, 0.7, 0.4}};
  for (const Case& c : cases) {
    LimitInputs in = dry_static(c.v0);
    in.v_obj_mps = c.v_obj;
    in.a_obj_mps2 = c.a_obj;
    in.mu = c.mu;
    in.delay_s = c.delay;
    const double a = c.mu * kG, dt = 1e-5;
    CHECK(braking_only_gap_m(in) == Approx(stepped_max_relative_m(in, a, kInf, dt)).margin(0.01));
    const double t_s = c.delay + std::sqrt(2 * in.s_m / a);
    CHECK(steering_only_gap_m(in) == Approx(stepped_max_relative_m(in, 0.0, t_s, dt)).margin(0.01));
    for (const double th : {0.3, 0.9, 1.3}) {
      const double t_th = c.delay + std::sqrt(2 * in.s_m / (a * std::sin(th)));
      CHECK(combined_gap_at_m(in, th) == Approx(stepped_max_relative_m(in, a * std::cos(th), t_th, dt)).margin(0.01));
    }
  }
  // Hand-worked first case: the max is where the relative speed 5 m/s is
  // cancelled by the relative deceleration 9.81 − 4: 5²/(2·5.81).
  LimitInputs in = dry_static(20);
  in.v_obj_mps = 15;
  in.a_obj_mps2 = 4;
  CHECK(braking_only_gap_m(in) == Approx(25.0 / (2 * 5.81)));
  // Steering beats braking at the returned speed and not below it.
  const double v_star = steer_beats_brake_speed_mps(in);
  REQUIRE(std::isfinite(v_star));
  in.v0_mps = v_star * 1.01;
  CHECK(steering_only_gap_m(in) < braking_only_gap_m(in));
  in.v0_mps = v_star * 0.99;
  CHECK(steering_only_gap_m(in) >= braking_only_gap_m(in));
}

TEST_CASE("limits: monotone in ego speed and friction", "[limits]") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> v(0.0, 20.0), decel(0.0, 6.0), coin(0.0, 1.0);
  for (int k = 0; k < 12; ++k) {
    LimitInputs in = dry_static(0.0, 0.5 + 2.5 * coin(rng));
    in.v_obj_mps = coin(rng) < 0.3 ? 0.0 : v(rng);
    in.a_obj_mps2 = coin(rng) < 0.5 ? 0.0 : decel(rng);
    in.delay_s = 0.5 * coin(rng);
    Limits prev{};
    for (double v0 = 0.0; v0 <= 45.0; v0 += 1.5) {
      in.v0_mps = v0;
      const Limits l = limits_for(in);
      REQUIRE(l.braking_gap_m >= prev.braking_gap_m - 1e-9);
      REQUIRE(l.steering_gap_m >= prev.steering_gap_m - 1e-9);
      REQUIRE(l.lane_change_gap_m >= prev.lane_change_gap_m - 1e-9);
      REQUIRE(l.combined_gap_m >= prev.combined_gap_m - 1e-9);
      prev = l;
    }
    in.v0_mps = 30.0;
    prev = Limits{kInf, kInf, kInf, kInf, 0.0, 0.0};
    for (double mu = 0.1; mu <= 1.2; mu += 0.05) {
      in.mu = mu;
      const Limits l = limits_for(in);
      REQUIRE(l.braking_gap_m <= prev.braking_gap_m + 1e-9);
      REQUIRE(l.steering_gap_m <= prev.steering_gap_m + 1e-9);
      REQUIRE(l.lane_change_gap_m <= prev.lane_change_gap_m + 1e-9);
      REQUIRE(l.combined_gap_m <= prev.combined_gap_m + 1e-9);
      prev = l;
    }
  }
}

TEST_CASE("limits: degenerate inputs and validation", "[limits]") {
  LimitInputs in = dry_static(20.0, 0.0);  // obstacle not in the path
  CHECK(limits_for(in).combined_gap_m == 0.0);
  CHECK(limits_for(in).braking_gap_m == 0.0);
  in = dry_static(20.0);
  in.mu = 0.0;  // no grip: nothing avoids a closer obstacle
  CHECK(braking_only_gap_m(in) == kInf);
  CHECK(combined_gap_m(in) == kInf);
  CHECK(steer_beats_brake_speed_mps(in) == kInf);
  in = dry_static(20.0);
  const Limits l = limits_for(in);
  CHECK(gap_over_combined_limit(2 * l.combined_gap_m, l) == Approx(2.0));
  const LimitsBeaten b = limits_beaten(0.5 * (l.steering_gap_m + l.braking_gap_m), l);
  CHECK(b.combined);
  // 20 m/s = 72 km/h is above the 42.8 km/h crossover: steering needs less than braking.
  CHECK(b.steering);
  CHECK_FALSE(b.braking);
  in.mu = -0.1;
  CHECK_THROWS_AS(braking_only_gap_m(in), InputError);
  in = dry_static(std::nan(""));
  CHECK_THROWS_AS(limits_for(in), InputError);
  in = dry_static(20.0);
  in.gravity_mps2 = 0.0;
  CHECK_THROWS_WITH(combined_gap_m(in), Catch::Contains("gravity_mps2"));
}
