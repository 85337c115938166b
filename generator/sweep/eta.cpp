#include "generator/sweep/eta.hpp"

namespace swerve {

void RemainingTime::expect(std::size_t cls, double cost) {
  std::lock_guard lock(m_);
  classes_[cls].cost_left += cost;
}

void RemainingTime::finish(std::size_t cls, double cost, double took_s) {
  std::lock_guard lock(m_);
  Sums& s = classes_[cls];
  s.cost_left -= cost;
  s.cost_done += cost;
  s.seconds_done += took_s;
  ++s.finished;
}

RemainingTime::Seconds RemainingTime::seconds() const {
  std::lock_guard lock(m_);
  double cost = 0.0, seconds = 0.0;
  std::size_t finished = 0;
  for (const auto& [cls, s] : classes_) cost += s.cost_done, seconds += s.seconds_done, finished += s.finished;
  Seconds out{0.0, seconds};
  if (finished == 0 || cost <= 0.0) return out;
  const double price = seconds / cost;         // the run's seconds per unit of cost
  const double prior = 2.0 * cost / finished;  // two mean cases' cost
  for (const auto& [cls, s] : classes_)
    if (s.cost_left > 0.0) out.left += s.cost_left * (s.seconds_done + prior * price) / (s.cost_done + prior);
  return out;
}

}  // namespace swerve
