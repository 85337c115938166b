// `swerve fit`'s pieces without files: Wang–Mendel on a training set made
// from a known rule table recovers the table; tuning never ends worse and is
// deterministic; the held-back split is a deterministic property of each case.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/fit.hpp"
#include "fuzzy/learn/training_set.hpp"
#include "generator/util/error.hpp"
#include "tests/training_set_fixture.hpp"

namespace fz = swerve::fuzzy;

namespace {

constexpr std::size_t terms = 3;
constexpr double steer_max = 0.2, brake_max = 8000.0;

// The table is over the eight raw features (the physical five stay 0 and unused).
using Cell = std::array<std::size_t, fz::raw_feature_count>;

// Feature j's term k centre: features span [j, j + 2] so every column differs.
double centre(std::size_t j, std::size_t k) { return static_cast<double>(j) + static_cast<double>(k); }
double steer_value(std::size_t k) { return -steer_max + steer_max * static_cast<double>(k); }
double brake_value(std::size_t k) { return 0.5 * brake_max * static_cast<double>(k); }

std::size_t table_steer(const Cell& c) { return (c[0] + 2 * c[2] + c[3]) % terms; }
std::size_t table_brake(const Cell& c) { return (c[1] + c[4] * c[6]) % terms; }

// One sample at each chosen cell's centre, plus one nearby (0.1 spacing off
// centre, of lower degree) proposing the same consequent, all in case 0..9.
fz::TrainingSet synthetic_set(std::vector<Cell>& cells) {
  std::mt19937_64 rng(5);
  std::set<Cell> chosen;
  // The corners make the data span every feature's full range.
  Cell lo{}, hi{};
  hi.fill(terms - 1);
  chosen.insert(lo);
  chosen.insert(hi);
  while (chosen.size() < 150) {
    Cell c;
    for (auto& k : c) k = rng() % terms;
    chosen.insert(c);
  }
  cells.assign(chosen.begin(), chosen.end());
  fz::TrainingSet s;
  swerve::test::add_cases(s, 10);
  std::size_t i = 0;
  for (const Cell& c : cells) {
    for (double off : {0.0, 0.1}) {
      fz::Features f{};
      for (std::size_t j = 0; j < c.size(); ++j) {
        const double dir = c[j] + 1 == terms ? -1.0 : 1.0;  // stay inside the range
        f[j] = centre(j, c[j]) + dir * off;
      }
      swerve::test::add_sample(s, f, steer_value(table_steer(c)), brake_value(table_brake(c)), i % 10,
                               0.05 * static_cast<double>(i));
      ++i;
    }
  }
  return s;
}

// The raw features and absolute outputs, as the table is written in.
fz::FitOptions raw_options() {
  fz::FitOptions o;
  o.structure = fz::FitStructure::wang_mendel;
  for (std::size_t j = 0; j < fz::raw_feature_count; ++j) o.inputs.push_back(j);
  o.fraction_outputs = false;
  return o;
}

}  // namespace

TEST_CASE("fit: Wang-Mendel on samples of a known rule table recovers the table", "[fuzzy][fit]") {
  std::vector<Cell> cells;
  const fz::TrainingSet set = synthetic_set(cells);
  fz::FitOptions o = raw_options();
  o.terms = terms;
  o.range_quantile = 0.0;
  o.tune_generations = 0;
  const fz::FitResult fit = fz::fit_controller(set, o);
  REQUIRE(fit.report.rule_count == cells.size());
  CHECK(fit.report.untuned_training.coverage == 1.0);

  // Every rule is a table entry.
  std::map<Cell, std::pair<std::size_t, std::size_t>> rules;
  for (const auto& r : fit.engine.rule_blocks().at(0).rules) {
    Cell c{};
    for (const auto& t : r.antecedent)
      if (t.kind == fz::Token::Kind::proposition) c[t.proposition.input] = t.proposition.term;
    REQUIRE(r.consequent.size() == 2);
    rules[c] = {r.consequent[0].term, r.consequent[1].term};
  }
  for (const Cell& c : cells) {
    REQUIRE(rules.count(c) == 1);
    CHECK(rules[c].first == table_steer(c));
    CHECK(rules[c].second == table_brake(c));
  }
  // At a cell's centre only its rule fires, and the output is its term's centre.
  fz::Engine e = fit.engine;
  for (const Cell& c : cells) {
    std::vector<double> x(fz::raw_feature_count);
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = centre(j, c[j]);
    const auto y = e.process(x);
    CHECK(y[0] == Approx(steer_value(table_steer(c))).margin(0.01 * steer_max));
    CHECK(y[1] == Approx(brake_value(table_brake(c))).margin(0.01 * brake_max));
  }
  // An empty cell answers the defaults (straight, no brake), not NaN.
  std::vector<double> empty(fz::raw_feature_count);
  bool found_empty = false;
  for (std::size_t trial = 0; trial < 6561 && !found_empty; ++trial) {
    Cell c;
    std::size_t t = trial;
    for (auto& k : c) {
      k = t % terms;
      t /= terms;
    }
    if (rules.count(c)) continue;
    for (std::size_t j = 0; j < empty.size(); ++j) empty[j] = centre(j, c[j]);
    found_empty = true;
  }
  REQUIRE(found_empty);
  const auto y = e.process(empty);
  CHECK(y[0] == 0.0);
  CHECK(y[1] == 0.0);
}

