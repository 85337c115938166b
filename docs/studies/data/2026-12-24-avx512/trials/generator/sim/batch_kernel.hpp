#pragma once
#include <xsimd/xsimd.hpp>

#include "generator/sim/register_pair.hpp"
#include "generator/sim/batch_lanes.hpp"
#include "generator/sim/model.hpp"
#include "generator/sim/rk4.hpp"

namespace swerve::detail {

template <class B>
struct LaneIo {
  static constexpr std::size_t width = B::size;
  static B load(const float* p) { return B::load_aligned(p); }
  static void store(const B& b, float* p) { b.store_aligned(p); }
};
template <class B>
struct LaneIo<RegisterPair<B>> {
  static constexpr std::size_t width = 2 * B::size;
  static RegisterPair<B> load(const float* p) { return {B::load_aligned(p), B::load_aligned(p + B::size)}; }
  static void store(const RegisterPair<B>& b, float* p) {
    b.lo.store_aligned(p);
    b.hi.store_aligned(p + B::size);
  }
};

template <class L>
void step_lanes_impl(Model model, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s,
                     const LaneInputs& u, double* ay_begin_mps2) {
  using Io = LaneIo<L>;
  constexpr std::size_t W = Io::width;
  auto f = [&](const BasicState<L>& st, const BasicInput<L>& in, BasicForces<L>* forces) {
    return model_derivative(model, st, in, p, forces);
  };
  alignas(64) float buf[10][W];
  for (std::size_t i = 0; i < n; i += W) {
    const double* from[10] = {s.x_m + i,     s.y_m + i,        s.psi_rad + i,  s.vx_mps + i,     s.vy_mps + i,
                              s.r_radps + i, u.steer0_rad + i, u.brake0_n + i, u.steer1_rad + i, u.brake1_n + i};
    for (std::size_t v = 0; v < 10; ++v)
      for (std::size_t j = 0; j < W; ++j) buf[v][j] = static_cast<float>(from[v][j]);
    auto lane = [&](std::size_t v) { return Io::load(buf[v]); };
    const BasicState<L> st{lane(0), lane(1), lane(2), lane(3), lane(4), lane(5)};
    const BasicInput<L> u0{lane(6), lane(7)}, u1{lane(8), lane(9)};
    BasicForces<L> forces;
    const BasicState<L> d = rk4_increment(st, u0, u1, dt, f, &forces);
    const L out[7] = {d.x_m, d.y_m, d.psi_rad, d.vx_mps, d.vy_mps, d.r_radps, forces.ay_mps2};
    for (std::size_t v = 0; v < 7; ++v) Io::store(out[v], buf[v]);
    double* to[6] = {s.x_m + i, s.y_m + i, s.psi_rad + i, s.vx_mps + i, s.vy_mps + i, s.r_radps + i};
    for (std::size_t v = 0; v < 6; ++v)
      for (std::size_t j = 0; j < W; ++j) to[v][j] += static_cast<double>(buf[v][j]);
    for (std::size_t j = 0; j < W; ++j) ay_begin_mps2[i + j] = static_cast<double>(buf[6][j]);
  }
}

}  // namespace swerve::detail
