// The differential-evolution optimiser and its ranking (docs/method.md §6).
#include <tbb/parallel_for.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

#include "generator/optim/de.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"

using namespace swerve;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Sphere {
  std::size_t n = 5;
  double lo = -5.0, hi = 5.0;
  bool parallel = false;
  std::size_t dimension() const { return n; }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(n, lo), std::vector<double>(n, hi)};
  }
  Evaluation one(std::span<const double> x) const {
    double f = 0.0;
    for (double v : x) f += v * v;
    return {f, 0.0, false};
  }
  void evaluate(std::span<const double> m, std::size_t count, std::span<Evaluation> out) const {
    if (parallel) {
      tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) { out[i] = one(m.subspan(i * n, n)); });
    } else {
      for (std::size_t i = 0; i < count; ++i) out[i] = one(m.subspan(i * n, n));
    }
  }
};

struct Rosenbrock {
  std::size_t n = 3;
  std::size_t dimension() const { return n; }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(n, -2.0), std::vector<double>(n, 2.0)};
  }
  void evaluate(std::span<const double> m, std::size_t count, std::span<Evaluation> out) const {
    for (std::size_t i = 0; i < count; ++i) {
      const double* x = m.data() + i * n;
      double f = 0.0;
      for (std::size_t j = 0; j + 1 < n; ++j)
        f += 100.0 * (x[j + 1] - x[j] * x[j]) * (x[j + 1] - x[j] * x[j]) + (1.0 - x[j]) * (1.0 - x[j]);
      out[i] = {f, 0.0, false};
    }
  }
};

// Minimise the sum of the genes inside a small ball: 0.02% of the box volume
// is feasible (4-D, r = 0.08), so random members are almost all infeasible.
struct SmallBall {
  static constexpr std::size_t n = 4;
  static constexpr double r = 0.08;
  static constexpr double c[n] = {0.6, 0.3, 0.7, 0.5};
  std::size_t dimension() const { return n; }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(n, 0.0), std::vector<double>(n, 1.0)};
  }
  void evaluate(std::span<const double> m, std::size_t count, std::span<Evaluation> out) const {
    for (std::size_t i = 0; i < count; ++i) {
      double d2 = 0.0, f = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        const double x = m[i * n + j];
        d2 += (x - c[j]) * (x - c[j]);
        f += x;
      }
      out[i] = {f, std::max(0.0, std::sqrt(d2) - r), false};
    }
  }
};

// Every member dead, or dead on one half of the box; counts evaluate() calls.
struct Deadly {
  bool all_dead = true;
  std::vector<std::size_t>* batch_sizes = nullptr;
  std::size_t dimension() const { return 3; }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(3, 0.0), std::vector<double>(3, 1.0)};
  }
  void evaluate(std::span<const double> m, std::size_t count, std::span<Evaluation> out) const {
    if (batch_sizes) batch_sizes->push_back(count);
    for (std::size_t i = 0; i < count; ++i) out[i] = {m[i * 3 + 1], 0.0, all_dead || m[i * 3] > 0.5};
  }
};

// Every member the same: nothing ever improves; with a violation, nothing is feasible.
struct Flat {
  double violation = 0.0;
  std::size_t dimension() const { return 2; }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const { return {{0.0, 0.0}, {1.0, 1.0}}; }
  void evaluate(std::span<const double>, std::size_t count, std::span<Evaluation> out) const {
    for (std::size_t i = 0; i < count; ++i) out[i] = {1.0, violation, false};
  }
};

