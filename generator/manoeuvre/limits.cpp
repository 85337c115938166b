#include "generator/manoeuvre/limits.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "generator/util/error.hpp"

namespace swerve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = 0.5 * std::numbers::pi;

// Motion along x from 0: holds speed_mps for hold_s, then decelerates at
// decel_mps2 until it stops (never reverses). decel 0 = constant speed forever.
struct Mover {
  double speed_mps;
  double hold_s;
  double decel_mps2;

  double stop_time_s() const {
    if (speed_mps <= 0.0) return 0.0;
    return decel_mps2 > 0.0 ? hold_s + speed_mps / decel_mps2 : kInf;
  }
  double position_m(double t) const {
    if (t <= hold_s || decel_mps2 <= 0.0) return speed_mps * t;
    const double tau = std::min(t, stop_time_s()) - hold_s;
    return speed_mps * (hold_s + tau) - 0.5 * decel_mps2 * tau * tau;
  }
  double speed_at_mps(double t) const {
    if (t <= hold_s || decel_mps2 <= 0.0) return speed_mps;
    return std::max(0.0, speed_mps - decel_mps2 * (t - hold_s));
  }
  double accel_at_mps2(double t) const {  // t strictly inside a piece
    return (t > hold_s && t < stop_time_s() && decel_mps2 > 0.0) ? -decel_mps2 : 0.0;
  }
};

// max over t in [0, horizon_s] of ego travel − obstacle travel, exactly: the
// difference is quadratic between the breakpoints of either motion, so its
// maximum is at a breakpoint, the horizon, or where the relative speed is zero.
double max_relative_travel_m(const Mover& ego, const Mover& obj, double horizon_s) {
  std::array<double, 6> t{0.0, ego.hold_s, ego.stop_time_s(), obj.hold_s, obj.stop_time_s(), horizon_s};
  std::sort(t.begin(), t.end());
  const auto rel = [&](double at) { return ego.position_m(at) - obj.position_m(at); };
  double best_m = 0.0;  // r(0) = 0
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double ta = t[i], tb = std::min(t[i + 1], horizon_s);
    if (!(tb > ta) || std::isinf(tb)) continue;
    best_m = std::max(best_m, rel(tb));
    const double mid = 0.5 * (ta + tb);
    const double accel = ego.accel_at_mps2(mid) - obj.accel_at_mps2(mid);
    const double closing = ego.speed_at_mps(ta) - obj.speed_at_mps(ta);
    if (accel < 0.0 && closing > 0.0) {
      const double ts = ta - closing / accel;
      if (ts < tb) best_m = std::max(best_m, rel(ts));
    }
  }
  if (std::isinf(horizon_s)) {
    // Past the last finite breakpoint both move at constant speed: still
    // closing there means the ego reaches the obstacle whatever the gap.
    double last_s = 0.0;
    for (double x : t) {
      if (std::isfinite(x)) last_s = std::max(last_s, x);
    }
    const double closing = ego.speed_at_mps(last_s + 1.0) - obj.speed_at_mps(last_s + 1.0);
    if (closing > 0.0) return kInf;
  }
  return best_m;
}

Mover obstacle(const LimitInputs& in) { return {in.v_obj_mps, 0.0, in.a_obj_mps2}; }

double friction_accel_mps2(const LimitInputs& in) { return in.mu * in.gravity_mps2; }

// Time to move sideways by shift_factor·s from rest at lateral acceleration
// lateral_mps2 (factor 2: one push; factor 4: push then brake the lateral speed).
double shift_time_s(double shift_factor, double s_m, double lateral_mps2) {
  return lateral_mps2 > 0.0 ? std::sqrt(shift_factor * s_m / lateral_mps2) : kInf;
}

double constant_speed_gap_m(const LimitInputs& in, double shift_factor) {
  validate(in);
  if (in.s_m == 0.0) return 0.0;
  const double t_s = shift_time_s(shift_factor, in.s_m, friction_accel_mps2(in));
  return max_relative_travel_m({in.v0_mps, in.delay_s, 0.0}, obstacle(in), in.delay_s + t_s);
}

void require(bool ok, const char* field, const char* what, double got) {
  if (!ok) {
    throw InputError(std::string("physical limits: ") + field + " must be " + what + " (got " + std::to_string(got) +
                     ")");
  }
}

}  // namespace

void validate(const LimitInputs& in) {
  const auto ok = [](double x) { return std::isfinite(x) && x >= 0.0; };
  require(ok(in.v0_mps), "v0_mps", "finite and >= 0", in.v0_mps);
  require(ok(in.v_obj_mps), "v_obj_mps", "finite and >= 0", in.v_obj_mps);
  require(ok(in.a_obj_mps2), "a_obj_mps2", "finite and >= 0", in.a_obj_mps2);
  require(ok(in.mu), "mu", "finite and >= 0", in.mu);
  require(ok(in.gravity_mps2) && in.gravity_mps2 > 0.0, "gravity_mps2", "finite and > 0", in.gravity_mps2);
  require(ok(in.s_m), "s_m", "finite and >= 0", in.s_m);
  require(ok(in.delay_s), "delay_s", "finite and >= 0", in.delay_s);
}

