// The demand label (fuzzy/demand_label.hpp): at each instant, the turn_ratio
// extremum of the plan's next push, signed as that push.
#include <catch2/catch.hpp>

#include <vector>

#include "fuzzy/demand_label.hpp"

namespace fz = swerve::fuzzy;

TEST_CASE("demand label: a plan that brakes first and then swerves says its swerve's peak from the start",
          "[fuzzy][fit]") {
  // Straight while braking, out to 0.8, back to -0.5, settled.
  const std::vector<double> r = {0.0, 0.0, 0.02, 0.05, 0.3, 0.8, 0.6, 0.2, -0.1, -0.5, -0.3, -0.05, 0.0};
  const std::vector<double> d = fz::next_push_demand(r);
  REQUIRE(d.size() == r.size());
  for (std::size_t i = 0; i <= 5; ++i) CHECK(d[i] == 0.8);  // before and up to the peak: the peak
  CHECK(d[6] == 0.6);                                        // past it: what is left of the push
  CHECK(d[7] == 0.2);
  CHECK(d[8] == -0.5);   // under the threshold: the counter-push ahead
  CHECK(d[9] == -0.5);
  CHECK(d[10] == -0.3);
  CHECK(d[11] == -0.05);  // no push left: its own turn_ratio
  CHECK(d[12] == 0.0);
}

TEST_CASE("demand label: a push lasts until the sign flips, and the label stays within the friction limit",
          "[fuzzy][fit]") {
  // A dip under the threshold inside one push does not end it; a spin's yaw is cut at 1.
  const std::vector<double> r = {0.5, 0.05, 0.9, 1.6, -0.2};
  const std::vector<double> d = fz::next_push_demand(r);
  CHECK(d[0] == 1.0);
  CHECK(d[1] == 1.0);
  CHECK(d[3] == 1.0);
  CHECK(d[4] == -0.2);
  // Exactly zero ends a push: the plan is straight there.
  const std::vector<double> z = fz::next_push_demand(std::vector<double>{0.4, 0.0, 0.2});
  CHECK(z[0] == 0.4);
  CHECK(z[1] == 0.2);
  CHECK(fz::next_push_demand(std::vector<double>{}).empty());
}
