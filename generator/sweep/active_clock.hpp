#pragma once
// A run's clock that stops while the process is stopped (kill -STOP, a
// suspended job): seconds of wall time since the start, less every stretch of
// more than `stall_s` between two consecutive readings. Read it often (the
// progress printer does, every tick); a reader that looks only now and then
// would take a quiet stretch for a stop. Thread-safe.
#include <mutex>

namespace swerve {

class ActiveClock {
 public:
  explicit ActiveClock(double start_wall_s, double stall_s = 5.0) : last_(start_wall_s), stall_s_(stall_s) {}
  // Active seconds since the start at wall time `wall_s` (wall_clock_s()).
  double at(double wall_s) {
    std::lock_guard lock(m_);
    if (wall_s > last_) {
      const double step = wall_s - last_;
      if (step <= stall_s_) active_ += step;
      last_ = wall_s;
    }
    return active_;
  }

 private:
  std::mutex m_;
  double last_, active_ = 0.0, stall_s_;
};

}  // namespace swerve
