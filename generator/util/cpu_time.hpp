#pragma once
// CPU time of the calling thread: what a piece of work cost on a core of its
// own, whatever else the machine is doing (a TBB task stays on its thread
// while it runs).
#include <sys/resource.h>

#include <chrono>
#include <ctime>

namespace swerve {

inline double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU time of the whole process (every thread, user and system) so far.
inline double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A steady wall clock, in seconds from an arbitrary origin (differences only).
inline double wall_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace swerve
