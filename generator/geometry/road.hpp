#pragma once
// The two-lane straight road of docs/method.md §2: ego lane centred on y = 0, the other
// (overtaking) lane to its left, edges at the outer sides of the two lanes.
#include <algorithm>

#include "generator/geometry/rect.hpp"

namespace swerve {

struct Road {
  double lane_width_m = 3.5;
  double right_edge_y_m = -1.75;
  double left_edge_y_m = 5.25;
};

enum class Lane { off_road_right, ego, other, off_road_left };

// Derived from the right edge so a road with other widths stays self-consistent.
constexpr double ego_lane_centre_y_m(const Road& r) { return r.right_edge_y_m + 0.5 * r.lane_width_m; }
constexpr double other_lane_centre_y_m(const Road& r) { return ego_lane_centre_y_m(r) + r.lane_width_m; }
constexpr double lane_divider_y_m(const Road& r) { return r.right_edge_y_m + r.lane_width_m; }

// A point exactly on a line belongs to the lane on its right (lower y) side,
// except the right edge itself, which is still the ego lane.
constexpr Lane lane_of(const Road& r, double y_m) {
  if (y_m < r.right_edge_y_m) return Lane::off_road_right;
  if (y_m <= lane_divider_y_m(r)) return Lane::ego;
  if (y_m <= r.left_edge_y_m) return Lane::other;
  return Lane::off_road_left;
}

// Signed like the clearance, with the opposite meaning of sign: > 0 is the
// largest distance a corner lies beyond either edge, < 0 is minus the smallest
// margin of any corner to its nearer edge, 0 is a corner exactly on an edge.
// Both cases are the same expression, so it is continuous for an optimiser.
// `heading` holds the car's heading's cosine and sine.
inline double road_excess_m(const Rect& car, const HeadingTrig& heading, const Road& road) {
  double worst_m = -1e300;
  for (const Point& p : corners(car, heading.cos, heading.sin)) {
    worst_m = std::max({worst_m, p.y_m - road.left_edge_y_m, road.right_edge_y_m - p.y_m});
  }
  return worst_m;
}
inline double road_excess_m(const Rect& car, const Road& road) {
  return road_excess_m(car, heading_trig(car.heading_rad), road);
}

}  // namespace swerve
