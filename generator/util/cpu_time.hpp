#pragma once
// CPU time of the calling thread: what a piece of work cost on a core of its
// own, whatever else the machine is doing (a TBB task stays on its thread
// while it runs).
#include <ctime>

namespace swerve {

inline double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace swerve
