// The sweep's start order and its ETA (generator/sweep/run_order.hpp, eta.hpp, active_clock.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "generator/sweep/active_clock.hpp"
#include "generator/sweep/eta.hpp"
#include "generator/sweep/run_order.hpp"

using namespace swerve;

namespace {

using Cases = std::vector<std::pair<std::uint64_t, std::size_t>>;

// 1,000 cases whose expected cost rises with the index, listed longest first.
Cases rising_costs() {
  Cases c;
  for (std::size_t i = 0; i < 1000; ++i) c.emplace_back(100 + 10 * i, i);
  std::reverse(c.begin(), c.end());
  return c;
}

double mean_cost(Cases::const_iterator a, Cases::const_iterator b) {
  return std::accumulate(a, b, 0.0, [](double s, const auto& p) { return s + static_cast<double>(p.first); }) /
         static_cast<double>(b - a);
}

}  // namespace

TEST_CASE("run order: every case once, the same whatever order they are given in", "[sweep]") {
  const Cases given = rising_costs();
  const Cases order = run_order(given);
  Cases sorted = order;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  Cases expected = given;
  std::sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  CHECK(sorted == expected);
  Cases shuffled = given;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  CHECK(run_order(shuffled) == order);
}

TEST_CASE("run order: the cases started first are a fair sample; the last fifth runs longest first", "[sweep]") {
  const Cases given = rising_costs();
  const Cases order = run_order(given);
  const double all = mean_cost(given.begin(), given.end());
  // The first 5%, 20% and 50% started hold cases of every cost, not the longest.
  for (std::size_t n : {50, 200, 500}) {
    INFO(n << " cases started");
    CHECK(mean_cost(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n)) == Approx(all).epsilon(0.15));
  }
  const auto tail = order.begin() + 800;
  CHECK(std::is_sorted(tail, order.end(), [](const auto& a, const auto& b) { return a.first > b.first; }));
  CHECK_FALSE(std::is_sorted(order.begin(), tail, [](const auto& a, const auto& b) { return a.first > b.first; }));
  // The fifth is rounded up: of 3 cases the last one, of 6 the last two.
  CHECK(run_order({{5, 0}, {9, 1}, {1, 2}}).size() == 3);
  const Cases six = run_order({{5, 0}, {9, 1}, {1, 2}, {7, 3}, {2, 4}, {8, 5}});
  CHECK(six[4].first >= six[5].first);
}

TEST_CASE("remaining time: each class is priced at the CPU seconds per unit its finished cases took", "[sweep]") {
  // Ice cases take 0.25 s per unit of expected cost, dry ones 1 s: a single
  // price would put the 300 dry cases left at the run's mixed price.
  RemainingTime t(1e9);  // a window that holds the whole run
  const std::size_t ice = 0, dry = 1;
  for (int i = 0; i < 400; ++i) t.expect(ice, 40.0), t.expect(dry, 10.0);
  CHECK(t.eta_s(1.0) < 0.0);  // nothing to learn from yet
  // 5,000 CPU seconds in 2,500 s: two threads busy.
  for (int i = 0; i < 400; ++i) t.finish(ice, 40.0, 10.0, 5.0 * i);
  for (int i = 0; i < 100; ++i) t.finish(dry, 10.0, 10.0, 2000.0 + 5.0 * i);
  // The shrink of 2 mean cases (cost 2 x 17,000 / 500 = 68 units) towards the
  // run's 5,000 / 17,000 s a unit.
  const double prior = 68.0, run = 5000.0 / 17000.0;
  const double p_ice = (4000.0 + prior * run) / (16000.0 + prior), p_dry = (1000.0 + prior * run) / (1000.0 + prior);
  const double left = 3000.0 * p_dry, work = 16000.0 * p_ice + 1000.0 * p_dry;
  CHECK(t.eta_s(2500.0) == Approx(2500.0 * left / work));
  // 3,000 s of CPU left at two threads' pace.
  CHECK(t.eta_s(2500.0) == Approx(1500.0).epsilon(0.05));
}

TEST_CASE("remaining time: a class with no finished case borrows the run's price", "[sweep]") {
  RemainingTime t(1e9);
  t.expect(0, 10.0), t.expect(0, 10.0), t.expect(3, 50.0);
  t.finish(0, 10.0, 4.0, 4.0);
  // Class 0: (4 + 20 x 0.4) / (10 + 20) = 0.4 s a unit; class 3 the run's 0.4;
  // one thread's pace, 4 CPU seconds in 4 s.
  CHECK(t.eta_s(4.0) == Approx(10.0 * 0.4 + 50.0 * 0.4));
}

TEST_CASE("remaining time: the pace is that of the last window, not the whole run's", "[sweep]") {
  // 3,000 like cases of 1 CPU second: 2,000 done at 2 a second (two free
  // cores), then 500 at 1 a second (the machine got busy). The window: the
  // last 300 s, or the last quarter of the run once that is longer.
  RemainingTime t(300.0);
  for (int i = 0; i < 3000; ++i) t.expect(0, 1.0);
  for (int i = 1; i <= 2000; ++i) t.finish(0, 1.0, 1.0, 0.5 * i);
  for (int i = 1; i <= 500; ++i) t.finish(0, 1.0, 1.0, 1000.0 + i);
  // The 500 left at the pace of the last 375 s (376 cases); the whole run's
  // pace would say 300 s.
  CHECK(t.eta_s(1500.0) == Approx(375.0 / 376.0 * 500.0));
  // 20 s later, with no case finished since: 361 cases in the last 380 s.
  CHECK(t.eta_s(1520.0) == Approx(380.0 / 361.0 * 500.0));
  // No case finished in the last window (two long cases in flight): the whole run's pace.
  CHECK(t.eta_s(3000.0) == Approx(3000.0 * 500.0 / 2500.0));
}

TEST_CASE("active clock: a stop of the process is not run time", "[sweep]") {
  ActiveClock c(100.0, 5.0);
  CHECK(c.at(100.5) == Approx(0.5));
  CHECK(c.at(101.0) == Approx(1.0));
  CHECK(c.at(713.0) == Approx(1.0));  // 12 minutes stopped (kill -STOP)
  CHECK(c.at(714.5) == Approx(2.5));  // readings 1.5 s apart: running
  CHECK(c.at(714.0) == Approx(2.5));  // a reading from another thread, a little late
}

TEST_CASE("output time: priced by the parts' bytes, scaled to every case of the output", "[sweep]") {
  CHECK(output_eta_s(0.0, 0, 100) == 0.0);  // no part written yet: nothing to price it by
  // 46 MB of parts for 40 cases: the output's 100 cases are 115 MB to copy.
  CHECK(output_eta_s(46e6, 40, 100) == Approx(115e6 / output_bytes_per_s));
  CHECK(output_eta_s(46e6, 40, 200) == Approx(2.0 * output_eta_s(46e6, 40, 100)));
  // grids/band.toml: 3.40 GB, about two and a half minutes (147 s and 148 s measured).
  CHECK(output_eta_s(3.396e9, 10692, 10692) == Approx(147.0).epsilon(0.02));
}
