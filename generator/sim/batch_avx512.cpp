// Compiled with -mavx512f -ffp-contract=off (generator/CMakeLists.txt); called
// only after a run-time check, and instantiates batch types only, as
// batch_avx2.cpp. xsimd's AVX-512 float arithmetic rounds as its AVX2 and SSE2
// arithmetic does (no fused multiply-add), so all three kernels give a lane the
// same bits.
#include "generator/sim/batch_kernel.hpp"

namespace swerve {

void step_lanes_avx512(Model m, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s, const LaneInputs& u,
                       double* ay) {
  detail::step_lanes_impl<xsimd::avx512f>(m, p, dt, n, s, u, ay);
}

}  // namespace swerve
