// The two things that make a case's search cheaper or surer without changing
// what it means: warm-start seeds and cutting runs that cannot win.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "generator/manoeuvre/problem.hpp"
#include "generator/manoeuvre/seeds.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/random.hpp"

using namespace swerve;

namespace {

CaseSpec tight_case(double offset_m = 0.0) {
  CaseSpec c;
  c.speed_mps = 90.0 / 3.6;
  c.surface = Surface::wet;
  c.obstacle.gap_m = 24.0;
  c.obstacle.lateral_offset_m = offset_m;
  return c;
}

// The same problem without evaluate_against(): DE then evaluates every trial in full.
struct WithoutCut {
  const ManoeuvreProblem& p;
  std::size_t dimension() const { return p.dimension(); }
  auto get_bounds() const { return p.get_bounds(); }
  void repair(std::span<double> x) const { p.repair(x); }
  void evaluate(std::span<const double> m, std::size_t n, std::span<Evaluation> out) const { p.evaluate(m, n, out); }
};
static_assert(IncumbentAwareProblem<ManoeuvreProblem>);
static_assert(!IncumbentAwareProblem<WithoutCut>);

}  // namespace

TEST_CASE("seeds: repaired, steer only inside the window, out-and-back, towards the side the car passes on",
          "[solve][seeds]") {
  for (double offset : {0.0, 0.6, -0.6}) {
    SolveSettings s;
    s.steer_points = 5;                    // the template knot by knot, below
    s.steer_balance = SteerBalance::none;  // the template itself, not its projection
    const CaseSpec c = tight_case(offset);
    const double horizon = estimate_horizon_s(c, s.vehicle);
    const EncodingSettings e = encoding_for(c, s, horizon);
    const std::size_t n = gene_count(e);
    const PassSide pass = passing_shift(c, s.vehicle, s.objective.clearance_margin_m).side;
    // The right of an obstacle 0.6 m left of centre is too narrow for the car: left in all three.
    CHECK(pass == PassSide::left);
    const std::vector<double> seeds = manoeuvre_seeds(e, 0.05, pass);
    REQUIRE(seeds.size() % n == 0);
    REQUIRE(seeds.size() / n >= 4);
    REQUIRE(seeds.size() / n <= s.de.population);
    const double side = side_sign(pass);
    for (std::size_t k = 0; k < seeds.size() / n; ++k) {
      std::vector<double> g(seeds.begin() + static_cast<std::ptrdiff_t>(k * n),
                            seeds.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
      std::vector<double> again = g;
      repair(again, e);
      REQUIRE(again == g);
      const Manoeuvre m = decode(g, e);
      CHECK(m.steer_start_s() == 0.0);
      CHECK(m.steer_rad(m.steer_end_s() + 0.01) == 0.0);
      // First lobe towards the evasion side, the return lobe the other way.
      const double w = m.steer_end_s() - m.steer_start_s();
      CHECK(side * m.steer_rad(m.steer_start_s() + w / 8) > 0.0);
      CHECK(side * m.steer_rad(m.steer_start_s() + 3 * w / 8) < 0.0);
      // Knot by knot (5 knots): out, straighten, through zero at the middle
      // knot, back, straighten.
      REQUIRE(e.steer_points == 5);
      CHECK(side * m.steer_rad(m.steer_knot_s(1)) > 0.0);
      CHECK(side * m.steer_rad(m.steer_knot_s(2)) < 0.0);
      CHECK(std::abs(m.steer_rad(m.steer_knot_s(3))) < 1e-3 * e.steer_max_rad);
      CHECK(side * m.steer_rad(m.steer_knot_s(4)) < 0.0);
      CHECK(side * m.steer_rad(m.steer_knot_s(5)) > 0.0);
    }
  }
}

TEST_CASE("cut: a trial stopped early would not have beaten its parent; one that would is exact", "[solve][cut]") {
  const SolveSettings s;
  const CaseSpec c = tight_case();
  const double horizon = estimate_horizon_s(c, s.vehicle);
  const EncodingSettings e = encoding_for(c, s, horizon);
  const ManoeuvreProblem p(s.model, s.vehicle, c, e, s.objective, resolved_search_step_s(s), false);
  const std::size_t n = p.dimension(), count = 48;
  Rng rng(7);
  std::vector<double> members(count * n), parents(count * n);
  for (double& g : members) g = rng.uniform();
  for (double& g : parents) g = rng.uniform();
  // Some seeds among the parents, so some incumbents are feasible.
  const std::vector<double> seeds = manoeuvre_seeds(e, 0.05, PassSide::left);
  std::copy(seeds.begin(), seeds.end(), parents.begin());
  for (std::size_t i = 0; i < count; ++i) {
    repair(std::span<double>(members).subspan(i * n, n), e);
    repair(std::span<double>(parents).subspan(i * n, n), e);
  }
  std::vector<Evaluation> exact(count), incumbents(count), against(count);
  p.evaluate(members, count, exact);
  p.evaluate(parents, count, incumbents);
  incumbents[count - 1] = Evaluation{0.0, 0.0, true};  // a dead incumbent asks for the exact value
  p.evaluate_against(members, count, incumbents, against);
  std::size_t wins = 0, cut = 0;
  for (std::size_t i = 0; i < count; ++i) {
    INFO("member " << i);
    if (better(exact[i], incumbents[i])) {
      ++wins;
      CHECK(against[i].objective == exact[i].objective);
      CHECK(against[i].violation == exact[i].violation);
    } else {
      CHECK_FALSE(better(against[i], incumbents[i]));
      cut += against[i].objective != exact[i].objective || against[i].violation != exact[i].violation;
    }
  }
  CHECK(wins > 0);
  CHECK(cut > 0);  // the test exercises the cut, not only the full runs
}

TEST_CASE("cut: the search gives bit-identical results with and without it", "[solve][cut]") {
  SolveSettings s;
  s.de.population = 24;
  s.de.generations = 30;
  const CaseSpec c = tight_case();
  const double horizon = estimate_horizon_s(c, s.vehicle);
  const EncodingSettings e = encoding_for(c, s, horizon);
  const ManoeuvreProblem p(s.model, s.vehicle, c, e, s.objective, resolved_search_step_s(s), false);
  const std::vector<double> seeds = manoeuvre_seeds(e, 0.05, PassSide::left);
  const DeResult a = differential_evolution(p, s.de, 11, seeds);
  const DeResult b = differential_evolution(WithoutCut{p}, s.de, 11, seeds);
  REQUIRE(a.population == b.population);
  REQUIRE(a.history.size() == b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    REQUIRE(a.history[g].best_objective == b.history[g].best_objective);
    REQUIRE(a.history[g].best_violation == b.history[g].best_violation);
  }
}

TEST_CASE("restarts: a search with no feasible member runs again, and its record counts both", "[solve][restarts]") {
  SolveSettings s;
  s.de.population = 16;
  s.de.generations = 10;
  CaseSpec c = tight_case();
  const Limits L = case_limits(c, s.vehicle, s.objective.clearance_margin_m);
  c.obstacle.gap_m = 0.8 * L.combined_gap_m;  // hopeless: no search finds a feasible member
  s.restarts = 0;
  const SolveResult once = solve(c, s);
  s.restarts = 2;
  const SolveResult thrice = solve(c, s);
  REQUIRE_FALSE(feasible(once.search.best));
  CHECK(thrice.search.evaluations > 2 * once.search.evaluations);
  REQUIRE(thrice.search.history.size() == thrice.search.generations + 1);
  CHECK(thrice.search.history.back().evaluations == thrice.search.evaluations);
  for (std::size_t g = 1; g < thrice.search.history.size(); ++g) {
    CHECK(thrice.search.history[g].generation == g);
    CHECK(thrice.search.history[g].evaluations > thrice.search.history[g - 1].evaluations);
  }
  CHECK(thrice.assessment.outcome != Outcome::success);
}

TEST_CASE("restarts decide shortfalls: a member short of the margin ranks by its shortfall, below every clear one",
          "[solve][restarts]") {
  const SolveSettings s;
  const CaseSpec c = tight_case();
  const double horizon = estimate_horizon_s(c, s.vehicle);
  const EncodingSettings e = encoding_for(c, s, horizon);
  const ManoeuvreProblem p(s.model, s.vehicle, c, e, s.objective, resolved_search_step_s(s), false);
  const double floor = 1e6;
  const ManoeuvreProblem q = p.deciding_shortfalls(floor);
  const std::size_t n = p.dimension(), count = 64;
  Rng rng(5);
  std::vector<double> members(count * n);
  for (double& g : members) g = rng.uniform();
  const std::vector<double> seeds = manoeuvre_seeds(e, 0.05, PassSide::left);
  std::copy(seeds.begin(), seeds.end(), members.begin());
  for (std::size_t i = 0; i < count; ++i) repair(std::span<double>(members).subspan(i * n, n), e);
  const std::vector<MemberResult> full = p.simulate_members(members, count);
  const std::vector<MemberResult> decided = q.simulate_members(members, count);
  std::size_t short_of = 0, stopped_early = 0, clear = 0;
  for (std::size_t i = 0; i < count; ++i) {
    INFO("member " << i);
    const Evaluation& a = full[i].assessment.evaluation;
    const Evaluation& b = decided[i].assessment.evaluation;
    if (full[i].metrics.min_clearance_m >= s.objective.clearance_margin_m) {
      ++clear;  // never short of the margin: judged exactly as before
      CHECK(b.objective == a.objective);
      CHECK(b.violation == a.violation);
      CHECK(decided[i].metrics.final_x_m == full[i].metrics.final_x_m);
      continue;
    }
    ++short_of;
    // Its shortfall and road excess up to the end of the shortfall, above the floor:
    // never more than the full run's violation, which adds the settling terms.
    REQUIRE(b.violation >= floor);
    const double shortfall_m = s.objective.clearance_margin_m - decided[i].metrics.min_clearance_m;
    CHECK(b.violation >= floor + 10.0 * shortfall_m - 1e-9);
    CHECK(b.violation - floor <= a.violation + 1e-9);
    stopped_early += decided[i].metrics.final_x_m < full[i].metrics.final_x_m;
  }
  REQUIRE(short_of > 0);
  REQUIRE(clear > 0);
  CHECK(stopped_early > 0);  // the test exercises the early stop, not only the ranking
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < count; ++j)
      if (full[i].metrics.min_clearance_m >= s.objective.clearance_margin_m &&
          full[j].metrics.min_clearance_m < s.objective.clearance_margin_m)
        CHECK(better(decided[i].assessment.evaluation, decided[j].assessment.evaluation));
}

