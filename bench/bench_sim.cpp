// Simulation-core speed: one derivative, one RK4 step, a whole 10 s lane
// change, for both models, on the scalar reference path and the SIMD batch
// path. Counters report RK4 steps per second (of one core: run it alone).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "generator/sim/batch_runner.hpp"
#include "generator/sim/simulate.hpp"

using namespace swerve;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

Input lane_change(double t) {
  if (t < 0.5 || t > 3.5) return {};
  return {4.0 * deg * std::sin(2.0 * std::numbers::pi * (t - 0.5) / 3.0), 0.0};
}

Model model_of(const benchmark::State& st) { return st.range(0) == 0 ? Model::single_track : Model::point; }
void label(benchmark::State& st) { st.SetLabel(std::string(to_string(model_of(st)))); }

void BM_Derivative(benchmark::State& st) {
  const Model m = model_of(st);
  const SingleTrackParams p = resolve_single_track(VehicleConfig{}, Surface::dry, 25.0);
  State s{0, 0, 0.01, 25.0, -0.3, 0.2};
  Input u{0.05, 0.0};
  for (auto _ : st) {
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(model_derivative(m, s, u, p));
  }
  label(st);
}

void BM_Rk4Step(benchmark::State& st) {
  Simulator sim(model_of(st), VehicleConfig{}, Surface::dry, 25.0, default_step_s);
  for (auto _ : st) {
    sim.step({0.02, 0.0});
    benchmark::DoNotOptimize(sim.state());
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  label(st);
}

// A whole 10 s lane change at the default 1 ms step, sampled every 10 ms.
void BM_LaneChange10s(benchmark::State& st) {
  Scenario sc;
  sc.speed_mps = 25.0;
  SimSettings set;
  for (auto _ : st) benchmark::DoNotOptimize(simulate(model_of(st), VehicleConfig{}, sc, set, lane_change));
  st.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * 10000.0, benchmark::Counter::kIsRate);
  label(st);
}

// The same 10 s lane change for a population of range(1) members at once.
struct LaneChangeClient {
  Input command(std::size_t i, double t) { return lane_change(t - 0.001 * static_cast<double>(i)); }
  bool observe(std::size_t, const LaneSample& s) {
    benchmark::DoNotOptimize(s.ay_mps2);
    return true;
  }
  void finish(std::size_t, const LaneSample& s) { benchmark::DoNotOptimize(s.state.y_m); }
};

void run_batch(benchmark::State& st, StepLanesFn kernel, const char* name) {
  const auto members = static_cast<std::size_t>(st.range(1));
  BatchRunner runner(model_of(st), VehicleConfig{}, Surface::dry, 25.0, default_step_s, {}, kernel);
  LaneChangeClient client;
  for (auto _ : st) runner.run(members, 10000, client);
  st.counters["steps_per_s"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * 10000.0 * static_cast<double>(members), benchmark::Counter::kIsRate);
  st.SetLabel(std::string(to_string(model_of(st))) + " " + name);
}

void BM_BatchLaneChange10s(benchmark::State& st) { run_batch(st, step_lanes_kernel(), step_lanes_kernel_name()); }
void BM_BatchLaneChange10sSse2(benchmark::State& st) { run_batch(st, step_lanes_sse2(), "sse2"); }
}  // namespace

BENCHMARK(BM_Derivative)->Arg(0)->Arg(1);
BENCHMARK(BM_Rk4Step)->Arg(0)->Arg(1);
BENCHMARK(BM_LaneChange10s)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchLaneChange10s)->Args({0, 40})->Args({1, 40})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchLaneChange10sSse2)->Args({0, 40})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
