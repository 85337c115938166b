#pragma once
// An oriented rectangle: the car body or the obstacle footprint.
#include <array>
#include <cmath>

#include "generator/geometry/point.hpp"

namespace swerve {

struct Rect {
  double centre_x_m = 0.0;
  double centre_y_m = 0.0;
  double half_length_m = 0.0;  // along the heading
  double half_width_m = 0.0;   // across the heading
  double heading_rad = 0.0;    // 0 = long side along +x, counter-clockwise positive
};

// A heading's cosine and sine, computed once where several measures of one
// rectangle (its placement, corners and axes) need them.
struct HeadingTrig {
  double cos = 1.0, sin = 0.0;  // heading 0
};
inline HeadingTrig heading_trig(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad)}; }

// Corners in counter-clockwise order, starting at the front-right corner.
// The clipping in contact() relies on this order. This overload takes the
// heading's cosine and sine so a caller that already has them skips the trig.
inline std::array<Point, 4> corners(const Rect& r, double c, double s) {
  const Point along{c * r.half_length_m, s * r.half_length_m};
  const Point across{-s * r.half_width_m, c * r.half_width_m};
  const Point o{r.centre_x_m, r.centre_y_m};
  return {o + along - across, o + along + across, o - along + across, o - along - across};
}
inline std::array<Point, 4> corners(const Rect& r) {
  return corners(r, std::cos(r.heading_rad), std::sin(r.heading_rad));
}

// The car body is placed from its centre of gravity: the body centre sits
// (front − rear)/2 ahead of the CG along the yaw direction, since a car's CG
// is rarely at the middle of its length.
// `yaw` holds yaw_rad's cosine and sine.
inline Rect body_rect(double cg_x_m, double cg_y_m, double yaw_rad, const HeadingTrig& yaw, double cg_to_front_m,
                      double cg_to_rear_m, double width_m) {
  const double ahead_m = 0.5 * (cg_to_front_m - cg_to_rear_m);
  return {cg_x_m + ahead_m * yaw.cos, cg_y_m + ahead_m * yaw.sin, 0.5 * (cg_to_front_m + cg_to_rear_m), 0.5 * width_m,
          yaw_rad};
}
inline Rect body_rect(double cg_x_m, double cg_y_m, double yaw_rad, double cg_to_front_m, double cg_to_rear_m,
                      double width_m) {
  return body_rect(cg_x_m, cg_y_m, yaw_rad, heading_trig(yaw_rad), cg_to_front_m, cg_to_rear_m, width_m);
}

// Radius of the circle around the centre that contains the rectangle.
inline double bounding_radius_m(const Rect& r) {
  // sqrt, not hypot: this is the early-out's cost and the sizes cannot overflow.
  return std::sqrt(r.half_length_m * r.half_length_m + r.half_width_m * r.half_width_m);
}

}  // namespace swerve
