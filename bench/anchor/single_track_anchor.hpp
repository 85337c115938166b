#pragma once
// The naive anchor of bench_sim: the single-track model of docs/method.md §3.3 written
// out plainly in scalar double precision (no templates, no lanes, no switches:
// the product's default model, load transfer, friction ellipse and drive
// release on) and stepped by classic RK4 with a constant input. Compiled on
// its own with -O2 -march=native, it is what a straightforward implementation
// costs: the product's scalar path must not be slower, and its batch path is
// judged by its ratio to this.
#include "generator/vehicle/single_track.hpp"

namespace swerve::anchor {

struct AnchorState {
  double x, y, psi, vx, vy, r;
};

// One RK4 step of dt with road-wheel angle `steer` and total brake force `brake`.
AnchorState rk4_step(const AnchorState& s, double steer, double brake, double dt, const ModelParams& p);

}  // namespace swerve::anchor
