#pragma once
// Actuator limits between the driver's command and the road wheels: steer
// angle and rate, brake range, and an optional pure delay on both.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"

namespace swerve {

// Where the wheel follows a steer command that moves linearly from c0 to c1
// over a step of dt, at most `rate` fast: the exact rate-limited follower,
// starting at d0. (A follower that just clamps each step's change is first
// order in dt where it catches up with the command, and the heading error
// that leaves is enough to move a car by a metre over a few seconds.)
inline double rate_limited(double d0, double c0, double c1, double rate, double dt) {
  const double slope = (c1 - c0) / dt, e0 = c0 - d0;
  const double chase = e0 > 0.0 ? rate : e0 < 0.0 ? -rate : (slope > 0.0 ? rate : -rate);
  if (e0 == 0.0 && std::fabs(slope) <= rate) return c1;  // tracking
  const double closing = slope - chase;                  // d(c - d)/dt while chasing
  if (e0 != 0.0 && e0 * closing < 0.0) {
    const double t_catch = -e0 / closing;
    if (t_catch < dt) {
      const double caught = c0 + slope * t_catch;
      if (std::fabs(slope) <= rate) return c1;
      return caught + (slope > 0.0 ? rate : -rate) * (dt - t_catch);
    }
  }
  return d0 + chase * dt;
}

// A delay of whole steps: push the newest command, get the one `length` steps old
// (the `pending` input before the first command arrives).
class DelayLine {
 public:
  // Holding `pending` as every command still on its way.
  explicit DelayLine(std::size_t length, const Input& pending = {}) : ring_(length, pending) {}
  Input push(const Input& newest) {
    if (ring_.empty()) return newest;
    const Input oldest = ring_[head_];
    ring_[head_] = newest;
    head_ = (head_ + 1) % ring_.size();
    return oldest;
  }

 private:
  std::vector<Input> ring_;
  std::size_t head_ = 0;
};

// The fraction of a first-order lag's error left after dt: exp(-dt / tau),
// 0 for an ideal actuator (tau = 0).
inline double lag_retained(double time_constant_s, double dt_s) {
  return time_constant_s > 0.0 ? std::exp(-dt_s / time_constant_s) : 0.0;
}

// The actuators of one vehicle: delay, then a first-order lag on each
// command (steer bandwidth, brake build-up), steer angle and rate limits,
// brake range.
struct ActuatorModel {
  double steer_max_rad, steer_rate_max_radps, brake_max_n, step_s;
  std::size_t delay_steps;
  double steer_retained = 0.0;  // lag_retained(steer time constant, step)
  double brake_retained = 0.0;  // lag_retained(brake time constant, step)
};

class Actuator {
 public:
  // `holding`: what the wheels have and were last commanded to (mid-manoeuvre
  // starts); with a delay or a lag, the commands on their way are taken to be
  // the same, so a start at rest in its commands stays there.
  explicit Actuator(const ActuatorModel& m, const Input& holding = {})
      : delay_(m.delay_steps, holding), last_steer_(holding.steer_rad) {}
  // The wheels' input at the end of a step, from the driver's wish for that
  // instant and what the wheels had at its start. A lag is stepped exactly for
  // a command held over the step: x1 = c + (x0 - c) exp(-dt / tau).
  Input step(const ActuatorModel& m, const Input& wish, const Input& applied) {
    const Input cmd = delay_.push(wish);
    const double target = std::clamp(cmd.steer_rad, -m.steer_max_rad, m.steer_max_rad);
    const double c1 = target + (last_steer_ - target) * m.steer_retained;
    const double steer = rate_limited(applied.steer_rad, last_steer_, c1, m.steer_rate_max_radps, m.step_s);
    last_steer_ = c1;
    const double brake = std::clamp(cmd.brake_n, 0.0, m.brake_max_n);
    return {steer, brake + (applied.brake_n - brake) * m.brake_retained};
  }

 private:
  DelayLine delay_;
  double last_steer_ = 0.0;  // the lagged (delayed, clamped) steer command at the start of the step
};

}  // namespace swerve
