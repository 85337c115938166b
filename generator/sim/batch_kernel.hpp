#pragma once
// One RK4 step for many vehicles at once, SIMD across vehicles: the same
// derivative template as the scalar path, instantiated for an xsimd batch of
// float. Included only by the per-architecture translation units batch_<arch>.cpp,
// which are compiled without FMA contraction: the kernels then differ in
// width alone and give a lane the same bits (tests/test_batch.cpp).
//
// The lanes compute in float, twice as many per register as double: the
// derivatives and RK4 stages run in float, and each step's increment is added
// to the state in double, so float rounds each step's change, not the
// position it is added to. The search alone runs here; every label is judged
// by the scalar double reference run (docs/studies/2026-12-18-float-lanes.md
// measures both the speed and the labels).
#include <xsimd/xsimd.hpp>

#include "generator/sim/batch_lanes.hpp"
#include "generator/sim/model.hpp"
#include "generator/sim/rk4.hpp"

namespace swerve::detail {

template <class Arch>
void step_lanes_impl(Model model, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s,
                     const LaneInputs& u, double* ay_begin_mps2) {
  using B = xsimd::batch<float, Arch>;
  constexpr std::size_t W = B::size;
  auto f = [&](const BasicState<B>& st, const BasicInput<B>& in, BasicForces<B>* forces) {
    return model_derivative(model, st, in, p, forces);
  };
  alignas(64) float buf[10][W];
  for (std::size_t i = 0; i < n; i += W) {
    const double* from[10] = {s.x_m + i,     s.y_m + i,        s.psi_rad + i,  s.vx_mps + i,     s.vy_mps + i,
                              s.r_radps + i, u.steer0_rad + i, u.brake0_n + i, u.steer1_rad + i, u.brake1_n + i};
    for (std::size_t v = 0; v < 10; ++v)
      for (std::size_t j = 0; j < W; ++j) buf[v][j] = static_cast<float>(from[v][j]);
    auto lane = [&](std::size_t v) { return B::load_aligned(buf[v]); };
    const BasicState<B> st{lane(0), lane(1), lane(2), lane(3), lane(4), lane(5)};
    const BasicInput<B> u0{lane(6), lane(7)}, u1{lane(8), lane(9)};
    BasicForces<B> forces;
    const BasicState<B> d = rk4_increment(st, u0, u1, dt, f, &forces);
    const B out[7] = {d.x_m, d.y_m, d.psi_rad, d.vx_mps, d.vy_mps, d.r_radps, forces.ay_mps2};
    for (std::size_t v = 0; v < 7; ++v) out[v].store_aligned(buf[v]);
    double* to[6] = {s.x_m + i, s.y_m + i, s.psi_rad + i, s.vx_mps + i, s.vy_mps + i, s.r_radps + i};
    for (std::size_t v = 0; v < 6; ++v)
      for (std::size_t j = 0; j < W; ++j) to[v][j] += static_cast<double>(buf[v][j]);
    for (std::size_t j = 0; j < W; ++j) ay_begin_mps2[i + j] = static_cast<double>(buf[6][j]);
  }
}

}  // namespace swerve::detail
