// Compiled with -mavx2 -ffp-contract=off (generator/CMakeLists.txt); called only after
// a run-time check. It instantiates batch types only, so no scalar inline
// function compiled for AVX2 can leak to the baseline code through the linker.
#include "generator/sim/batch_kernel.hpp"

namespace swerve {

void step_lanes_avx2(Model m, const ModelParams& p, double dt, std::size_t n, const LaneBlock& s, const LaneInputs& u,
                     double* ay) {
  detail::step_lanes_impl<xsimd::avx2>(m, p, dt, n, s, u, ay);
}

}  // namespace swerve
