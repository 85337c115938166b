#pragma once
// The time a sweep's unfinished cases are expected to take, learned from the
// cases it has finished.
//
// A case's expected cost (case_cost(), in integration steps) ranks like cases
// well but not unlike ones: an ice case's long horizon is mostly settling time
// that a member which collides never simulates, so an ice case takes far
// fewer seconds per step than a dry one (docs/studies/2026-12-21-eta.md). So
// cases are grouped into classes (surface, and whether a search is expected),
// and each class's expected cost is priced at the CPU seconds per unit its
// finished cases took, shrunk towards the whole run's price by two mean cases'
// worth of evidence: a class with few finished cases borrows the run's price.
// The prices are fair when the finished cases are a fair sample of the run,
// which run_order() ensures; CPU time keeps a stop or a busy machine out of them.
//
// The wall time left is the CPU seconds left over the rate at which priced
// work finished in the run's last `min_window_s` or last quarter, whichever is
// longer (of an ActiveClock's seconds): a machine that slows down or speeds up
// mid-run shows in the ETA within the window, and a long run's window holds
// enough cases for a steady rate (docs/studies/2026-12-24-eta-window.md). A
// case in flight counts as left, in full.
#include <algorithm>
#include <cstddef>
#include <deque>
#include <map>
#include <mutex>

namespace swerve {

// After its last case a run writes its output from its parts (verifying each,
// then copying its cases) and generate computes the output's digest: for
// grids/band.toml, 3.4 GB in about two and a half minutes, which an ETA of the
// cases alone leaves out. Its time follows the bytes to copy, at about
// output_bytes_per_s on the development machine (147 s and 148 s for band.toml's
// 3.40 GB in two runs), where the time the parts took to write did not (it
// halved from one run to the next; docs/studies/2026-12-24-output-eta.md).
inline constexpr double output_bytes_per_s = 23.0e6;

// The wall seconds expected for writing the output of `total` cases, when the
// parts of `written` of them hold `part_bytes`; 0 before any part.
inline double output_eta_s(double part_bytes, std::size_t written, std::size_t total) {
  return written == 0 ? 0.0
                      : part_bytes / output_bytes_per_s * static_cast<double>(total) / static_cast<double>(written);
}

class RemainingTime {
 public:
  explicit RemainingTime(double min_window_s = 1200.0) : min_window_s_(min_window_s) {}

  // Before the run: one call per case to compute.
  void expect(std::size_t cls, double cost);
  // A case finished at `at_s` (of the run's ActiveClock), having taken
  // `cpu_s` of its thread's CPU time. Thread-safe.
  void finish(std::size_t cls, double cost, double cpu_s, double at_s);
  // The wall seconds expected for the unfinished cases at `now_s`; negative
  // before any case has finished. Thread-safe.
  double eta_s(double now_s) const;

 private:
  struct Sums {
    double cost_left = 0.0, cost_done = 0.0, cpu_done = 0.0;
    std::size_t finished = 0;
  };
  struct Finished {
    double at_s, cost;
    std::size_t cls;
  };
  double window_s(double now_s) const { return std::max(min_window_s_, now_s / 4.0); }
  double min_window_s_;
  mutable std::mutex m_;
  std::map<std::size_t, Sums> classes_;
  std::deque<Finished> recent_;  // the cases finished in the last window, oldest first
};

}  // namespace swerve
