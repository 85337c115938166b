#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <vector>
#include <cstring>
#include "generator/sim/batch_lanes.hpp"
#include "generator/vehicle/params.hpp"
using namespace swerve;
namespace swerve {
void step_lanes_avx2(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
void step_lanes_avx512(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
}
int main() {
  const ModelParams p = resolve_model_params(VehicleConfig{}, Surface::dry, 25.0);
  const std::size_t n = 16;
  auto run = [&](StepLanesFn k, std::vector<double>* out) {
    std::vector<double> x(n), y(n), psi(n), vx(n, 25.0), vy(n), r(n), s0(n), b0(n), s1(n), b1(n), ay(n);
    for (std::size_t i = 0; i < n; ++i) { s0[i] = s1[i] = 0.01 * (i + 1); b0[i] = b1[i] = 100.0 * i; vy[i] = -0.01 * i; }
    LaneBlock blk{x.data(), y.data(), psi.data(), vx.data(), vy.data(), r.data()};
    LaneInputs in{s0.data(), b0.data(), s1.data(), b1.data()};
    const int steps = getenv("STEPS")?atoi(getenv("STEPS")):200000;
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) k(Model::single_track, p, 0.004, n, blk, in, ay.data());
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out) *out = {x[3], y[3], psi[3], vx[3], vy[3], r[3], x[15], vy[15], ay[15]};
    return s / steps * 1e9;
  };
  std::vector<double> a, b;
  for (int rep = 0; rep < 3; ++rep) {
    double t2 = run(&step_lanes_avx2, &a), t5 = run(&step_lanes_avx512, &b);
    for(size_t q=0;q<a.size();++q) std::printf("%zu %.17g %.17g\n",q,a[q],b[q]);
    std::printf("16 lanes: avx2 %.0f ns/step, avx512 %.0f ns/step, ratio %.2f, same bits %d\n", t2, t5, t2 / t5,
                std::memcmp(a.data(), b.data(), a.size() * 8) == 0);
  }
}
