#pragma once
// A plane point/vector in road coordinates: x forward along the road, y to the left.

namespace swerve {

struct Point {
  double x_m = 0.0;
  double y_m = 0.0;
};

constexpr Point operator+(Point a, Point b) { return {a.x_m + b.x_m, a.y_m + b.y_m}; }
constexpr Point operator-(Point a, Point b) { return {a.x_m - b.x_m, a.y_m - b.y_m}; }
constexpr Point operator*(double k, Point a) { return {k * a.x_m, k * a.y_m}; }
constexpr double dot(Point a, Point b) { return a.x_m * b.x_m + a.y_m * b.y_m; }
// z of the 3-D cross product: > 0 when b lies counter-clockwise of a.
constexpr double cross(Point a, Point b) { return a.x_m * b.y_m - a.y_m * b.x_m; }

}  // namespace swerve
