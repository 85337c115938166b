#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <cstring>
#include "generator/sim/batch_lanes.hpp"
#include "generator/vehicle/params.hpp"
using namespace swerve;
namespace swerve {
void step_lanes_avx2(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
void step_lanes_avx512y(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
void step_lanes_avx512x2(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
void step_lanes_avx2x2(Model, const ModelParams&, double, std::size_t, const LaneBlock&, const LaneInputs&, double*);
}
int main() {
  const ModelParams p = resolve_model_params(VehicleConfig{}, Surface::dry, 25.0);
  const std::size_t n = 32;
  auto run = [&](StepLanesFn k, std::vector<double>* out) {
    std::vector<double> x(n), y(n), psi(n), vx(n, 25.0), vy(n), r(n), s0(n), b0(n), s1(n), b1(n), ay(n);
    for (std::size_t i = 0; i < n; ++i) { s0[i] = s1[i] = 0.003 * (i + 1); b0[i] = b1[i] = 50.0 * i; vy[i] = -0.01 * i; }
    LaneBlock blk{x.data(), y.data(), psi.data(), vx.data(), vy.data(), r.data()};
    LaneInputs in{s0.data(), b0.data(), s1.data(), b1.data()};
    const int steps = 20000;
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) k(Model::single_track, p, 0.004, n, blk, in, ay.data());
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out->clear();
    for (std::size_t i = 0; i < n; ++i) { out->push_back(x[i]); out->push_back(vy[i]); out->push_back(r[i]); out->push_back(ay[i]); }
    return s / steps * 1e9;
  };
  std::vector<double> a, b, c, d;
  for (int rep = 0; rep < 5; ++rep) {
    double t2 = run(&step_lanes_avx2, &a), t22 = run(&step_lanes_avx2x2, &d), t5 = run(&step_lanes_avx512y, &b), t52 = run(&step_lanes_avx512x2, &c);
    std::printf("32 lanes ns/step: avx2 %.0f avx2x2 %.0f avx512 %.0f avx512x2 %.0f; same %d %d %d\n", t2, t22, t5, t52,
                a == b, a == c, a == d);
  }
}
