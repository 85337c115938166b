#include "generator/sim/batch_kernel.hpp"
namespace swerve {
void step_lanes_avx512x2(Model m, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s, const LaneInputs& u, double* ay) {
  detail::step_lanes_impl<RegisterPair<xsimd::batch<float, xsimd::avx512f>>>(m, p, dt, n, s, u, ay);
}
void step_lanes_avx512y(Model m, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s, const LaneInputs& u, double* ay) {
  detail::step_lanes_impl<xsimd::batch<float, xsimd::avx512f>>(m, p, dt, n, s, u, ay);
}
}
