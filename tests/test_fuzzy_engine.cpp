// Engine semantics on cases small enough to compute by hand.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "fuzzy/engine/engine.hpp"
#include "fuzzy/engine/examples.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;

// Counts heap allocations so a test can show process() makes none. (GCC
// cannot see that this new and delete pair up through malloc/free.)
// Not under AddressSanitizer: its own operator new still serves some
// allocations, which this delete would free() (alloc-dealloc-mismatch).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> allocation_count{0};
}
#ifndef __SANITIZE_ADDRESS__
constexpr bool counting_allocations = true;
void* operator new(std::size_t n) {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#else
constexpr bool counting_allocations = false;
#endif

namespace {

fz::InputVariable unit_input() {
  fz::InputVariable a{"a", 0.0, 1.0, {}, false};
  a.terms = {{"low", fz::Triangle{0.0, 0.0, 1.0}}, {"high", fz::Triangle{0.0, 1.0, 1.0}}};
  return a;
}

fz::OutputVariable ten_output(int resolution) {
  return {.name = "y",
          .minimum = 0.0,
          .maximum = 10.0,
          .terms = {{"s", fz::Triangle{0.0, 0.0, 6.0}}, {"b", fz::Triangle{4.0, 10.0, 10.0}}},
          .default_value = -1.0,
          .resolution = resolution};
}

fz::Engine two_rule_engine(int resolution, double weight = 1.0) {
  fz::RuleBlock block;
  block.rules = {fz::conjunction_rule({{0, 0}}, {{0, 0}}, weight), fz::conjunction_rule({{0, 1}}, {{0, 1}}, weight)};
  return fz::Engine("two_rules", {unit_input()}, {ten_output(resolution)}, {block});
}

// Mamdani by the textbook, written independently of the engine.
double textbook_centroid(double a, int resolution) {
  const double low = 1.0 - a, high = a;
  const auto s = [](double x) { return x <= 6.0 ? (6.0 - x) / 6.0 : 0.0; };
  const auto b = [](double x) { return x >= 4.0 ? (x - 4.0) / 6.0 : 0.0; };
  double num = 0.0, den = 0.0;
  const double dx = 10.0 / resolution;
  for (int i = 0; i < resolution; ++i) {
    const double x = (i + 0.5) * dx;
    const double y = std::max(std::min(s(x), low), std::min(b(x), high));
    num += y * x;
    den += y;
  }
  return num / den;
}

}  // namespace

TEST_CASE("centroid is the midpoint rule over the output range at its resolution", "[fuzzy]") {
  for (int resolution : {7, 100, 200, 1000}) {
    fz::Engine e = two_rule_engine(resolution);
    for (double a : {0.13, 0.3, 0.5, 0.71, 0.97}) {
      INFO("resolution " << resolution << ", a = " << a);
      CHECK(e.process(std::vector<double>{a})[0] == Approx(textbook_centroid(a, resolution)).epsilon(1e-12));
    }
  }
  // At a = 0.3 the clipped shapes' true centroid; the midpoint rule converges to it.
  const double fine = two_rule_engine(1'000'000).process(std::vector<double>{0.3})[0];
  CHECK(std::abs(two_rule_engine(1000).process(std::vector<double>{0.3})[0] - fine) < 1e-4);
}

TEST_CASE("an output no rule fires for takes its default, or its last value when locked", "[fuzzy]") {
  fz::InputVariable a = unit_input();
  a.terms = {{"left", fz::Triangle{0.0, 0.0, 0.4}}};
  fz::OutputVariable y = ten_output(100);
  fz::RuleBlock block;
  block.rules = {fz::conjunction_rule({{0, 0}}, {{0, 1}})};
  fz::Engine plain("defaults", {a}, {y}, {block});
  CHECK(plain.process(std::vector<double>{0.9})[0] == -1.0);
  const double fired = plain.process(std::vector<double>{0.1})[0];
  CHECK(fired > 4.0);

  y.lock_previous = true;
  fz::Engine locked("locked", {a}, {y}, {block});
  CHECK(locked.process(std::vector<double>{0.9})[0] == -1.0);  // nothing to repeat yet
  CHECK(locked.process(std::vector<double>{0.1})[0] == fired);
  CHECK(locked.process(std::vector<double>{0.9})[0] == fired);
  locked.restart();
  CHECK(locked.process(std::vector<double>{0.9})[0] == -1.0);
}

TEST_CASE("lock-range clamps an input before fuzzifying and an output after defuzzifying", "[fuzzy]") {
  fz::InputVariable a = unit_input();
  a.lock_range = true;
  fz::OutputVariable y = ten_output(100);
  y.default_value = 42.0;  // outside [0, 10]
  y.lock_range = true;
  fz::RuleBlock block;
  block.rules = {fz::conjunction_rule({{0, 0}}, {{0, 0}})};
  fz::Engine e("locks", {a}, {y}, {block});
  CHECK(e.process(std::vector<double>{-3.0})[0] == e.process(std::vector<double>{0.0})[0]);
  CHECK(e.process(std::vector<double>{5.0})[0] == 10.0);  // no rule fires at a = 1: default, clamped
}

TEST_CASE("weighted average of Constant consequents is the activation-weighted mean", "[fuzzy]") {
  fz::OutputVariable w;
  w.name = "w";
  w.minimum = 0.0;
  w.maximum = 10.0;
  w.terms = {{"one", fz::Constant{1.0}}, {"nine", fz::Constant{9.0}}};
  w.defuzzifier = fz::Defuzzifier::weighted_average;
  fz::RuleBlock block;
  block.rules = {fz::conjunction_rule({{0, 0}}, {{0, 0}}), fz::conjunction_rule({{0, 1}}, {{0, 1}}, 0.5)};
  fz::Engine e("wavg", {unit_input()}, {w}, {block});
  const double a = 0.25;  // low 0.75, high 0.25 * 0.5
  CHECK(e.process(std::vector<double>{a})[0] == Approx((0.75 * 1.0 + 0.125 * 9.0) / (0.75 + 0.125)));
}

TEST_CASE("a term of membership 0 skips only the conjunctions that read it unnegated", "[fuzzy]") {
  // At a = 0 the term high has membership exactly 0: the rule that reads it
  // alone cannot fire, and process() skips it unread; the rule that reads
  // it negated (1) and the disjunction (max(0, 1)) still fire.
  fz::OutputVariable w;
  w.name = "w";
  w.minimum = 0.0;
  w.maximum = 10.0;
  w.terms = {{"one", fz::Constant{1.0}}, {"five", fz::Constant{5.0}}, {"nine", fz::Constant{9.0}}};
  w.defuzzifier = fz::Defuzzifier::weighted_average;
  fz::RuleBlock block;
  block.rules = {fz::conjunction_rule({{0, 0}, {0, 1, true}}, {{0, 0}}),  // low and not high: 1
                 fz::conjunction_rule({{0, 1}}, {{0, 1}}),                // high: 0, skipped
                 fz::disjunction_rule({{0, 1}, {0, 0}}, {{0, 2}})};       // high or low: 1
  fz::Engine e("skips", {unit_input()}, {w}, {block});
  CHECK(e.process(std::vector<double>{0.0})[0] == Approx((1.0 + 9.0) / 2.0));
  // Where high is not 0 the second rule fires too.
  const double a = 0.5;  // low 0.5, high 0.5
  CHECK(e.process(std::vector<double>{a})[0] == Approx((0.5 * 1.0 + 0.5 * 5.0 + 0.5 * 9.0) / 1.5));
}

TEST_CASE("a rule activated below fuzzylite's 1e-6 tolerance does not fire", "[fuzzy]") {
  fz::Engine e = two_rule_engine(100, 5e-7);
  CHECK(e.process(std::vector<double>{0.5})[0] == -1.0);
  fz::Engine f = two_rule_engine(100, 2e-6);
  CHECK(f.process(std::vector<double>{0.5})[0] != -1.0);
}

TEST_CASE("process() allocates nothing and workspaces are independent", "[fuzzy]") {
  const fz::Engine e = fz::example_full_engine();
  fz::Workspace w1 = e.make_workspace(), w2 = e.make_workspace();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 11.0);
  std::vector<std::vector<double>> points(200, std::vector<double>(e.inputs().size()));
  for (auto& p : points)
    for (double& x : p) x = U(rng);
  std::vector<double> y1(e.outputs().size()), y2(e.outputs().size()), ref(e.outputs().size());

  const long before = allocation_count.load();
  for (const auto& p : points) {
    e.process(p.data(), y1.data(), w1);
    e.process(p.data(), y2.data(), w2);
    REQUIRE(y1 == y2);
  }
  CHECK(allocation_count.load() == before);
  if (!counting_allocations) WARN("allocations not counted under AddressSanitizer");

  // Interleaving a second workspace does not disturb the first one's state.
  fz::Workspace fresh = e.make_workspace();
  for (std::size_t n = 0; n < points.size(); ++n) {
    e.process(points[n].data(), y1.data(), w1);
    e.process(points[(n * 7) % points.size()].data(), y2.data(), w2);
    e.process(points[n].data(), ref.data(), fresh);
    REQUIRE(y1 == ref);
  }
}

