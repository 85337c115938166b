// Hand-computed cases and invariances for the rectangle contact measure and
// the road-edge excess (docs/method.md §2).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "generator/geometry/contact.hpp"
#include "generator/geometry/road.hpp"

using namespace swerve;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNoEarlyOut = std::numeric_limits<double>::infinity();

Rect square(double cx, double cy, double half, double heading = 0.0) { return {cx, cy, half, half, heading}; }

// Same scene seen in a frame rotated by phi about the origin and shifted.
Rect moved(const Rect& r, double phi, double tx, double ty) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * r.centre_x_m - s * r.centre_y_m + tx, s * r.centre_x_m + c * r.centre_y_m + ty, r.half_length_m,
          r.half_width_m, r.heading_rad + phi};
}

}  // namespace

TEST_CASE("corners are counter-clockwise and placed by heading", "[geometry]") {
  const auto p = corners({1.0, 2.0, 2.0, 1.0, kPi / 2});
  // Heading +y: the front-right corner is at +y ahead and +x to the right.
  CHECK(p[0].x_m == Approx(2.0));
  CHECK(p[0].y_m == Approx(4.0));
  CHECK(p[2].x_m == Approx(0.0).margin(1e-12));
  CHECK(p[2].y_m == Approx(0.0).margin(1e-12));
  double twice_area = 0.0;
  for (int i = 0; i < 4; ++i) twice_area += cross(p[i], p[(i + 1) % 4]);
  CHECK(twice_area / 2 == Approx(8.0));  // positive: counter-clockwise
}

TEST_CASE("body rect is placed from the centre of gravity", "[geometry]") {
  // 1.04 + 0.9 front, 1.42 + 0.82 rear: the body centre is 0.15 m behind the CG.
  const Rect r = body_rect(10.0, 1.0, kPi / 2, 1.94, 2.24, 1.83);
  CHECK(r.half_length_m == Approx(2.09));
  CHECK(r.half_width_m == Approx(0.915));
  CHECK(r.centre_x_m == Approx(10.0).margin(1e-12));
  CHECK(r.centre_y_m == Approx(0.85));
}

TEST_CASE("axis-aligned overlap: area and penetration depth", "[geometry]") {
  const Rect a{0.0, 0.0, 2.0, 1.0, 0.0};
  const Rect b{3.0, 0.5, 1.5, 1.0, 0.0};  // x overlap [1.5,2] = 0.5, y overlap [-0.5,1] = 1.5
  const Contact c = contact(a, b);
  CHECK(c.overlap);
  CHECK(c.overlap_area_m2 == Approx(0.75));
  CHECK(c.clearance_m == Approx(-0.5));
}

TEST_CASE("separated: edge-edge and corner-corner distances", "[geometry]") {
  const Rect a{0.0, 0.0, 1.0, 1.0, 0.0};
  SECTION("edge to edge") {
    const Contact c = contact(a, {5.0, 0.3, 2.0, 0.5, 0.0});
    CHECK_FALSE(c.overlap);
    CHECK(c.overlap_area_m2 == 0.0);
    CHECK(c.clearance_m == Approx(2.0));
  }
  SECTION("corner to corner") {
    const Contact c = contact(a, square(4.0, 4.0, 1.0));
    CHECK(c.clearance_m == Approx(2.0 * std::sqrt(2.0)));
  }
  SECTION("corner of a diamond to an edge") {
    const Contact c = contact(a, square(4.0, 0.0, 1.0, kPi / 4), kNoEarlyOut);
    CHECK(c.clearance_m == Approx(3.0 - std::sqrt(2.0)));
  }
}