// A repair that snaps gene 0 onto a 0.25 grid: everything evaluated must be on it.
struct Snapped : Sphere {
  Snapped() {
    n = 2;
    lo = 0.0;
    hi = 1.0;
  }
  mutable std::size_t off_grid = 0;
  void repair(std::span<double> x) const { x[0] = std::round(x[0] * 4.0) / 4.0; }
  void evaluate(std::span<const double> m, std::size_t count, std::span<Evaluation> out) const {
    for (std::size_t i = 0; i < count; ++i) {
      if (m[i * 2] * 4.0 != std::round(m[i * 2] * 4.0)) ++off_grid;
      out[i] = one(m.subspan(i * 2, 2));
    }
  }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("better() follows the feasibility rules with dead members last", "[de]") {
  const Evaluation feas1{1.0, 0.0, false}, feas2{2.0, 0.0, false}, feas5{5.0, 0.0, false};
  const Evaluation inf01_obj0{0.0, 0.1, false}, inf01_obj2{2.0, 0.1, false}, inf02{0.0, 0.2, false};
  const Evaluation dead_good{0.0, 0.0, true}, dead_bad{9.0, 9.0, true}, inf_huge{1e9, 1e9, false};
  const Evaluation feas_nan{kNaN, 0.0, false}, inf_nan{0.0, kNaN, false};
  struct Row {
    Evaluation a, b;
    bool a_better, b_better;
  };
  const Row table[] = {
      {feas1, feas2, true, false},            // feasible: smaller objective
      {feas5, inf01_obj0, true, false},       // feasible beats any infeasible
      {inf01_obj0, inf02, true, false},       // infeasible: smaller violation
      {inf01_obj0, inf01_obj2, true, false},  // same violation: objective breaks the tie
      {inf_huge, dead_good, true, false},     // live beats dead whatever the numbers
      {dead_good, dead_bad, false, false},    // dead members are not ranked
      {feas1, feas1, false, false},           // strict
      {feas1, feas_nan, true, false},         // NaN is worse than any number
      {inf_huge, inf_nan, true, false},      {feas_nan, feas_nan, false, false},
  };
  for (const auto& row : table) {
    CHECK(better(row.a, row.b) == row.a_better);
    CHECK(better(row.b, row.a) == row.b_better);
  }

  // A strict weak order over all of them: irreflexive, asymmetric, transitive,
  // and incomparability transitive (so sorting and best-of scans are sound).
  const std::vector<Evaluation> all{feas1,     feas2,    feas5,    inf01_obj0, inf01_obj2, inf02,
                                    dead_good, dead_bad, inf_huge, feas_nan,   inf_nan};
  auto tied = [](const Evaluation& a, const Evaluation& b) { return !better(a, b) && !better(b, a); };
  for (const auto& a : all) {
    CHECK_FALSE(better(a, a));
    for (const auto& b : all) {
      CHECK_FALSE((better(a, b) && better(b, a)));
      for (const auto& c : all) {
        if (better(a, b) && better(b, c)) CHECK(better(a, c));
        if (tied(a, b) && tied(b, c)) CHECK(tied(a, c));
      }
    }
  }
}

TEST_CASE("improves() needs more than the tolerance within a class", "[de]") {
  CHECK(improves({1.0, 0.0, false}, {1.1, 0.0, false}, 0.05));
  CHECK_FALSE(improves({1.0, 0.0, false}, {1.01, 0.0, false}, 0.05));
  CHECK(improves({9.0, 0.0, false}, {0.0, 1e-12, false}, 0.05));  // became feasible
  CHECK(improves({9.0, 9.0, false}, {0.0, 0.0, true}, 0.05));     // came alive
  CHECK_FALSE(improves({1.0, 0.30, false}, {1.0, 0.31, false}, 0.05));
  CHECK(improves({1.0, 0.2, false}, {1.0, 0.31, false}, 0.05));
  CHECK_FALSE(improves({2.0, 0.0, false}, {1.0, 0.0, false}, 0.0));  // worse never improves
}

TEST_CASE("improves() with a violation fraction: a miss must shrink by that fraction, a feasible objective need not",
          "[de]") {
  // Infeasible: 10.0 -> 9.95 is 0.5%, under a 1% fraction; 10.0 -> 9.8 is 2%.
  CHECK_FALSE(improves({0.5, 9.95, false}, {0.5, 10.0, false}, 1e-9, 0.01));
  CHECK(improves({0.5, 9.8, false}, {0.5, 10.0, false}, 1e-9, 0.01));
  CHECK(improves({0.5, 9.95, false}, {0.5, 10.0, false}, 1e-9, 0.0));  // without it, any decrease counts
  // Becoming feasible always counts; among feasible members the fraction plays no part.
  CHECK(improves({0.5, 0.0, false}, {0.5, 1e-3, false}, 1e-9, 0.5));
  CHECK(improves({0.499, 0.0, false}, {0.5, 0.0, false}, 1e-9, 0.5));
}

TEST_CASE("Rng is the reference xoshiro256** seeded by splitmix64", "[de][random]") {
  // splitmix64's first output for state 0 (Vigna's reference implementation).
  CHECK(mix64(kGoldenGamma) == 0xE220A8397B1DCDAFULL);
  // Golden values (checked against a transcription of the reference C): every
  // stored dataset depends on these streams, so a change here must be deliberate.
  Rng golden(42);
  CHECK(golden.next() == 0x15780B2E0C2EC716ULL);
  CHECK(golden.next() == 0x6104D9866D113A7EULL);
  CHECK(golden.next() == 0xAE17533239E499A1ULL);
  const double case_values[] = {22.2, 25.0};
  CHECK(derive_seed(1, case_values) == 0x1D217BEB27175DE8ULL);
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    CHECK(x == b.next());
    differs = differs || x != c.next();
  }
  CHECK(differs);