TEST_CASE("invalid engines are rejected with a message naming the problem", "[fuzzy]") {
  const auto message = [](auto make) {
    try {
      make();
    } catch (const swerve::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  fz::RuleBlock block;
  block.rules = {fz::conjunction_rule({{0, 0}}, {{0, 0}})};

  fz::InputVariable typo = unit_input();
  typo.terms[1].shape = fz::Triangle{0.0, 10.0, 10.0};
  CHECK_THAT(message([&] { fz::Engine("e", {typo}, {ten_output(100)}, {block}); }),
             Catch::Contains("term 'high'") && Catch::Contains("term outside its range"));

  fz::OutputVariable constants = ten_output(100);
  constants.terms[0].shape = fz::Constant{3.0};
  CHECK_THAT(message([&] { fz::Engine("e", {unit_input()}, {constants}, {block}); }),
             Catch::Contains("WeightedAverage"));

  fz::RuleBlock no_and = block;
  no_and.conjunction = fz::TNorm::none;
  no_and.rules = {fz::conjunction_rule({{0, 0}, {0, 1}}, {{0, 0}})};
  CHECK_THAT(message([&] { fz::Engine("e", {unit_input()}, {ten_output(100)}, {no_and}); }),
             Catch::Contains("no conjunction"));

  fz::RuleBlock heavy = block;
  heavy.rules[0].weight = 2.0;
  CHECK_THAT(message([&] { fz::Engine("e", {unit_input()}, {ten_output(100)}, {heavy}); }),
             Catch::Contains("weight 2 is not in [0, 1]"));

  fz::InputVariable reserved = unit_input();
  reserved.terms[0].name = "very";
  CHECK_THAT(message([&] { fz::Engine("e", {reserved}, {ten_output(100)}, {block}); }),
             Catch::Contains("reserved word"));
}
