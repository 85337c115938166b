// x86-64's baseline: every CPU that runs swerve has SSE2.
#include "generator/sim/batch_kernel.hpp"

namespace swerve {

void step_lanes_sse2(Model m, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s, const LaneInputs& u,
                     double* ay) {
  detail::step_lanes_impl<xsimd::sse2>(m, p, dt, n, s, u, ay);
}

}  // namespace swerve