TEST_CASE("45 degree square on a square: octagon and vertex poke", "[geometry]") {
  const Rect a = square(0.0, 0.0, 1.0);
  SECTION("concentric: a regular octagon") {
    const Contact c = contact(a, square(0.0, 0.0, 1.0, kPi / 4));
    CHECK(c.overlap);
    CHECK(c.overlap_area_m2 == Approx(8.0 * std::sqrt(2.0) - 8.0));
    CHECK(c.clearance_m == Approx(-(1.0 + std::sqrt(2.0))));
  }
  SECTION("a vertex poking through an edge by h cuts a right triangle of area h^2") {
    const double h = 1.0 + std::sqrt(2.0) - 2.2;
    const Contact c = contact(a, square(2.2, 0.0, 1.0, kPi / 4));
    CHECK(c.overlap);
    CHECK(c.overlap_area_m2 == Approx(h * h));
    CHECK(c.clearance_m == Approx(-h));
  }
}

TEST_CASE("touching is not an overlap and has zero clearance", "[geometry]") {
  const Contact c = contact(square(0.0, 0.0, 1.0), square(2.0, 0.5, 1.0));
  CHECK_FALSE(c.overlap);
  CHECK(c.overlap_area_m2 == 0.0);
  CHECK(c.clearance_m == Approx(0.0).margin(1e-12));
}

TEST_CASE("containment: the small rect's area, depth to push it out", "[geometry]") {
  const Rect big{0.0, 0.0, 3.0, 2.0, 0.0};
  const Rect small{0.5, 0.2, 1.0, 0.5, 0.0};
  for (const Contact c : {contact(big, small), contact(small, big)}) {
    CHECK(c.overlap);
    CHECK(c.overlap_area_m2 == Approx(2.0));
    CHECK(c.clearance_m == Approx(-2.3));
  }
  // A rotated inner rect keeps its full area.
  CHECK(contact(big, {0.2, 0.1, 1.0, 0.5, 0.7}).overlap_area_m2 == Approx(2.0));
}

TEST_CASE("symmetry and invariance under a common rotation and translation", "[geometry]") {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), half(0.2, 2.5), ang(-kPi, kPi);
  int overlapping = 0, separated = 0;
  for (int k = 0; k < 2000; ++k) {
    const Rect a{pos(rng), pos(rng), half(rng), half(rng), ang(rng)};
    const Rect b{pos(rng), pos(rng), half(rng), half(rng), ang(rng)};
    const Contact ab = contact(a, b, kNoEarlyOut), ba = contact(b, a, kNoEarlyOut);
    REQUIRE(ab.overlap == ba.overlap);
    REQUIRE(ab.overlap_area_m2 == Approx(ba.overlap_area_m2).margin(1e-9));
    REQUIRE(ab.clearance_m == Approx(ba.clearance_m).margin(1e-12));
    // Area bounded by either rectangle's own area; positive exactly when overlapping.
    REQUIRE(ab.overlap_area_m2 <=
            4 * std::min(a.half_length_m * a.half_width_m, b.half_length_m * b.half_width_m) + 1e-9);
    REQUIRE((ab.overlap_area_m2 > 0.0) == ab.overlap);
    REQUIRE(ab.overlap == (ab.clearance_m < 0.0));

    const double phi = ang(rng), tx = 50 * pos(rng), ty = 50 * pos(rng);
    const Contact m = contact(moved(a, phi, tx, ty), moved(b, phi, tx, ty), kNoEarlyOut);
    REQUIRE(m.overlap == ab.overlap);
    REQUIRE(m.overlap_area_m2 == Approx(ab.overlap_area_m2).margin(1e-9));
    REQUIRE(m.clearance_m == Approx(ab.clearance_m).margin(1e-9));
    (ab.overlap ? overlapping : separated)++;
  }
  CHECK(overlapping > 300);  // both branches are exercised
  CHECK(separated > 300);
}

