#include "generator/sweep/eta.hpp"

#include <algorithm>

namespace swerve {

void RemainingTime::expect(std::size_t cls, double cost) {
  std::lock_guard lock(m_);
  classes_[cls].cost_left += cost;
}

void RemainingTime::finish(std::size_t cls, double cost, double cpu_s, double at_s) {
  std::lock_guard lock(m_);
  Sums& s = classes_[cls];
  s.cost_left -= cost;
  s.cost_done += cost;
  s.cpu_done += cpu_s;
  ++s.finished;
  // Threads report out of order by a little; the oldest are dropped once past the window.
  const auto at = std::upper_bound(recent_.begin(), recent_.end(), at_s,
                                   [](double t, const Finished& f) { return t < f.at_s; });
  recent_.insert(at, {at_s, cost, cls});
  // (The window's start only moves on as the run goes on.)
  const double latest = recent_.back().at_s;
  while (recent_.front().at_s < latest - window_s(latest)) recent_.pop_front();
}

double RemainingTime::eta_s(double now_s) const {
  std::lock_guard lock(m_);
  double cost = 0.0, cpu = 0.0;
  std::size_t finished = 0;
  for (const auto& [cls, s] : classes_) cost += s.cost_done, cpu += s.cpu_done, finished += s.finished;
  if (finished == 0 || cost <= 0.0 || cpu <= 0.0 || now_s <= 0.0) return -1.0;
  const double run_price = cpu / cost;         // the run's CPU seconds per unit of cost
  const double prior = 2.0 * cost / finished;  // two mean cases' cost
  std::map<std::size_t, double> price;
  double left = 0.0;
  for (const auto& [cls, s] : classes_) {
    price[cls] = (s.cpu_done + prior * run_price) / (s.cost_done + prior);
    if (s.cost_left > 0.0) left += s.cost_left * price[cls];
  }
  // Priced work finished in the window, per second of it; the whole run's if
  // none finished there (two long cases in flight).
  const double window = window_s(now_s);
  double work = 0.0;
  for (const Finished& f : recent_)
    if (f.at_s >= now_s - window) work += f.cost * price[f.cls];
  if (work <= 0.0) return now_s * left / cpu;
  return std::min(now_s, window) * left / work;
}

}  // namespace swerve