  Rng r(7);
  std::vector<int> counts(7, 0);
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < 70000; ++i) {
    const double u = r.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    REQUIRE(u * 0x1.0p53 == std::floor(u * 0x1.0p53));  // on the 2^-53 grid, so 1 - u is exact
    ++counts[r.below(7)];
  }
  CHECK(lo >= 0.0);
  CHECK(hi < 1.0);
  CHECK(lo < 1e-3);
  CHECK(hi > 1.0 - 1e-3);
  for (int k : counts) CHECK(std::abs(k - 10000) < 500);  // sd ~ 93
  CHECK(r.below(1) == 0);
}

TEST_CASE("derive_seed is stable, order-sensitive and ignores the sign of zero", "[de][random]") {
  const std::vector<double> p{80.0 / 3.6, 25.0, 0.0, 1.0};
  const std::vector<double> swapped{25.0, 80.0 / 3.6, 0.0, 1.0};
  const std::vector<double> minus_zero{80.0 / 3.6, 25.0, -0.0, 1.0};
  const std::vector<double> shorter{80.0 / 3.6, 25.0, 0.0};
  CHECK(derive_seed(1, p) == derive_seed(1, p));
  CHECK(derive_seed(1, p) != derive_seed(2, p));
  CHECK(derive_seed(1, p) != derive_seed(1, swapped));
  CHECK(derive_seed(1, p) != derive_seed(1, shorter));
  CHECK(derive_seed(1, p) == derive_seed(1, minus_zero));
  CHECK(derive_seed(1, {}) != derive_seed(2, {}));
}

TEST_CASE("same seed gives the same result bit for bit, whatever the threading", "[de]") {
  DeSettings s;
  s.generations = 60;
  s.dither = true;
  Sphere serial, parallel;
  parallel.parallel = true;
  const DeResult a = differential_evolution(serial, s, 1234);
  const DeResult b = differential_evolution(parallel, s, 1234);
  const DeResult c = differential_evolution(serial, s, 1235);
  CHECK(same_bits(a.best_x, b.best_x));
  CHECK(same_bits(a.population, b.population));
  CHECK(std::memcmp(&a.best.objective, &b.best.objective, sizeof(double)) == 0);
  CHECK(a.evaluations == b.evaluations);
  REQUIRE(a.history.size() == b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) CHECK(a.history[g].best_objective == b.history[g].best_objective);
  CHECK_FALSE(same_bits(a.best_x, c.best_x));
  CHECK(a.best.objective != c.best.objective);
}

