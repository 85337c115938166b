#include "generator/sim/batch_lanes.hpp"

namespace swerve {

// Defined in batch_<arch>.cpp, each compiled for its instruction set.
void step_lanes_avx512(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
void step_lanes_avx2(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
void step_lanes_sse2(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);

std::vector<LaneKernel> lane_kernels() {
  std::vector<LaneKernel> k;
  // __builtin_cpu_supports also checks that the OS saves the wider registers.
  if (__builtin_cpu_supports("avx512f")) k.push_back({"avx512", 16, &step_lanes_avx512});
  if (__builtin_cpu_supports("avx2")) k.push_back({"avx2", 8, &step_lanes_avx2});
  k.push_back({"sse2", 4, &step_lanes_sse2});
  return k;
}

LaneKernel lane_kernel() {
  static const LaneKernel widest = lane_kernels().front();
  return widest;
}

}  // namespace swerve
