#pragma once
// Structure-of-arrays views for stepping many vehicles at once.
#include <cstddef>
#include <string_view>
#include <vector>

#include "generator/sim/model.hpp"

namespace swerve {

struct LaneBlock {
  double *x_m, *y_m, *psi_rad, *vx_mps, *vy_mps, *r_radps;
};

// Wheel inputs at the start and the end of the step (linear in between).
struct LaneInputs {
  const double *steer0_rad, *brake0_n, *steer1_rad, *brake1_n;
};

// Advances lanes [0, n) by one RK4 step (n a multiple of the kernel's width)
// and writes each lane's lateral acceleration at the start of the step.
using StepLanesFn = void (*)(Model, const ModelParams&, double dt, std::size_t n, const LaneBlock&, const LaneInputs&,
                             double* ay_begin_mps2);

// One instruction set's kernel. All of them give a lane the same bits
// (batch_kernel.hpp), so the widest the CPU runs is picked for speed alone.
struct LaneKernel {
  std::string_view name;  // "avx512", "avx2" or "sse2"
  std::size_t width;      // lanes per register: the floats one register holds
  StepLanesFn step;
};

// The kernels this CPU runs, widest first: AVX-512 and AVX2 where the CPU has
// them, SSE2 always (x86-64's baseline).
std::vector<LaneKernel> lane_kernels();
// The widest of them.
LaneKernel lane_kernel();

}  // namespace swerve
