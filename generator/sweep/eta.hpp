#pragma once
// The time a sweep's unfinished cases are expected to take, learned from the
// cases it has finished.
//
// A case's expected cost (case_cost(), in integration steps) ranks like cases
// well but not unlike ones: an ice case's long horizon is mostly settling time
// that a member which collides never simulates, so an ice case takes far
// fewer seconds per step than a dry one (docs/studies/2026-12-21-eta.md). So cases are grouped into classes
// (surface, and whether a search is expected), and each class's expected cost
// is priced at the seconds per unit its finished cases took, shrunk towards
// the whole run's price by two mean cases' worth of evidence: a class with few
// finished cases borrows the run's price. The estimate is fair when the
// finished cases are a fair sample of the run, which run_order() ensures.
// A case in flight counts as left, in full.
#include <cstddef>
#include <map>
#include <mutex>

namespace swerve {

class RemainingTime {
 public:
  struct Seconds {
    double left = 0.0;  // expected for the unfinished cases (0 before any case has finished)
    double done = 0.0;  // taken by the finished cases
  };

  // Before the run: one call per case to compute.
  void expect(std::size_t cls, double cost);
  // A case finished in `took_s` (one thread's seconds). Thread-safe.
  void finish(std::size_t cls, double cost, double took_s);
  // Thread-safe.
  Seconds seconds() const;

 private:
  struct Sums {
    double cost_left = 0.0, cost_done = 0.0, seconds_done = 0.0;
    std::size_t finished = 0;
  };
  mutable std::mutex m_;
  std::map<std::size_t, Sums> classes_;
};

}  // namespace swerve
