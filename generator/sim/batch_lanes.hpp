#pragma once
// Structure-of-arrays views for stepping many vehicles at once.
#include <cstddef>

#include "generator/sim/model.hpp"

namespace swerve {

// Lane arrays hold a multiple of lane_padding entries: the widest kernel's
// width (8 floats in an AVX2 register).
inline constexpr std::size_t lane_padding = 8;

struct LaneBlock {
  double *x_m, *y_m, *psi_rad, *vx_mps, *vy_mps, *r_radps;
};

// Wheel inputs at the start and the end of the step (linear in between).
struct LaneInputs {
  const double *steer0_rad, *brake0_n, *steer1_rad, *brake1_n;
};

// Advances lanes [0, n) by one RK4 step (n a multiple of lane_padding) and
// writes each lane's lateral acceleration at the start of the step.
using StepLanesFn = void (*)(Model, const ModelParams&, double dt, std::size_t n, const LaneBlock&, const LaneInputs&,
                             double* ay_begin_mps2);

// The widest kernel this CPU runs: AVX2 where available, else SSE2.
StepLanesFn step_lanes_kernel();
// Name of the kernel step_lanes_kernel() picks ("avx2" or "sse2"), for reports.
const char* step_lanes_kernel_name();
// The SSE2 kernel, always available on x86-64 (tests compare the two).
StepLanesFn step_lanes_sse2();

}  // namespace swerve