TEST_CASE("converges on the sphere and on Rosenbrock", "[de]") {
  SECTION("sphere, 5-D") {
    DeSettings s;
    s.generations = 400;
    s.stall_generations = 0;
    const DeResult r = differential_evolution(Sphere{}, s, 11);
    CHECK(r.best.objective < 1e-12);
    for (double x : r.best_x) CHECK(std::abs(x) < 1e-6);
    for (std::size_t g = 1; g < r.history.size(); ++g)  // elitist: the best never gets worse
      CHECK(r.history[g].best_objective <= r.history[g - 1].best_objective);
  }
  SECTION("Rosenbrock, 2-D and 4-D") {
    for (std::size_t n : {2u, 4u}) {
      DeSettings s;
      s.generations = 800;  // ~3x what seeds 1-5 need (50-250)
      s.stall_generations = 0;
      const DeResult r = differential_evolution(Rosenbrock{n}, s, 5);
      CHECK(r.best.objective < 1e-10);
      for (double x : r.best_x) CHECK(x == Approx(1.0).margin(1e-4));
    }
  }
}

TEST_CASE("a small feasible region is found and its optimum approached", "[de]") {
  DeSettings s;
  s.generations = 400;
  const DeResult r = differential_evolution(SmallBall{}, s, 3);
  CHECK_FALSE(r.history.front().best_feasible);  // random members miss the ball...
  CHECK(r.best.violation == 0.0);                // ...the search ends inside it
  CHECK(r.history.back().best_feasible);
  // Optimum on the ball's surface towards -(1,1,1,1): sum(c) - 2 r.
  CHECK(r.best.objective == Approx(2.1 - 2.0 * SmallBall::r).margin(1e-4));
}

TEST_CASE("dead members are replaced at the set probability", "[de]") {
  DeSettings s;
  s.generations = 500;
  s.stall_generations = 0;
  SECTION("all dead: binomial count") {
    const DeResult r = differential_evolution(Deadly{}, s, 99);
    const double n = 40.0 * 500.0, p = 0.05;
    CHECK(std::abs(static_cast<double>(r.death_replacements) - n * p) < 5.0 * std::sqrt(n * p * (1 - p)));
    CHECK(r.best.dead);
    CHECK_FALSE(r.history.back().best_alive);
  }
  SECTION("probability 0 and 1") {
    s.generations = 20;
    s.death_replacement = 0.0;
    CHECK(differential_evolution(Deadly{}, s, 1).death_replacements == 0);
    s.death_replacement = 1.0;
    CHECK(differential_evolution(Deadly{}, s, 1).death_replacements == 40 * 20);
  }
  SECTION("only dead members are replaced") {
    s.generations = 100;
    s.death_replacement = 0.5;
    const DeResult r = differential_evolution(Deadly{false}, s, 8);
    std::size_t replaced = 0;
    for (std::size_t g = 1; g < r.history.size(); ++g) {
      CHECK(r.history[g].replaced <= r.history[g - 1].dead);
      replaced += r.history[g].replaced;
    }
    CHECK(replaced == r.death_replacements);
    CHECK(replaced > 0);
    CHECK_FALSE(r.best.dead);
    CHECK(r.best_x[0] <= 0.5);
  }
}

