#pragma once
// Collision measure between two oriented rectangles (docs/method.md §2): whether they
// overlap, by how much area, and a signed clearance that is continuous across
// touching so an optimiser has a gradient out of a collision.
#include <limits>

#include "generator/geometry/rect.hpp"

namespace swerve {

struct Contact {
  bool overlap = false;          // interiors intersect; merely touching is not an overlap
  double overlap_area_m2 = 0.0;  // area of the intersection polygon, 0 when not overlapping
  // > 0: Euclidean distance between the rectangles; < 0: minus the penetration
  // depth (the least translation along one of the four edge normals that
  // separates them). 1-Lipschitz in a translation of either rectangle.
  double clearance_m = 0.0;
};

// Beyond this clearance contact() may answer from the bounding circles alone.
inline constexpr double kExactClearanceWithin_m = 5.0;

// Lower bound on the clearance from the circles around both rectangles: a few
// flops, exact only when the closest points happen to be corners on the line
// between the centres.
double clearance_lower_bound_m(const Rect& a, const Rect& b);

// Early-out contract, with E = exact_within_m (≥ 0, may be +inf to disable):
// - whenever the true clearance is ≤ E, every field is exact;
// - otherwise clearance_m may be the bounding-circle lower bound, which lies
//   in (E, true clearance].
// So the reported clearance never exceeds the true one, and min(clearance_m, E)
// is exactly min(true clearance, E), hence continuous; only clearances above E
// can jump by the looseness of the circles. Far pairs cost ~15 flops + 3 sqrt.
Contact contact(const Rect& a, const Rect& b, double exact_within_m = kExactClearanceWithin_m);
// The same, with each rectangle's heading's cosine and sine already known.
Contact contact(const Rect& a, const HeadingTrig& heading_a, const Rect& b, const HeadingTrig& heading_b,
                double exact_within_m = kExactClearanceWithin_m);

}  // namespace swerve