TEST_CASE("restarts: one that clears nothing stops after the stall generations; the first search is unchanged",
          "[solve][restarts]") {
  SolveSettings s;
  s.de.population = 16;
  s.de.generations = 80;
  s.de.stall_generations = 10;
  CaseSpec c = tight_case();
  const Limits L = case_limits(c, s.vehicle, s.objective.clearance_margin_m);
  c.obstacle.gap_m = 0.8 * L.combined_gap_m;  // hopeless: no member clears
  s.restarts = 0;
  const SolveResult once = solve(c, s);
  s.restarts = 2;
  const SolveResult thrice = solve(c, s);
  REQUIRE_FALSE(feasible(thrice.search.best));
  std::vector<std::size_t> generations(3, 0);
  for (const DeGeneration& g : thrice.search.history) {
    REQUIRE(g.search < 3);
    ++generations[g.search];
  }
  CHECK(generations[0] == once.search.history.size());
  CHECK(generations[0] > s.de.stall_generations + 1);   // the first search ran longer than a restart may
  CHECK(generations[1] == s.de.stall_generations + 1);  // the initial population, then the stall
  CHECK(generations[2] == s.de.stall_generations + 1);
  CHECK(thrice.search.best.violation == once.search.best.violation);  // no restart cleared: the first search's
}
