#pragma once
// One RK4 step for many vehicles at once, SIMD across vehicles: the same
// derivative template as the scalar path, instantiated for an xsimd batch.
// Included only by the per-architecture translation units batch_<arch>.cpp.
#include <xsimd/xsimd.hpp>

#include "generator/sim/batch_lanes.hpp"
#include "generator/sim/model.hpp"
#include "generator/sim/rk4.hpp"

namespace swerve::detail {

template <class Arch>
void step_lanes_impl(Model model, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s,
                     const LaneInputs& u, double* ay_begin_mps2) {
  using B = xsimd::batch<double, Arch>;
  constexpr std::size_t W = B::size;
  auto f = [&](const BasicState<B>& st, const BasicInput<B>& in, BasicForces<B>* forces) {
    return model_derivative(model, st, in, p, forces);
  };
  for (std::size_t i = 0; i < n; i += W) {
    BasicState<B> st{B::load_unaligned(s.x_m + i),    B::load_unaligned(s.y_m + i),
                     B::load_unaligned(s.psi_rad + i), B::load_unaligned(s.vx_mps + i),
                     B::load_unaligned(s.vy_mps + i),  B::load_unaligned(s.r_radps + i)};
    const BasicInput<B> u0{B::load_unaligned(u.steer0_rad + i), B::load_unaligned(u.brake0_n + i)};
    const BasicInput<B> u1{B::load_unaligned(u.steer1_rad + i), B::load_unaligned(u.brake1_n + i)};
    BasicForces<B> forces;
    st = rk4_step(st, u0, u1, dt, f, &forces);
    st.x_m.store_unaligned(s.x_m + i);
    st.y_m.store_unaligned(s.y_m + i);
    st.psi_rad.store_unaligned(s.psi_rad + i);
    st.vx_mps.store_unaligned(s.vx_mps + i);
    st.vy_mps.store_unaligned(s.vy_mps + i);
    st.r_radps.store_unaligned(s.r_radps + i);
    forces.ay_mps2.store_unaligned(ay_begin_mps2 + i);
  }
}

}  // namespace swerve::detail
