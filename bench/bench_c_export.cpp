// The shipped learned rulebase (examples/replay/learned.fll) evaluated four
// ways: swerve's engine, fuzzylite 6.0, and its C99 export in double and in
// float (`swerve export`, written and compiled at build time). Before timing,
// all evaluate the same 1,024 random points; the double export and fuzzylite
// must agree with swerve's engine to 1e-9 of each output's range (exit 1
// otherwise), and the float export's worst difference is printed. Prints the
// median us per evaluation of each (Google Benchmark, 5 repetitions; CPU and
// wall time) and their ratios to swerve's engine.
//
//   bench_c_export [google-benchmark flags]
#include <benchmark/benchmark.h>
#include <fl/Headers.h>
#include <fmt/core.h>

#include <unistd.h>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench/median_reporter.hpp"
#include "fuzzy/io/fll.hpp"

extern "C" {
#include "learned_c.h"
#include "learned_cf.h"
}

namespace fz = swerve::fuzzy;

namespace {

constexpr std::size_t n_points = 1024;

struct Fixture {
  fz::Engine ours = fz::read_fll_file(SWERVE_LEARNED_FLL);
  fz::Workspace ws = ours.make_workspace();
  std::unique_ptr<fl::Engine> theirs{fl::FllImporter().fromString(fz::to_fll(ours))};
  learned_c_state c_state{};
  learned_cf_state cf_state{};
  std::vector<double> points;  // n_points x inputs, each input over its range widened by 20%
  Fixture() {
    std::mt19937_64 rng(42);
    for (std::size_t k = 0; k < n_points; ++k) {
      for (const auto& v : ours.inputs()) {
        const double span = v.maximum - v.minimum;
        points.push_back(std::uniform_real_distribution<double>(v.minimum - 0.2 * span, v.maximum + 0.2 * span)(rng));
      }
    }
    learned_c_restart(&c_state);
    learned_cf_restart(&cf_state);
  }
  const double* point(std::size_t k) const { return &points[k * LEARNED_C_INPUTS]; }
  void fuzzylite(const double* x, double* y) {
    for (std::size_t i = 0; i < LEARNED_C_INPUTS; ++i) theirs->getInputVariable(i)->setValue(x[i]);
    theirs->process();
    for (std::size_t o = 0; o < LEARNED_C_OUTPUTS; ++o) y[o] = theirs->getOutputVariable(o)->getValue();
  }
  void c_float(const double* x, double* y) {
    float in[LEARNED_CF_INPUTS], out[LEARNED_CF_OUTPUTS];
    for (std::size_t i = 0; i < LEARNED_CF_INPUTS; ++i) in[i] = static_cast<float>(x[i]);
    learned_cf_process(in, out, &cf_state);
    for (std::size_t o = 0; o < LEARNED_CF_OUTPUTS; ++o) y[o] = out[o];
  }
};

std::unique_ptr<Fixture> fixture;

template <class F>
void run(benchmark::State& state, F evaluate) {
  double y[LEARNED_C_OUTPUTS];
  std::size_t k = 0;
  for (auto _ : state) {
    evaluate(fixture->point(k), y);
    benchmark::DoNotOptimize(y);
    k = (k + 1) % n_points;
  }
}

void BM_swerve(benchmark::State& s) {
  run(s, [](const double* x, double* y) { fixture->ours.process(x, y, fixture->ws); });
}
void BM_fuzzylite(benchmark::State& s) {
  run(s, [](const double* x, double* y) { fixture->fuzzylite(x, y); });
}
void BM_c_double(benchmark::State& s) {
  run(s, [](const double* x, double* y) { learned_c_process(x, y, &fixture->c_state); });
}
void BM_c_float(benchmark::State& s) {
  run(s, [](const double* x, double* y) { fixture->c_float(x, y); });
}

}  // namespace

int main(int argc, char** argv) {
  fixture = std::make_unique<Fixture>();
  double worst_c = 0.0, worst_fl = 0.0, worst_cf = 0.0;
  for (std::size_t k = 0; k < n_points; ++k) {
    double a[LEARNED_C_OUTPUTS], b[LEARNED_C_OUTPUTS], c[LEARNED_C_OUTPUTS], f[LEARNED_C_OUTPUTS];
    fixture->ours.process(fixture->point(k), a, fixture->ws);
    fixture->fuzzylite(fixture->point(k), b);
    learned_c_process(fixture->point(k), c, &fixture->c_state);
    fixture->c_float(fixture->point(k), f);
    for (std::size_t o = 0; o < LEARNED_C_OUTPUTS; ++o) {
      const auto& v = fixture->ours.outputs()[o];
      const double range = v.maximum - v.minimum;
      worst_fl = std::max(worst_fl, std::abs(a[o] - b[o]) / range);
      worst_c = std::max(worst_c, std::abs(a[o] - c[o]) / range);
      worst_cf = std::max(worst_cf, std::abs(a[o] - f[o]) / range);
      if (!(std::isfinite(a[o]) && std::isfinite(b[o]) && std::isfinite(c[o]) && std::isfinite(f[o]))) {
        fmt::print(stderr, "point {}: non-finite output\n", k);
        return 1;
      }
    }
  }
  fmt::print("engine: examples/replay/learned.fll, {} rules\n", fixture->ours.rule_count());
  fmt::print(
      "max difference from swerve's engine over {} points, in output ranges: fuzzylite {:.3g}, C double {:.3g}, "
      "C float {:.3g}\n",
      n_points, worst_fl, worst_c, worst_cf);
  if (!(worst_fl <= 1e-9 && worst_c <= 1e-9)) {
    fmt::print(stderr, "fuzzylite or the C export differs from swerve's engine by more than 1e-9 of range\n");
    return 1;
  }
  using Bench = void (*)(benchmark::State&);
  const std::pair<const char*, Bench> benches[] = {{"BM_swerve", BM_swerve},
                                                   {"BM_fuzzylite", BM_fuzzylite},
                                                   {"BM_c_double", BM_c_double},
                                                   {"BM_c_float", BM_c_float}};
  for (auto [name, f] : benches) {
    benchmark::RegisterBenchmark(name, f)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
  }
  benchmark::Initialize(&argc, argv);
  swerve::bench::MedianReporter reporter(::isatty(1) ? benchmark::ConsoleReporter::OO_Defaults
                                                     : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  for (auto* m : {&reporter.cpu_us, &reporter.real_us}) {
    if (!m->count("BM_swerve")) continue;
    const double ours = (*m)["BM_swerve"];
    fmt::print("median {} us per evaluation: swerve {:.3f}", m == &reporter.cpu_us ? "CPU" : "wall", ours);
    for (const char* other : {"BM_fuzzylite", "BM_c_double", "BM_c_float"}) {
      if (m->count(other))
        fmt::print(", {} {:.3f} ({:.2f}x swerve's time)", other + 3, (*m)[other], (*m)[other] / ours);
    }
    fmt::print("\n");
  }
  return 0;
}
