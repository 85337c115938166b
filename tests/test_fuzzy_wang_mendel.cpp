// Wang–Mendel must recover the rule table that generated its data.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

#include "fuzzy/learn/partition.hpp"
#include "fuzzy/learn/wang_mendel.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;

namespace {

const std::vector<fz::FitVariable> inputs = {{"x1", 0.0, 4.0, 5}, {"x2", 0.0, 2.0, 3}};
const std::vector<fz::FitVariable> outputs = {{"u", -1.0, 1.0, 5, 0.123}, {"v", 0.0, 10.0, 3}};

std::size_t table_u(std::size_t i, std::size_t j) { return (i + 2 * j) % 5; }
std::size_t table_v(std::size_t i, std::size_t j) { return (i * j) % 3; }
bool empty_cell(std::size_t i, std::size_t j) { return i == 2 && j == 1; }

double centre(const fz::FitVariable& f, std::size_t k) {
  return f.minimum + (f.maximum - f.minimum) * static_cast<double>(k) / static_cast<double>(f.term_count - 1);
}
double spacing(const fz::FitVariable& f) { return (f.maximum - f.minimum) / static_cast<double>(f.term_count - 1); }

// For every cell: conflicting samples (0.2-0.45 term spacings from the
// centres, so of lower degree, proposing other consequents) before and after
// one sample within 0.05 spacings that proposes the table's consequent.
// Offsets point into the range: beyond it a shoulder has membership 1.
void make_samples(std::vector<double>& x, std::vector<double>& y) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto near = [&](const fz::FitVariable& f, std::size_t k, double lo, double hi) {
    const double sign = k == 0 ? 1.0 : k + 1 == f.term_count ? -1.0 : (unit(rng) < 0.5 ? -1.0 : 1.0);
    return centre(f, k) + sign * (lo + (hi - lo) * unit(rng)) * spacing(f);
  };
  const auto add = [&](std::size_t i, std::size_t j, std::size_t tu, std::size_t tv, double lo, double hi) {
    x.push_back(near(inputs[0], i, lo, hi));
    x.push_back(near(inputs[1], j, lo, hi));
    y.push_back(near(outputs[0], tu, lo, hi));
    y.push_back(near(outputs[1], tv, lo, hi));
  };
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      if (empty_cell(i, j)) continue;
      add(i, j, (table_u(i, j) + 1) % 5, (table_v(i, j) + 2) % 3, 0.2, 0.45);
      add(i, j, table_u(i, j), table_v(i, j), 0.0, 0.05);
      add(i, j, (table_u(i, j) + 3) % 5, table_v(i, j), 0.2, 0.45);
    }
  }
}

}  // namespace

TEST_CASE("Wang-Mendel recovers the generating rule table exactly", "[fuzzy]") {
  std::vector<double> x, y;
  make_samples(x, y);
  fz::Engine e = fz::wang_mendel(inputs, outputs, x, y);
  REQUIRE(e.rule_blocks().size() == 1);
  const auto& rules = e.rule_blocks()[0].rules;
  REQUIRE(rules.size() == 14);

  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::size_t, std::size_t>> found;
  for (const fz::Rule& r : rules) {
    REQUIRE(r.antecedent.size() == 3);  // x1 is A and x2 is B
    REQUIRE(r.consequent.size() == 2);
    CHECK(r.weight == 1.0);
    const auto& p1 = r.antecedent[0].proposition;
    const auto& p2 = r.antecedent[1].proposition;
    CHECK(p1.input == 0);
    CHECK(p2.input == 1);
    CHECK(r.antecedent[2].kind == fz::Token::Kind::conjunction);
    found[{p1.term, p2.term}] = {r.consequent[0].term, r.consequent[1].term};
  }
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      INFO("cell " << i << ", " << j);
      if (empty_cell(i, j)) {
        CHECK(found.count({i, j}) == 0);
      } else {
        CHECK(found.at({i, j}) == std::make_pair(table_u(i, j), table_v(i, j)));
      }
    }
  }

  // At a cell centre only that cell's rule fires: the output lands in the
  // table's term; in the empty cell the declared defaults answer.
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const auto out = e.process(std::vector<double>{centre(inputs[0], i), centre(inputs[1], j)});
      if (empty_cell(i, j)) {
        CHECK(out[0] == 0.123);
        CHECK(out[1] == 5.0);  // NaN default means mid-range
        continue;
      }
      double mu;
      CHECK(fz::best_term(e.outputs()[0].terms, out[0], mu) == table_u(i, j));
      CHECK(fz::best_term(e.outputs()[1].terms, out[1], mu) == table_v(i, j));
    }
  }
  // Never NaN, inside or outside the ranges.
  for (double a = -1.0; a <= 5.0; a += 0.0625) {
    for (double b = -0.5; b <= 2.5; b += 0.0625) {
      const auto out = e.process(std::vector<double>{a, b});
      REQUIRE(std::isfinite(out[0]));
      REQUIRE(std::isfinite(out[1]));
    }
  }
}

TEST_CASE("uniform partitions sum to one and saturate outside the range", "[fuzzy]") {
  const auto terms = fz::uniform_partition(-3.0, 5.0, 6);
  REQUIRE(terms.size() == 6);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(-3.0, 5.0);
  for (int n = 0; n < 1000; ++n) {
    const double x = U(rng);
    double sum = 0.0;
    for (const auto& t : terms) sum += fz::membership(t.shape, x);
    REQUIRE(sum == Approx(1.0).margin(1e-12));
  }
  CHECK(fz::membership(terms.front().shape, -1e9) == 1.0);
  CHECK(fz::membership(terms.back().shape, 1e9) == 1.0);
  CHECK(fz::partition_term_names(3) == std::vector<std::string>{"low", "medium", "high"});
}

TEST_CASE("Wang-Mendel rejects inconsistent or non-finite samples", "[fuzzy]") {
  std::vector<double> x = {0.5, 1.0, 1.5, 0.2}, y = {0.0, 5.0, 0.1, 1.0};
  CHECK_NOTHROW(fz::wang_mendel(inputs, outputs, x, y));
  x[2] = NAN;
  CHECK_THROWS_WITH(fz::wang_mendel(inputs, outputs, x, y), Catch::Contains("sample 1, input 'x1' is not finite"));
  x[2] = 1.5;
  y.pop_back();
  CHECK_THROWS_AS(fz::wang_mendel(inputs, outputs, x, y), swerve::InputError);
  CHECK_THROWS_AS(fz::wang_mendel(inputs, outputs, {}, {}), swerve::InputError);
}
