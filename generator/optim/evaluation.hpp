#pragma once
// What a problem reports for one member, and the one order everybody ranks by:
// Deb's (2000) feasibility rules, with "dead" members below everything.
//   1. a live member beats a dead one; two dead members are tied;
//   2. feasible (violation <= 0) beats infeasible;
//   3. two feasible members: the smaller objective wins;
//   4. two infeasible members: the smaller violation wins, ties by objective.
// NaN compares as worse than any number, so the order stays a strict weak
// order (sorting and "best of" scans are well defined) even if a problem
// returns garbage.
namespace swerve {

struct Evaluation {
  double objective = 0.0;
  double violation = 0.0;  // total constraint violation, 0 when feasible
  bool dead = false;       // not rankable at all (the thesis's flag 4)
};

inline bool feasible(const Evaluation& e) noexcept { return !e.dead && e.violation <= 0.0; }

namespace detail {
// x < y with NaN after every number and NaN tied with NaN.
inline bool less_nan_last(double x, double y) noexcept {
  if (x != x) return false;
  if (y != y) return true;
  return x < y;
}
}  // namespace detail

// Strict: better(a, a) is false, and equal evaluations are tied both ways, so a
// trial that merely equals its parent does not replace it.
inline bool better(const Evaluation& a, const Evaluation& b) noexcept {
  if (a.dead || b.dead) return !a.dead && b.dead;
  const bool fa = a.violation <= 0.0;
  const bool fb = b.violation <= 0.0;
  if (fa != fb) return fa;
  if (fa) return detail::less_nan_last(a.objective, b.objective);
  if (detail::less_nan_last(a.violation, b.violation)) return true;
  if (detail::less_nan_last(b.violation, a.violation)) return false;
  return detail::less_nan_last(a.objective, b.objective);
}

// Whether `now` is better than `before` by more than `tolerance` in the measure
// that decides between them (objective for two feasible ones, violation for
// two infeasible ones, then objective). A change of class (dead -> live,
// infeasible -> feasible) always counts. Used for the stall rule.
inline bool improves(const Evaluation& now, const Evaluation& before, double tolerance,
                     double violation_fraction = 0.0) noexcept {
  using detail::less_nan_last;
  if (!better(now, before)) return false;
  if (before.dead || feasible(now) != feasible(before)) return true;
  if (feasible(now)) return less_nan_last(now.objective + tolerance, before.objective);
  if (less_nan_last(now.violation, before.violation))
    return less_nan_last(now.violation + tolerance + violation_fraction * before.violation, before.violation);
  return less_nan_last(now.objective + tolerance, before.objective);  // violations tied
}

// Whether a member whose objective and violation will end at least as large
// as `lower_bound`'s can no longer be better() than `incumbent`, whatever the
// rest of its evaluation brings. Strict comparisons: a tie is never cut.
inline bool cannot_beat(const Evaluation& lower_bound, const Evaluation& incumbent) noexcept {
  if (incumbent.dead || lower_bound.dead) return false;
  if (feasible(incumbent)) return lower_bound.violation > 0.0 || lower_bound.objective > incumbent.objective;
  return lower_bound.violation > incumbent.violation;
}

}  // namespace swerve
