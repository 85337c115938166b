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
