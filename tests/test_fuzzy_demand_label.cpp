// The labels of a plan (fuzzy/learn/demand_label.hpp): at each instant, the
// turn_ratio extremum of the plan's next push, signed as that push, and the
// plan's mean brake over it.
#include <catch2/catch.hpp>

#include <vector>

#include "fuzzy/learn/demand_label.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;

TEST_CASE("push labels: a plan that brakes first and then swerves says its swerve's peak from the start",
          "[fuzzy][fit]") {
  // Straight while braking, out to 0.8, back to -0.5, settled.
  const std::vector<double> r = {0.0, 0.0, 0.02, 0.05, 0.3, 0.8, 0.6, 0.2, -0.1, -0.5, -0.3, -0.05, 0.0};
  const std::vector<double> b = {9.0, 9.0, 6.0, 3.0, 0.0, 0.0, 0.0, 0.0, 2.0, 2.0, 2.0, 0.0, 0.0};
  const fz::PushLabels l = fz::next_push_labels(r, b, 1.0);
  REQUIRE(l.demand.size() == r.size());
  REQUIRE(l.brake_n.size() == r.size());
  for (std::size_t i = 0; i <= 5; ++i) CHECK(l.demand[i] == 0.8);  // before and up to the peak: the peak
  CHECK(l.demand[6] == 0.6);                                       // past it: what is left of the push
  CHECK(l.demand[7] == 0.2);
  CHECK(l.demand[8] == -0.5);  // under the threshold: the counter-push ahead
  CHECK(l.demand[9] == -0.5);
  CHECK(l.demand[10] == -0.3);
  CHECK(l.demand[11] == -0.05);  // no push left: its own turn_ratio
  CHECK(l.demand[12] == 0.0);
  // The brake over the push: from the instant to the push's end (the sign flip after index 7).
  CHECK(l.brake_n[0] == Approx(27.0 / 8.0));
  CHECK(l.brake_n[1] == Approx(18.0 / 7.0));  // r = 0 ends the run before it, not the push ahead
  CHECK(l.brake_n[4] == 0.0);
  CHECK(l.brake_n[8] == Approx(6.0 / 4.0));  // the counter-push: indices 8 to 11
  CHECK(l.brake_n[11] == 0.0);               // no push left: its own brake
  CHECK(l.brake_n[12] == 0.0);
}

TEST_CASE("push labels: a push lasts until the sign flips, and the demand stays within its limit", "[fuzzy][fit]") {
  // A dip under the threshold inside one push does not end it; a spin's yaw is cut at the limit.
  const std::vector<double> r = {0.5, 0.05, 0.9, 1.6, -0.2};
  const fz::PushLabels l = fz::next_push_labels(r, std::vector<double>{4.0, 0.0, 0.0, 0.0, 1.0}, 1.0);
  CHECK(l.demand[0] == 1.0);
  CHECK(l.demand[1] == 1.0);
  CHECK(l.demand[3] == 1.0);
  CHECK(l.demand[4] == -0.2);
  // On snow and ice the limit is wider: the optimiser yaws the car beyond its path there.
  const fz::PushLabels ice = fz::next_push_labels(r, std::vector<double>(5, 0.0), fz::demand_limit(0.1));
  CHECK(ice.demand[0] == 1.25);
  CHECK(ice.demand[3] == 1.25);
  CHECK(fz::demand_limit(0.3) == 1.25);  // snow
  CHECK(fz::demand_limit(0.82) == 1.0);  // wet
  CHECK(fz::demand_limit(1.0) == 1.0);   // dry
  CHECK(l.brake_n[0] == 1.0);            // 4 over the four instants of the push
  CHECK(l.brake_n[4] == 1.0);
  // Exactly zero ends a push: the plan is straight there.
  const fz::PushLabels z = fz::next_push_labels(std::vector<double>{0.4, 0.0, 0.2}, std::vector<double>(3, 0.0), 1.0);
  CHECK(z.demand[0] == 0.4);
  CHECK(z.demand[1] == 0.2);
  CHECK(fz::next_push_labels(std::vector<double>{}, std::vector<double>{}, 1.0).demand.empty());
  CHECK_THROWS_AS(fz::next_push_labels(r, std::vector<double>(2, 0.0), 1.0), swerve::InputError);
}
