// swerve's fuzzy engine against fuzzylite 6.0 (the library behind the
// reference binary) on a representative rulebase: Wang–Mendel over random
// samples, 5 inputs x 5 terms, 2 outputs x 5 terms, centroid resolution 200.
// Before timing, both evaluate the same points and must agree to 1e-9
// (relative); the program exits 1 otherwise. Prints the median us per
// evaluation of each (Google Benchmark, 5 repetitions; CPU and wall time)
// and their ratio.
//
//   bench_fuzzylite [--samples N] [google-benchmark flags]
#include <benchmark/benchmark.h>
#include <fl/Headers.h>
#include <fmt/core.h>

#include <unistd.h>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench/median_reporter.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/wang_mendel.hpp"

namespace fz = swerve::fuzzy;

namespace {

constexpr std::size_t n_inputs = 5, n_points = 1024;

fz::Engine build_engine(std::size_t samples) {
  std::vector<fz::FitVariable> in;
  for (std::size_t i = 0; i < n_inputs; ++i) in.push_back({fmt::format("x{}", i + 1), 0.0, 1.0, 5});
  const std::vector<fz::FitVariable> out = {{"steer", -1.0, 1.0, 5, 0.0}, {"brake", 0.0, 1.0, 5, 0.0}};
  std::mt19937_64 rng(2013);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> xs, ys;
  for (std::size_t s = 0; s < samples; ++s) {
    double x[n_inputs];
    for (double& v : x) v = U(rng);
    xs.insert(xs.end(), x, x + n_inputs);
    ys.push_back(std::tanh(2.0 * (x[0] - x[1]) + x[2] * x[3] - 0.5 * x[4]));
    ys.push_back(std::clamp(x[0] * x[4] + 0.3 * std::sin(6.0 * x[2]) + 0.2, 0.0, 1.0));
  }
  return fz::wang_mendel(in, out, xs, ys, {"bench", 200});
}

struct Fixture {
  fz::Engine ours;
  fz::Workspace ws;
  std::unique_ptr<fl::Engine> theirs;
  std::vector<double> points;  // n_points x n_inputs
  explicit Fixture(std::size_t samples) : ours(build_engine(samples)), ws(ours.make_workspace()) {
    theirs.reset(fl::FllImporter().fromString(fz::to_fll(ours)));
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (std::size_t k = 0; k < n_points * n_inputs; ++k) points.push_back(U(rng));
  }
  void fuzzylite(const double* x, double* y) {
    for (std::size_t i = 0; i < n_inputs; ++i) theirs->getInputVariable(i)->setValue(x[i]);
    theirs->process();
    for (std::size_t o = 0; o < theirs->numberOfOutputVariables(); ++o) y[o] = theirs->getOutputVariable(o)->getValue();
  }
};

std::unique_ptr<Fixture> fixture;

void BM_swerve(benchmark::State& state) {
  double y[2];
  std::size_t k = 0;
  for (auto _ : state) {
    fixture->ours.process(&fixture->points[k * n_inputs], y, fixture->ws);
    benchmark::DoNotOptimize(y);
    k = (k + 1) % n_points;
  }
}

void BM_fuzzylite(benchmark::State& state) {
  double y[2];
  std::size_t k = 0;
  for (auto _ : state) {
    fixture->fuzzylite(&fixture->points[k * n_inputs], y);
    benchmark::DoNotOptimize(y);
    k = (k + 1) % n_points;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t samples = 400;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--samples") && i + 1 < argc)
      samples = std::stoul(argv[++i]);
    else
      rest.push_back(argv[i]);
  }
  int rest_argc = static_cast<int>(rest.size());
  fixture = std::make_unique<Fixture>(samples);

  double worst = 0.0;
  std::size_t defaults = 0;
  for (std::size_t k = 0; k < n_points; ++k) {
    double a[2], b[2];
    fixture->ours.process(&fixture->points[k * n_inputs], a, fixture->ws);
    fixture->fuzzylite(&fixture->points[k * n_inputs], b);
    for (int o = 0; o < 2; ++o) {
      if (!(std::isfinite(a[o]) && std::isfinite(b[o]))) {
        fmt::print(stderr, "point {}: non-finite output ({} vs {})\n", k, a[o], b[o]);
        return 1;
      }
      worst = std::max(worst, std::abs(a[o] - b[o]) / std::max(std::abs(b[o]), 1e-300));
      defaults += a[o] == 0.0;
    }
  }
  fmt::print("engine: {} rules, {} inputs x 5 terms, 2 outputs x 5 terms, centroid resolution 200\n",
             fixture->ours.rule_count(), n_inputs);
  fmt::print(
      "outputs on {} random points: max relative difference swerve vs fuzzylite = {:.3g} ({} of {} outputs "
      "at the default)\n",
      n_points, worst, defaults, 2 * n_points);
  if (!(worst <= 1e-9)) {
    fmt::print(stderr, "outputs differ by more than 1e-9 relative\n");
    return 1;
  }

  benchmark::RegisterBenchmark("BM_swerve", BM_swerve)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
  benchmark::RegisterBenchmark("BM_fuzzylite", BM_fuzzylite)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
  benchmark::Initialize(&rest_argc, rest.data());
  swerve::bench::MedianReporter reporter(::isatty(1) ? benchmark::ConsoleReporter::OO_Defaults
                                                     : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (reporter.cpu_us.count("BM_swerve") && reporter.cpu_us.count("BM_fuzzylite")) {
    // CPU time is the fairer figure on a shared machine; wall time for reference.
    for (auto* m : {&reporter.cpu_us, &reporter.real_us}) {
      const double ours = (*m)["BM_swerve"], theirs = (*m)["BM_fuzzylite"];
      fmt::print("median {} us per evaluation: swerve {:.3f}, fuzzylite {:.3f}; swerve is {:.1f}x faster\n",
                 m == &reporter.cpu_us ? "CPU" : "wall", ours, theirs, theirs / ours);
    }
  }
  return 0;
}