TEST_CASE("fit: tuning never ends worse than Wang-Mendel and is deterministic", "[fuzzy][fit]") {
  std::vector<Cell> cells;
  fz::TrainingSet set = synthetic_set(cells);
  // Blur the outputs so the fixed partition is no longer exact and tuning has something to do.
  for (std::size_t i = 0; i < set.count(); ++i) {
    set.outputs[2 * i] += 0.03 * std::sin(3.0 * set.features[fz::feature_count * i]);
    set.outputs[2 * i + 1] += 900.0 * std::cos(set.features[fz::feature_count * i + 5]);
  }
  set.case_heldout[3] = 1;
  for (std::size_t i = 0; i < set.count(); ++i) set.heldout[i] = set.case_index[i] == 3 ? 1 : 0;
  fz::FitOptions o = raw_options();
  o.terms = terms;
  o.tune_generations = 6;
  o.tune_population = 8;
  const fz::FitResult a = fz::fit_controller(set, o);
  CHECK(a.report.tuned_fitness <= a.report.untuned_fitness);
  CHECK(a.report.tune_evaluations == 8 * 7);
  CHECK(a.report.heldout_cases == 1);
  CHECK(a.report.heldout_samples > 0);
  CHECK(a.report.training_cases == 9);
  const fz::FitResult b = fz::fit_controller(set, o);
  CHECK(fz::to_fll(a.engine) == fz::to_fll(b.engine));
  // Outputs are finite everywhere, in range or not.
  fz::Engine e = a.engine;
  std::mt19937_64 rng(3);
  for (int n = 0; n < 200; ++n) {
    std::vector<double> x(fz::raw_feature_count);
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = std::uniform_real_distribution<double>(j - 5.0, j + 7.0)(rng);
    for (double v : e.process(x)) CHECK(std::isfinite(v));
  }
}

TEST_CASE("fit: the held-back split is by case and deterministic", "[fuzzy][fit]") {
  std::vector<std::uint64_t> cases;
  for (std::uint64_t c = 0; c < 100; ++c) cases.push_back(3 * c + 1);
  const auto a = fz::heldout_split(cases, 0.2, 42);
  CHECK(std::count(a.begin(), a.end(), 1) == 20);
  CHECK(fz::heldout_split(cases, 0.2, 42) == a);
  CHECK(fz::heldout_split(cases, 0.2, 43) != a);
  // A case's fate does not depend on the order of the list.
  std::vector<std::uint64_t> reversed(cases.rbegin(), cases.rend());
  const auto r = fz::heldout_split(reversed, 0.2, 42);
  for (std::size_t i = 0; i < cases.size(); ++i) CHECK(r[cases.size() - 1 - i] == a[i]);
  // Small sets: at least one held back, never all; none at fraction 0.
  const auto pair = fz::heldout_split(std::vector<std::uint64_t>{5, 9}, 0.01, 1);
  CHECK(std::count(pair.begin(), pair.end(), 1) == 1);
  const auto small = fz::heldout_split(std::vector<std::uint64_t>{5, 9, 11}, 0.9, 1);
  CHECK(std::count(small.begin(), small.end(), 1) == 2);
  const auto none = fz::heldout_split(cases, 0.0, 1);
  CHECK(std::count(none.begin(), none.end(), 1) == 0);
  CHECK_THROWS_AS(fz::heldout_split(cases, 1.0, 1), swerve::InputError);
}

TEST_CASE("fit: a second dataset's samples append under case indices of their own", "[fuzzy][fit]") {
  // Two sets with the same case indices (one grid solved twice, e.g. with
  // other actuators): appended, every sample and case kept, none confused.
  fz::TrainingSet a, b;
  swerve::test::add_cases(a, 2);
  swerve::test::add_cases(b, 3);
  fz::Features f{};
  swerve::test::add_sample(a, f, 0.1, 0.0, 0, 0.0);
  swerve::test::add_sample(a, f, 0.2, 0.0, 1, 0.0);
  for (std::uint64_t c = 0; c < 3; ++c) swerve::test::add_sample(b, f, 0.3, 100.0, c, 0.05);
  b.heldout[2] = 1;
  b.case_heldout[2] = 1;
  a.source_file = "learn.h5", b.source_file = "learn-actuators.h5";
  a.source_case_count = 112, b.source_case_count = 112;
  fz::append_training_set(a, b, 1);
  REQUIRE(a.count() == 5);
  const std::uint64_t k = fz::appended_case_stride;
  CHECK(a.case_index == std::vector<std::uint64_t>{0, 1, k, k + 1, k + 2});
  CHECK(a.cases == std::vector<std::uint64_t>{0, 1, k, k + 1, k + 2});
  CHECK(a.heldout == std::vector<std::uint8_t>{0, 0, 0, 0, 1});
  CHECK(a.case_heldout == std::vector<std::uint8_t>{0, 0, 0, 0, 1});
  CHECK(a.outputs[2 * 4] == 0.3);
  CHECK(a.outputs[2 * 4 + 1] == 100.0);
  CHECK(a.features.size() == 5 * fz::feature_count);
  CHECK(a.source_file == "learn.h5 + learn-actuators.h5");
  CHECK(a.source_case_count == 224);
  std::set<std::uint64_t> distinct(a.cases.begin(), a.cases.end());
  CHECK(distinct.size() == a.cases.size());
  CHECK_THROWS_AS(fz::append_training_set(a, b, 0), swerve::InputError);
}

TEST_CASE("fit: a solution's side is the sign of its largest excursion", "[fuzzy][fit]") {
  const std::vector<double> left{0.0, 0.5, 2.9, 1.0, -0.3, 0.0};
  std::vector<double> right(left.size());
  std::transform(left.begin(), left.end(), right.begin(), [](double y) { return -y; });
  CHECK(fz::solution_side(left, 0.0) == fz::Side::left);
  CHECK(fz::solution_side(right, 0.0) == fz::Side::right);
  CHECK(fz::solution_side(std::vector<double>{0.0, 0.0}, 0.0) == fz::Side::left);
}