TEST_CASE("stopping rules: stall, generation and evaluation budgets", "[de]") {
  DeSettings s;
  SECTION("nothing ever improves: stops after stall_generations") {
    const DeResult r = differential_evolution(Flat{}, s, 1);
    CHECK(r.stop == StopReason::stalled);
    CHECK(r.generations == s.stall_generations);
    CHECK(r.history.size() == s.stall_generations + 1);
    CHECK(to_string(r.stop) == "stalled");
  }
  SECTION("stall rule off: the whole budget") {
    s.stall_generations = 0;
    s.generations = 50;
    const DeResult r = differential_evolution(Flat{}, s, 1);
    CHECK(r.stop == StopReason::generation_budget);
    CHECK(r.generations == 50);
    CHECK(r.evaluations == 40 * 51);
  }
  SECTION("evaluation budget counts the initial population") {
    s.max_evaluations = 415;
    const DeResult r = differential_evolution(Sphere{}, s, 1);
    CHECK(r.stop == StopReason::evaluation_budget);
    CHECK(r.evaluations == 400);
    CHECK(r.generations == 9);
  }
  SECTION("an improving search does not stall early") {
    s.generations = 100;
    const DeResult r = differential_evolution(Sphere{}, s, 1);
    CHECK(r.stop == StopReason::generation_budget);
  }
  SECTION("a feasible best gets the feasible budget and stall rule") {
    s.stall_generations = 0;
    s.generations = 50;
    s.feasible_generations = 80;
    CHECK(differential_evolution(Sphere{}, s, 1).generations == 80);
    s.stall_generations = 10;
    s.feasible_stall_generations = 25;
    const DeResult flat = differential_evolution(Flat{}, s, 1);  // feasible, never improving
    CHECK(flat.stop == StopReason::stalled);
    CHECK(flat.generations == 25);
  }
  SECTION("while no member is feasible, the ordinary budget and stall rule") {
    s.feasible_generations = 500;
    s.feasible_stall_generations = 400;
    const DeResult stalled = differential_evolution(Flat{1.0}, s, 1);
    CHECK(stalled.stop == StopReason::stalled);
    CHECK(stalled.generations == s.stall_generations);
    s.stall_generations = 0;
    s.generations = 35;
    CHECK(differential_evolution(Flat{1.0}, s, 1).generations == 35);
  }
}

TEST_CASE("evaluate() receives whole generations as one batch", "[de]") {
  std::vector<std::size_t> sizes;
  DeSettings s;
  s.population = 17;
  s.generations = 25;
  s.stall_generations = 0;
  const DeResult r = differential_evolution(Deadly{false, &sizes}, s, 4);
  CHECK(sizes.size() == r.generations + 1);
  for (std::size_t n : sizes) CHECK(n == 17);
  CHECK(r.evaluations == 17 * sizes.size());
}

TEST_CASE("repair is applied to every member evaluated; seeds are used", "[de]") {
  DeSettings s;
  s.generations = 30;
  Snapped p;
  const DeResult r = differential_evolution(p, s, 2);
  CHECK(p.off_grid == 0);
  CHECK(r.best_x[0] == 0.0);

  // A seeded optimum is the best from generation 0 on.
  const std::vector<double> seed_member{0.0, 0.0, 0.0, 0.0, 0.0};
  s.generations = 0;
  const DeResult w = differential_evolution(Sphere{}, s, 2, seed_member);
  CHECK(w.best.objective == 0.0);
  CHECK(w.population.size() == 40 * 5);
}

TEST_CASE("invalid settings and seeds are input errors", "[de]") {
  auto run = [](DeSettings s, std::vector<double> seeds = {}) { return differential_evolution(Sphere{}, s, 1, seeds); };
  DeSettings s;
  s.population = 2;
  CHECK_THROWS_AS(run(s), InputError);
  s = {};
  s.crossover_rate = 1.5;
  CHECK_THROWS_AS(run(s), InputError);
  s = {};
  s.dither = true;
  s.weight_f_lo = 0.9;
  s.weight_f_hi = 0.5;
  CHECK_THROWS_AS(run(s), InputError);
  s = {};
  s.max_evaluations = 10;
  CHECK_THROWS_AS(run(s), InputError);
  CHECK_THROWS_AS(run({}, std::vector<double>(7, 0.0)), InputError);  // not whole members
  CHECK_THROWS_AS(run({}, std::vector<double>(5, kNaN)), InputError);
  CHECK_THROWS_WITH(run(DeSettings{.population = 2}), Catch::Contains("population"));
}
