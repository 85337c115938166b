// The CMA-ES refinement (generator/optim/cmaes.hpp) and its stage in solve().
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <vector>

#include "generator/manoeuvre/solve.hpp"
#include "generator/optim/cmaes.hpp"
#include "generator/sweep/estimate.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"
#include "tests/case_fixture.hpp"

using namespace swerve;

namespace {

// A rotated ellipsoid of condition 1e4 with its minimum at 0.3 in every gene:
// a narrow diagonal valley that coordinate-wise steps cross slowly.
struct RotatedEllipsoid {
  std::size_t n = 6;
  mutable std::size_t outside = 0;  // members evaluated outside the box
  std::size_t dimension() const { return n; }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(n, 0.0), std::vector<double>(n, 1.0)};
  }
  Evaluation one(const double* x) const {
    // Rotation: y = H (x - 0.3) with the Householder reflection H = I - 2 u u^T, u = 1/sqrt(n).
    double s = 0.0;
    for (std::size_t j = 0; j < n; ++j) s += x[j] - 0.3;
    double f = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double y = (x[j] - 0.3) - 2.0 * s / static_cast<double>(n);
      f += std::pow(1e4, static_cast<double>(j) / static_cast<double>(n - 1)) * y * y;
    }
    return {f, 0.0, false};
  }
  void evaluate(std::span<const double> m, std::size_t count, std::span<Evaluation> out) const {
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t j = 0; j < n; ++j)
        if (m[i * n + j] < 0.0 || m[i * n + j] > 1.0) ++outside;
      out[i] = one(m.data() + i * n);
    }
  }
};

// Minimise x0 + x1 in [0, 1]^2 with x0^2 + x1^2 >= 0.5 (violation: the
// shortfall): the optimum lies on the constraint and a bound, at
// (sqrt(0.5), 0) or (0, sqrt(0.5)).
struct OnTheBoundary {
  std::size_t dimension() const { return 2; }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const { return {{0.0, 0.0}, {1.0, 1.0}}; }
  void evaluate(std::span<const double> m, std::size_t count, std::span<Evaluation> out) const {
    for (std::size_t i = 0; i < count; ++i) {
      const double x0 = m[2 * i], x1 = m[2 * i + 1];
      out[i] = {x0 + x1, std::max(0.0, 0.5 - (x0 * x0 + x1 * x1)), false};
    }
  }
};

// A population about `centre` with spread `s` in every gene, drawn from `seed`.
std::vector<double> cloud(std::size_t n, std::size_t k, double centre, double s, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> pop(n * k);
  for (double& v : pop) v = centre + rng.uniform(-s, s);
  return pop;
}

template <class P>
Evaluation evaluated(const P& p, const std::vector<double>& x) {
  Evaluation e;
  p.evaluate(x, 1, std::span(&e, 1));
  return e;
}

}  // namespace

TEST_CASE("cmaes: refines along a rotated narrow valley and never leaves the box", "[cmaes]") {
  const RotatedEllipsoid p;
  const std::vector<double> start(p.n, 0.8);
  const Evaluation e0 = evaluated(p, start);
  CmaesSettings s;
  s.generations = 400;
  const CmaesResult r = cmaes_refine(p, s, 7, start, e0, cloud(p.n, 40, 0.8, 0.1, 1));
  CHECK(e0.objective > 1.0);
  CHECK(r.best.objective < 1e-8);
  for (double x : r.best_x) CHECK(x == Approx(0.3).margin(1e-3));
  CHECK(p.outside == 0);
  CHECK(r.evaluations == s.lambda * r.generations);
  REQUIRE(r.history.size() == r.generations + 1);
  for (std::size_t g = 1; g < r.history.size(); ++g)
    CHECK(r.history[g].best_objective <= r.history[g - 1].best_objective);  // the best ever, never lost
}

TEST_CASE("cmaes: feasibility first: a feasible start stays feasible and walks the constraint to the optimum",
          "[cmaes]") {
  const OnTheBoundary p;
  const std::vector<double> start{0.9, 0.9};
  const Evaluation e0 = evaluated(p, start);
  REQUIRE(feasible(e0));
  CmaesSettings s;
  s.generations = 300;
  const CmaesResult r = cmaes_refine(p, s, 3, start, e0, cloud(2, 20, 0.9, 0.05, 2));
  REQUIRE(feasible(r.best));
  CHECK(r.best.objective == Approx(std::sqrt(0.5)).margin(1e-4));
  CHECK(std::min(r.best_x[0], r.best_x[1]) == Approx(0.0).margin(1e-4));
}

TEST_CASE("cmaes: the same seed gives the same bytes; another seed another path", "[cmaes]") {
  const RotatedEllipsoid p;
  const std::vector<double> start(p.n, 0.7);
  const Evaluation e0 = evaluated(p, start);
  CmaesSettings s;
  s.generations = 30;
  const auto pop = cloud(p.n, 40, 0.7, 0.1, 4);
  const CmaesResult a = cmaes_refine(p, s, 11, start, e0, pop), b = cmaes_refine(p, s, 11, start, e0, pop),
                    c = cmaes_refine(p, s, 12, start, e0, pop);
  REQUIRE(a.best_x.size() == b.best_x.size());
  CHECK(std::memcmp(a.best_x.data(), b.best_x.data(), a.best_x.size() * sizeof(double)) == 0);
  CHECK(a.best.objective == b.best.objective);
  CHECK(a.best_x != c.best_x);
}

