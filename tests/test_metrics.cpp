// MetricsAccumulator's running terms against the same terms measured the
// plain way, step by step (generator/manoeuvre/objective.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "generator/geometry/contact.hpp"
#include "generator/manoeuvre/objective.hpp"
#include "generator/util/random.hpp"

using namespace swerve;

// The accumulator skips atan2 where |vy| / vx is clearly below the peak's and
// places the car once per step for the road and the obstacle: the peaks it
// reports must be the plain ones, to the bit.
TEST_CASE("metrics: the running peaks are the plain step-by-step ones", "[metrics]") {
  Rng rng(23);
  const VehicleParams v{};
  Scenario sc;
  sc.obstacle = Obstacle{};
  sc.obstacle->gap_m = 20.0;
  for (int run = 0; run < 20; ++run) {
    MetricsAccumulator acc(sc, v, 10.0);
    double peak_beta = 0.0, min_clearance = RunMetrics::inf, max_excess = -RunMetrics::inf;
    State s{0.0, 0.0, 0.0, 20.0, 0.0, 0.0};
    for (int k = 0; k < 2000; ++k) {
      const double t = 0.005 * k;
      s.x_m = 20.0 * t;
      s.y_m = 3.0 * std::sin(0.7 * t + run);
      s.psi_rad = 0.3 * std::sin(1.3 * t + 0.5 * run);
      s.vx_mps = rng.uniform(0.0, 30.0);
      s.vy_mps = rng.uniform(-2.0, 2.0) * (k % 7 == 0 ? 5.0 : 1.0);
      acc.add(t, s, 0.0, 0.005);
      if (s.vx_mps > 0.0) peak_beta = std::max(peak_beta, std::fabs(std::atan2(s.vy_mps, s.vx_mps)));
      const Rect car = car_rect(s, v);
      max_excess = std::max(max_excess, road_excess_m(car, sc.road));
      min_clearance = std::min(min_clearance, contact(car, obstacle_rect(*sc.obstacle, v, sc.road, t)).clearance_m);
    }
    REQUIRE(acc.metrics().peak_beta_rad == peak_beta);
    REQUIRE(acc.metrics().max_road_excess_m == max_excess);
    REQUIRE(acc.metrics().min_clearance_m == min_clearance);
  }
}

// A search member's accumulator (DecisiveRange) skips placing the car where a
// bound shows the step beyond the range its objective reads: inside that
// range its clearance and road excess are the exact ones, outside it bounds.
TEST_CASE("metrics: a decisive range keeps the clearance and the road excess exact where they decide", "[metrics]") {
  Rng rng(29);
  const VehicleParams v{};
  const DecisiveRange range{0.22, -0.02};
  int clearance_inside = 0, excess_inside = 0;
  for (int run = 0; run < 400; ++run) {
    Scenario sc;
    sc.obstacle = Obstacle{};
    sc.obstacle->gap_m = rng.uniform(5.0, 40.0);
    sc.obstacle->lateral_offset_m = rng.uniform(-1.0, 1.0);
    MetricsAccumulator decisive(sc, v, 4.0, {}, range), exact(sc, v, 4.0);
    const double lateral = rng.uniform(0.0, 5.0), yaw = rng.uniform(0.0, 0.4), phase = rng.uniform(0.0, 6.3);
    for (int k = 0; k < 400; ++k) {
      const double t = 0.01 * k;
      const State s{15.0 * t, lateral * std::sin(0.8 * t + phase), yaw * std::sin(1.1 * t + phase), 15.0, 0.0, 0.0};
      decisive.add(t, s, 0.0, 0.01);
      exact.add(t, s, 0.0, 0.01);
      const bool short_decisive = decisive.last_clearance_m() < range.clearance_m;
      REQUIRE(short_decisive == (exact.last_clearance_m() < range.clearance_m));
      if (short_decisive) REQUIRE(decisive.last_clearance_m() == exact.last_clearance_m());
    }
    const RunMetrics& d = decisive.metrics();
    const RunMetrics& e = exact.metrics();
    REQUIRE(d.min_clearance_m <= e.min_clearance_m);
    REQUIRE(std::min(d.min_clearance_m, range.clearance_m) == std::min(e.min_clearance_m, range.clearance_m));
    REQUIRE(d.max_road_excess_m >= e.max_road_excess_m);
    REQUIRE(std::max(d.max_road_excess_m, range.road_excess_m) == std::max(e.max_road_excess_m, range.road_excess_m));
    REQUIRE(d.max_overlap_area_m2 == e.max_overlap_area_m2);
    clearance_inside += e.min_clearance_m < range.clearance_m;
    excess_inside += e.max_road_excess_m > range.road_excess_m;
  }
  // Both sides of both ranges were drawn.
  CHECK(clearance_inside > 40);
  CHECK(clearance_inside < 360);
  CHECK(excess_inside > 40);
  CHECK(excess_inside < 360);
}