TEST_CASE("clearance is continuous (1-Lipschitz) sliding one rect through another", "[geometry]") {
  const Rect obstacle{20.0, 0.3, 2.25, 0.9, 0.0};
  for (const double heading : {0.0, 0.25, -0.6}) {
    const double h = 1e-3, step_m = h * std::hypot(1.0, 0.02);
    double prev = 0.0, prev_clamped = 0.0, min_c = 1e9;
    bool saw_overlap = false, saw_separated_after = false;
    for (int i = 0; i <= 30000; ++i) {
      const double x = i * h;  // ego slides from x = 0 to 30, right through it
      const Rect ego{x, 0.1 + 0.02 * x, 2.09, 0.915, heading};
      const Contact c = contact(ego, obstacle, kNoEarlyOut);
      // With the default early-out only the part above the threshold may jump.
      const double clamped = std::min(contact(ego, obstacle).clearance_m, kExactClearanceWithin_m);
      if (i > 0) {
        REQUIRE(std::abs(c.clearance_m - prev) <= step_m * (1 + 1e-9));
        REQUIRE(std::abs(clamped - prev_clamped) <= step_m * (1 + 1e-9));
      }
      prev = c.clearance_m;
      prev_clamped = clamped;
      min_c = std::min(min_c, c.clearance_m);
      saw_overlap = saw_overlap || c.overlap;
      saw_separated_after = saw_overlap && !c.overlap;
    }
    CHECK(saw_overlap);
    CHECK(saw_separated_after);
    CHECK(min_c < -0.5);
  }
}

TEST_CASE("early-out: never above the exact clearance, exact within the threshold", "[geometry]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-15.0, 15.0), half(0.3, 2.5), ang(-kPi, kPi);
  const double e_m = 2.0;
  int early = 0;
  for (int k = 0; k < 3000; ++k) {
    const Rect a{pos(rng), pos(rng), half(rng), half(rng), ang(rng)};
    const Rect b{pos(rng), pos(rng), half(rng), half(rng), ang(rng)};
    const Contact exact = contact(a, b, kNoEarlyOut), fast = contact(a, b, e_m);
    REQUIRE(fast.clearance_m <= exact.clearance_m + 1e-12);
    REQUIRE(clearance_lower_bound_m(a, b) <= exact.clearance_m + 1e-12);
    REQUIRE(std::min(fast.clearance_m, e_m) == Approx(std::min(exact.clearance_m, e_m)));
    if (exact.clearance_m <= e_m) REQUIRE(fast.clearance_m == exact.clearance_m);
    if (fast.clearance_m != exact.clearance_m) {
      ++early;
      REQUIRE(fast.clearance_m > e_m);
    }
  }
  CHECK(early > 100);
}

TEST_CASE("road: lanes and signed excess of yawed cars", "[geometry]") {
  const Road road;
  CHECK(ego_lane_centre_y_m(road) == 0.0);
  CHECK(other_lane_centre_y_m(road) == 3.5);
  CHECK(lane_of(road, 0.0) == Lane::ego);
  CHECK(lane_of(road, 1.74) == Lane::ego);
  CHECK(lane_of(road, 1.76) == Lane::other);
  CHECK(lane_of(road, 5.3) == Lane::off_road_left);
  CHECK(lane_of(road, -1.8) == Lane::off_road_right);

  // Straight in its lane: minus the smaller margin 1.75 − 0.915.
  CHECK(road_excess_m({0.0, 0.0, 2.09, 0.915, 0.0}, road) == Approx(-0.835));
  // Yawed 10 degrees: the front-left corner rises by 2.09 sin + 0.915 cos.
  const double t = 10.0 * kPi / 180;
  CHECK(road_excess_m({0.0, 0.0, 2.09, 0.915, t}, road) == Approx(-(1.75 - 2.09 * std::sin(t) - 0.915 * std::cos(t))));
  // Yawed 30 degrees near the left edge: a corner is 4 + 1 + cos30 − 5.25 beyond it.
  CHECK(road_excess_m({0.0, 4.0, 2.0, 1.0, kPi / 6}, road) == Approx(4.0 + 1.0 + std::cos(kPi / 6) - 5.25));
  // Yawed −30 degrees near the right edge is the mirror image.
  CHECK(road_excess_m({0.0, -0.5, 2.0, 1.0, -kPi / 6}, road) == Approx(-1.75 + 0.5 + 1.0 + std::cos(kPi / 6)));
  // Exactly on the edge.
  CHECK(road_excess_m({0.0, 4.25, 2.0, 1.0, 0.0}, road) == Approx(0.0).margin(1e-12));
}
