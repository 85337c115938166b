#include "generator/geometry/contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace swerve {
namespace {

// A convex polygon clipped by the 4 half-planes of a rectangle gains at most
// one vertex per clip, so 8 vertices suffice; rounding on near-collinear
// slivers could in principle add more, hence the slack and the guard below.
constexpr int kMaxVertices = 16;
using Polygon = std::array<Point, kMaxVertices>;

struct Edges {
  std::array<Point, 4> start;
  std::array<Point, 4> along;         // start -> next corner
  std::array<double, 4> inv_length2;  // 0 for a zero-length edge of a degenerate rect
};

Edges edges_of(const std::array<Point, 4>& p) {
  Edges e;
  for (int i = 0; i < 4; ++i) {
    e.start[i] = p[i];
    e.along[i] = p[(i + 1) % 4] - p[i];
    const double len2 = dot(e.along[i], e.along[i]);
    e.inv_length2[i] = len2 > 0.0 ? 1.0 / len2 : 0.0;
  }
  return e;
}

double squared_distance_to_edges(Point q, const Edges& e) {
  double best2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Point w = q - e.start[i];
    const double t = std::clamp(dot(w, e.along[i]) * e.inv_length2[i], 0.0, 1.0);
    const Point r = w - t * e.along[i];
    best2 = std::min(best2, dot(r, r));
  }
  return best2;
}

// Exact for separated convex polygons: the closest pair always involves a
// vertex of one polygon and an edge of the other.
double separated_distance_m(const std::array<Point, 4>& pa, const std::array<Point, 4>& pb) {
  const Edges ea = edges_of(pa), eb = edges_of(pb);
  double best2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    best2 = std::min({best2, squared_distance_to_edges(pa[k], eb), squared_distance_to_edges(pb[k], ea)});
  }
  return std::sqrt(best2);
}

// Sutherland–Hodgman: clip polygon `subject` by the counter-clockwise convex
// quad `clip`, then take the shoelace area.
double intersection_area_m2(const std::array<Point, 4>& subject, const std::array<Point, 4>& clip) {
  Polygon buf[2];
  int n = 4;
  std::copy(subject.begin(), subject.end(), buf[0].begin());
  int cur = 0;
  for (int e = 0; e < 4 && n > 0; ++e) {
    const Point c0 = clip[e];
    const Point edge = clip[(e + 1) % 4] - c0;
    const Polygon& in = buf[cur];
    Polygon& out = buf[1 - cur];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Point p = in[i];
      const Point q = in[(i + 1) % n];
      const double sp = cross(edge, p - c0);  // >= 0: inside (left of the edge)
      const double sq = cross(edge, q - c0);
      if (sp >= 0.0 && m < kMaxVertices) out[m++] = p;
      if ((sp >= 0.0) != (sq >= 0.0) && m < kMaxVertices) {
        const double t = sp / (sp - sq);
        out[m++] = p + t * (q - p);
      }
    }
    n = m;
    cur = 1 - cur;
  }
  const Polygon& poly = buf[cur];
  double twice = 0.0;
  for (int i = 0; i < n; ++i) twice += cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * std::abs(twice);
}

}  // namespace

double clearance_lower_bound_m(const Rect& a, const Rect& b) {
  const double dx = b.centre_x_m - a.centre_x_m, dy = b.centre_y_m - a.centre_y_m;
  return std::sqrt(dx * dx + dy * dy) - bounding_radius_m(a) - bounding_radius_m(b);
}

Contact contact(const Rect& a, const Rect& b, double exact_within_m) {
  return contact(a, heading_trig(a.heading_rad), b, heading_trig(b.heading_rad), exact_within_m);
}

Contact contact(const Rect& a, const HeadingTrig& heading_a, const Rect& b, const HeadingTrig& heading_b,
                double exact_within_m) {
  const double dx = b.centre_x_m - a.centre_x_m, dy = b.centre_y_m - a.centre_y_m;
  const double d2 = dx * dx + dy * dy;
  const double radii_m = bounding_radius_m(a) + bounding_radius_m(b);
  const double reach_m = radii_m + exact_within_m;
  if (d2 > reach_m * reach_m) {  // false for an infinite reach
    return {false, 0.0, std::sqrt(d2) - radii_m};
  }

  const double ca = heading_a.cos, sa = heading_a.sin;
  const double cb = heading_b.cos, sb = heading_b.sin;
  // |cos| and |sin| of the relative heading give every cross-projection.
  const double cr = std::abs(ca * cb + sa * sb), sr = std::abs(sa * cb - ca * sb);
  const Point d{dx, dy};
  // Overlap of the two projections on each edge normal (separating-axis test).
  const double on_ua = a.half_length_m + b.half_length_m * cr + b.half_width_m * sr - std::abs(dot(d, {ca, sa}));
  const double on_va = a.half_width_m + b.half_length_m * sr + b.half_width_m * cr - std::abs(dot(d, {-sa, ca}));
  const double on_ub = b.half_length_m + a.half_length_m * cr + a.half_width_m * sr - std::abs(dot(d, {cb, sb}));
  const double on_vb = b.half_width_m + a.half_length_m * sr + a.half_width_m * cr - std::abs(dot(d, {-sb, cb}));
  const double depth_m = std::min({on_ua, on_va, on_ub, on_vb});

  const std::array<Point, 4> pa = corners(a, ca, sa);
  const std::array<Point, 4> pb = corners(b, cb, sb);
  if (depth_m > 0.0) return {true, intersection_area_m2(pa, pb), -depth_m};
  // Touching (depth 0) lands here and measures distance 0, which is what
  // makes the clearance continuous across contact.
  return {false, 0.0, separated_distance_m(pa, pb)};
}

}  // namespace swerve
