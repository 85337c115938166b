// The sweep's start order and its ETA (generator/sweep/run_order.hpp, eta.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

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

TEST_CASE("remaining time: each class is priced at the seconds per unit its finished cases took", "[sweep]") {
  // Ice cases take 0.25 s per unit of expected cost, dry ones 1 s: a single
  // price would put the 300 dry cases left at the run's mixed price.
  RemainingTime t;
  const std::size_t ice = 0, dry = 1;
  for (int i = 0; i < 400; ++i) t.expect(ice, 40.0), t.expect(dry, 10.0);
  CHECK(t.seconds().left == 0.0);  // nothing to learn from yet
  CHECK(t.seconds().done == 0.0);
  for (int i = 0; i < 400; ++i) t.finish(ice, 40.0, 10.0);
  for (int i = 0; i < 100; ++i) t.finish(dry, 10.0, 10.0);
  const RemainingTime::Seconds s = t.seconds();
  CHECK(s.done == Approx(5000.0));
  // 300 dry cases at 10 s: 3,000 s, but for the shrink of 2 mean cases
  // (cost 2 x 17,000 / 500 = 68 units) towards the run's 5,000 / 17,000 s a unit.
  const double prior = 68.0, price = 5000.0 / 17000.0;
  CHECK(s.left == Approx(3000.0 * (1000.0 + prior * price) / (1000.0 + prior)));
  CHECK(s.left == Approx(3000.0).epsilon(0.05));
}

TEST_CASE("remaining time: a class with no finished case borrows the run's price", "[sweep]") {
  RemainingTime t;
  t.expect(0, 10.0), t.expect(0, 10.0), t.expect(3, 50.0);
  t.finish(0, 10.0, 4.0);
  // Class 0: (4 + 20 x 0.4) / (10 + 20) = 0.4 s a unit; class 3 the run's 0.4.
  CHECK(t.seconds().left == Approx(10.0 * 0.4 + 50.0 * 0.4));
  CHECK(t.seconds().done == Approx(4.0));
}
