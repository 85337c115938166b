// Simulation-core speed: one derivative, one RK4 step, a whole 10 s lane
// change, for each model, on the scalar reference path and the SIMD batch
// path, and the naive anchor (bench/anchor/: the single-track model in plain
// scalar code, -O2 -march=native). Counters report RK4 steps per second (of
// one core: run it alone); the end of every run prints each single-track
// benchmark's steps per second over the anchor's (medians when repeated).
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "bench/anchor/single_track_anchor.hpp"
#include "generator/sim/batch_runner.hpp"
#include "generator/sim/rk4.hpp"
#include "generator/sim/simulate.hpp"

using namespace swerve;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

Input lane_change(double t) {
  if (t < 0.5 || t > 3.5) return {};
  return {4.0 * deg * std::sin(2.0 * std::numbers::pi * (t - 0.5) / 3.0), 0.0};
}

// range(0): 0 the single-track model, 1 the point model, 2 the double-track model.
Model model_of(const benchmark::State& st) {
  constexpr Model models[] = {Model::single_track, Model::point, Model::double_track};
  return models[st.range(0)];
}
void label(benchmark::State& st) { st.SetLabel(std::string(to_string(model_of(st)))); }

void BM_Derivative(benchmark::State& st) {
  const Model m = model_of(st);
  const ModelParams p = resolve_model_params(VehicleConfig{}, Surface::dry, 25.0);
  State s{0, 0, 0.01, 25.0, -0.3, 0.2};
  Input u{0.05, 0.0};
  for (auto _ : st) {
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(model_derivative(m, s, u, p));
  }
  label(st);
}

// The anchor's RK4 step; `max_diff_vs_product` is the largest state difference
// from the product's own RK4 of the model after 2 s at a constant steer and
// brake: the two are the same equations.
void BM_AnchorRk4Step(benchmark::State& st) {
  const ModelParams p = resolve_model_params(VehicleConfig{}, Surface::dry, 25.0);
  anchor::AnchorState a{0, 0, 0, 25.0, 0, 0};
  const double dt = default_step_s;
  for (auto _ : st) {
    a = anchor::rk4_step(a, 0.02, 0.0, dt, p);
    benchmark::DoNotOptimize(a);
  }
  anchor::AnchorState x{0, 0, 0, 25.0, 0, 0};
  State y{0, 0, 0, 25.0, 0, 0};
  const Input u{0.03, 2000.0};
  for (int k = 0; k < 2000; ++k) {
    x = anchor::rk4_step(x, u.steer_rad, u.brake_n, dt, p);
    y = rk4_step(y, u, u, dt, [&](const State& s, const Input& in, Forces* f) { return derivative(s, in, p, f); });
  }
  st.counters["max_diff_vs_product"] =
      std::max({std::fabs(x.x - y.x_m), std::fabs(x.y - y.y_m), std::fabs(x.psi - y.psi_rad),
                std::fabs(x.vx - y.vx_mps), std::fabs(x.vy - y.vy_mps), std::fabs(x.r - y.r_radps)});
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.SetLabel("single-track anchor");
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

void BM_BatchLaneChange10s(benchmark::State& st, LaneKernel kernel) {
  const auto members = static_cast<std::size_t>(st.range(1));
  BatchRunner runner(model_of(st), VehicleConfig{}, Surface::dry, 25.0, default_step_s, {}, kernel);
  LaneChangeClient client;
  for (auto _ : st) runner.run(members, 10000, client);
  st.counters["steps_per_s"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * 10000.0 * static_cast<double>(members), benchmark::Counter::kIsRate);
  st.SetLabel(std::string(to_string(model_of(st))) + " " + std::string(kernel.name));
}

// The search's case: members cut at scattered steps (member i after
// ((17 i) mod 40 + 1) / 40 of the 10 s), so a lane that idled until its
// register's longest-lived member ended would waste about half its steps.
// steps_per_s counts the steps the members take.
struct StaggeredCutClient {
  std::vector<std::size_t> life, taken;
  explicit StaggeredCutClient(std::size_t members) : taken(members, 0) {
    for (std::size_t i = 0; i < members; ++i) life.push_back(10000 * ((17 * i) % members + 1) / members);
  }
  Input command(std::size_t i, double t) { return lane_change(t - 0.001 * static_cast<double>(i)); }
  bool observe(std::size_t i, const LaneSample& s) {
    benchmark::DoNotOptimize(s.ay_mps2);
    return ++taken[i] < life[i];
  }
  void finish(std::size_t, const LaneSample& s) { benchmark::DoNotOptimize(s.state.y_m); }
};

void BM_BatchStaggeredCut(benchmark::State& st, LaneKernel kernel) {
  const auto members = static_cast<std::size_t>(st.range(1));
  BatchRunner runner(model_of(st), VehicleConfig{}, Surface::dry, 25.0, default_step_s, {}, kernel);
  StaggeredCutClient client(members);
  double steps = 0.0;
  for (auto _ : st) {
    std::fill(client.taken.begin(), client.taken.end(), 0);
    runner.run(members, 10000, client);
    for (std::size_t n : client.taken) steps += static_cast<double>(n);
  }
  st.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  st.SetLabel(std::string(to_string(model_of(st))) + " " + std::string(kernel.name));
}
}  // namespace

