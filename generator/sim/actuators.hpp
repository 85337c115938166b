#pragma once
// Actuator limits between the driver's command and the road wheels: steer
// angle and rate, brake range, and an optional pure delay on both.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"

namespace swerve {

// One step of the limits: `previous` is what the wheels had at the start of the step.
inline Input limit_input(const Input& command, const Input& previous, double steer_max_rad, double steer_step_rad,
                         double brake_max_n) {
  const double wanted = std::clamp(command.steer_rad, -steer_max_rad, steer_max_rad);
  return {previous.steer_rad + std::clamp(wanted - previous.steer_rad, -steer_step_rad, steer_step_rad),
          std::clamp(command.brake_n, 0.0, brake_max_n)};
}

// A delay of whole steps: push the newest command, get the one `length` steps old
// (zero input before the first command arrives).
class DelayLine {
 public:
  explicit DelayLine(std::size_t length) : ring_(length, Input{}) {}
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

}  // namespace swerve