TEST_CASE("cmaes: bad settings are refused by name", "[cmaes]") {
  CmaesSettings s;
  s.lambda = 3;
  CHECK_THROWS_WITH(validate(s), Catch::Contains("refine_lambda") && Catch::Contains("at least 4"));
  s = {};
  s.spread = 0.0;
  CHECK_THROWS_WITH(validate(s), Catch::Contains("refine_spread"));
  SolveSettings solve_settings;
  solve_settings.refine.lambda = 2;
  CHECK_THROWS_WITH(validate(solve_settings), Catch::Contains("refine_lambda"));
}

TEST_CASE("cmaes: in solve, the refined search is never worse than the search alone, and counts its evaluations",
          "[cmaes]") {
  const CaseSpec c = test::at_multiple(test::static_case(90, 1), 1.6);
  SolveSettings plain;
  plain.polish.method = PolishMethod::none;
  SolveSettings refined = plain;
  refined.refine.generations = 40;
  const SolveResult a = solve(c, plain), b = solve(c, refined);
  REQUIRE(feasible(a.search.best));
  CHECK(!better(a.search.best, b.search.best));
  CHECK(b.search.evaluations > a.search.evaluations);
  CHECK(b.search.evaluations <= a.search.evaluations + refined.refine.lambda * refined.refine.generations);
  CHECK(b.assessment.outcome == Outcome::success);
  // The refinement's generations go on the record, as one more search.
  CHECK(!a.refinement_search);
  REQUIRE(b.refinement_search);
  const std::vector<DeGeneration>& h = b.search.history;
  const auto first =
      std::find_if(h.begin(), h.end(), [&](const DeGeneration& g) { return g.search == *b.refinement_search; });
  REQUIRE(first != h.begin());
  REQUIRE(first != h.end());
  CHECK(std::prev(first)->search + 1 == *b.refinement_search);
  CHECK(first->generation == std::prev(first)->generation + 1);
  for (auto g = first; g != h.end(); ++g) {
    CHECK(g->search == *b.refinement_search);
    if (g != first) CHECK(g->generation == std::prev(g)->generation + 1);
    CHECK(g->evaluations > std::prev(g)->evaluations);
    CHECK(g->best_objective <= std::prev(g)->best_objective);  // its best only improves
  }
  CHECK(h.back().evaluations == b.search.evaluations);
  CHECK(h.back().best_objective == b.search.best.objective);
  // The DE part of the record is the search alone's.
  REQUIRE(static_cast<std::size_t>(first - h.begin()) == a.search.history.size());
  for (std::size_t k = 0; k < a.search.history.size(); ++k) {
    CHECK(h[k].generation == a.search.history[k].generation);
    CHECK(h[k].best_objective == a.search.history[k].best_objective);
  }
}

TEST_CASE("searches: further refined searches run once a search solved, join the re-ranking, go on the record",
          "[solve][searches]") {
  SolveSettings one;
  one.polish.method = PolishMethod::none;  // so that the result is the best judged candidate
  one.refine.generations = 20;
  one.refine.lambda = 8;
  SolveSettings three = one;
  three.searches = 3;
  const CaseSpec c = test::at_multiple(test::static_case(90, 1), 1.6);
  const SolveResult a = solve(c, one), b = solve(c, three);
  REQUIRE(feasible(a.search.best));
  REQUIRE(a.assessment.outcome == Outcome::success);
  REQUIRE(a.refinement_search);
  // The first search and its refinement are the one search's, then two more follow, each refined.
  REQUIRE(b.refinement_search == a.refinement_search);
  REQUIRE(b.search.history.size() > a.search.history.size());
  for (std::size_t k = 0; k < a.search.history.size(); ++k) {
    CHECK(b.search.history[k].search == a.search.history[k].search);
    CHECK(b.search.history[k].generation == a.search.history[k].generation);
    CHECK(b.search.history[k].best_objective == a.search.history[k].best_objective);
  }
  CHECK(b.search.history.back().search == a.search.history.back().search + 2);
  for (std::size_t k = 1; k < b.search.history.size(); ++k) {
    CHECK(b.search.history[k].generation == b.search.history[k - 1].generation + 1);
    CHECK(b.search.history[k].evaluations > b.search.history[k - 1].evaluations);
  }
  CHECK(b.search.history.back().evaluations == b.search.evaluations);
  CHECK(b.search.evaluations + b.baseline_evaluations <= case_evaluations_max(three));
  // Every search's best members are judged, the one search's first and alike.
  REQUIRE(b.judged.size() == baseline_sources.size() + 3 * one.reference_candidates);
  REQUIRE(a.judged.size() == baseline_sources.size() + one.reference_candidates);
  for (std::size_t k = 0; k < a.judged.size(); ++k) CHECK(b.judged[k].genes == a.judged[k].genes);
  // The result is the best of them at the reference step, so never worse than the one search's.
  for (const ReferenceJudgement& j : b.judged) CHECK(!better(j.assessment.evaluation, b.assessment.evaluation));

  // Where no search finds anything feasible, no further search runs.
  SolveSettings hopeless_one = one;
  hopeless_one.restarts = 0;
  SolveSettings hopeless_three = hopeless_one;
  hopeless_three.searches = 3;
  const CaseSpec beyond = test::at_multiple(test::static_case(90, 1), 0.6);
  const SolveResult x = solve(beyond, hopeless_one), y = solve(beyond, hopeless_three);
  REQUIRE(!feasible(x.search.best));
  CHECK(y.search.evaluations == x.search.evaluations);
  CHECK(y.judged.size() == x.judged.size());
  CHECK(y.best_genes == x.best_genes);
}