// Prints the console report, then each single-track benchmark's steps per
// second over the anchor's, and each double-track benchmark's over the same
// benchmark's on the single-track model.
class AnchorRatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const auto c = r.counters.find("steps_per_s");
      if (c == r.counters.end() || r.error_occurred) continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (r.run_type == Run::RT_Aggregate && !median) continue;
      if (median || !rates_.contains(r.run_name.function_name + r.run_name.args))
        rates_[r.run_name.function_name + r.run_name.args] = c->second.value;
      if (r.report_label.find("single-track") != std::string::npos)
        labels_[r.run_name.function_name + r.run_name.args] = r.benchmark_name();
      if (r.report_label.find("double-track") != std::string::npos)
        double_track_[r.run_name.function_name + r.run_name.args] = {
            r.benchmark_name(), r.run_name.function_name + "0" + r.run_name.args.substr(1)};
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto anchor = rates_.find("BM_AnchorRk4Step");
    if (anchor == rates_.end()) return;
    fmt::print("\nsingle-track steps per second over the anchor's ({:.3g} steps/s):\n", anchor->second);
    for (const auto& [key, name] : labels_)
      if (key != anchor->first) fmt::print("  {:<44} {:6.2f}x\n", name, rates_[key] / anchor->second);
    fmt::print("\ndouble-track steps per second over the single-track model's in the same benchmark:\n");
    for (const auto& [key, pair] : double_track_)
      if (rates_.contains(pair.second)) fmt::print("  {:<44} {:6.2f}\n", pair.first, rates_[key] / rates_[pair.second]);
  }

 private:
  std::map<std::string, double> rates_;
  std::map<std::string, std::string> labels_;
  std::map<std::string, std::pair<std::string, std::string>> double_track_;  // name, single-track key
};

BENCHMARK(BM_Derivative)->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(BM_AnchorRk4Step);
BENCHMARK(BM_Rk4Step)->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(BM_LaneChange10s)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
int main(int argc, char** argv) {
  // The batch benchmarks, once per kernel this CPU runs (widest first).
  for (const LaneKernel& k : lane_kernels()) {
    const std::string arch(k.name);
    benchmark::RegisterBenchmark(("BM_BatchLaneChange10s_" + arch).c_str(), BM_BatchLaneChange10s, k)
        ->Args({0, 40})
        ->Args({1, 40})
        ->Args({2, 40})
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_BatchStaggeredCut_" + arch).c_str(), BM_BatchStaggeredCut, k)
        ->Args({0, 40})
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  AnchorRatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
