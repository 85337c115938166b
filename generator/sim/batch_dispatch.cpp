#include "generator/sim/batch_lanes.hpp"

namespace swerve {

void step_lanes_avx2(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);

namespace {
bool has_avx2() { return __builtin_cpu_supports("avx2"); }
}  // namespace

StepLanesFn step_lanes_kernel() { return has_avx2() ? &step_lanes_avx2 : step_lanes_sse2(); }
const char* step_lanes_kernel_name() { return has_avx2() ? "avx2" : "sse2"; }

}  // namespace swerve