double braking_only_gap_m(const LimitInputs& in) {
  validate(in);
  if (in.s_m == 0.0) return 0.0;
  return max_relative_travel_m({in.v0_mps, in.delay_s, friction_accel_mps2(in)}, obstacle(in), kInf);
}

double steering_only_gap_m(const LimitInputs& in) { return constant_speed_gap_m(in, 2.0); }

double lane_change_gap_m(const LimitInputs& in) { return constant_speed_gap_m(in, 4.0); }

double combined_gap_at_m(const LimitInputs& in, double theta_rad) {
  validate(in);
  if (in.s_m == 0.0) return 0.0;
  const double theta = std::clamp(theta_rad, 0.0, kHalfPi);
  // The ends are evaluated exactly: cos(pi/2) is not 0 in floating point.
  if (theta == 0.0) return braking_only_gap_m(in);
  if (theta == kHalfPi) return steering_only_gap_m(in);
  const double a = friction_accel_mps2(in);
  const double t_s = shift_time_s(2.0, in.s_m, a * std::sin(theta));
  // If the ego stops before t_s the relative travel only falls afterwards, so
  // the horizon delay + t_s also covers "min(t_s, stop time)".
  return max_relative_travel_m({in.v0_mps, in.delay_s, a * std::cos(theta)}, obstacle(in), in.delay_s + t_s);
}

CombinedOptimum combined_optimum(const LimitInputs& in) {
  validate(in);
  if (in.s_m == 0.0) return {0.0, 0.0};
  constexpr int kIntervals = 256;
  const double step = kHalfPi / kIntervals;
  CombinedOptimum best{kInf, 0.0};
  int best_i = 0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double theta = i == kIntervals ? kHalfPi : i * step;
    const double g = combined_gap_at_m(in, theta);
    if (g < best.gap_m) {
      best = {g, theta};
      best_i = i;
    }
  }
  if (std::isinf(best.gap_m)) return best;
  // Golden section inside the two grid intervals around the best point; a
  // kink there is fine since only function values are compared.
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = std::max(0, best_i - 1) * step;
  double hi = std::min(kHalfPi, (best_i + 1) * step);
  double x1 = hi - inv_phi * (hi - lo), x2 = lo + inv_phi * (hi - lo);
  double f1 = combined_gap_at_m(in, x1), f2 = combined_gap_at_m(in, x2);
  while (hi - lo > 1e-10) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - inv_phi * (hi - lo);
      f1 = combined_gap_at_m(in, x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + inv_phi * (hi - lo);
      f2 = combined_gap_at_m(in, x2);
    }
  }
  if (f1 < best.gap_m) best = {f1, x1};
  if (f2 < best.gap_m) best = {f2, x2};
  return best;
}

double combined_gap_m(const LimitInputs& in) { return combined_optimum(in).gap_m; }

double steer_beats_brake_speed_mps(const LimitInputs& in) {
  validate(in);
  if (in.s_m == 0.0) return 0.0;
  if (friction_accel_mps2(in) == 0.0) return kInf;
  LimitInputs at = in;
  // Steering wins when braking needs the longer gap; a tolerance keeps
  // rounding in the exactly-equal region (e.g. v0 <= v_obj, both 0) out.
  const auto steering_wins = [&](double v0) {
    at.v0_mps = v0;
    const double brake = braking_only_gap_m(at), steer = steering_only_gap_m(at);
    return brake - steer > 1e-12 * (1.0 + brake);
  };
  constexpr double kStep_mps = 0.5, kMax_mps = 300.0;
  for (double v = kStep_mps; v <= kMax_mps; v += kStep_mps) {
    if (!steering_wins(v)) continue;
    double lo = v - kStep_mps, hi = v;
    for (int k = 0; k < 60 && hi - lo > 1e-12 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (steering_wins(mid) ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  }
  return kInf;
}

Limits limits_for(const LimitInputs& in) {
  const CombinedOptimum c = combined_optimum(in);
  return {braking_only_gap_m(in),         steering_only_gap_m(in), lane_change_gap_m(in), c.gap_m, c.theta_rad,
          steer_beats_brake_speed_mps(in)};
}

double gap_over_combined_limit(double gap_m, const Limits& limits) {
  return limits.combined_gap_m > 0.0 ? gap_m / limits.combined_gap_m : kInf;
}

LimitsBeaten limits_beaten(double gap_m, const Limits& limits) {
  return {gap_m > limits.braking_gap_m, gap_m > limits.steering_gap_m, gap_m > limits.lane_change_gap_m,
          gap_m > limits.combined_gap_m};
}

}  // namespace swerve
