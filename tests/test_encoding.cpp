// The manoeuvre encoding: gene layout, repair, steer and brake shapes (docs/method.md §4).
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "generator/manoeuvre/encoding.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"

using namespace swerve;

namespace {

EncodingSettings settings(SteerShape shape = SteerShape::clamped_spline, int points = 5) {
  EncodingSettings s;
  s.steer_points = points;
  s.steer_shape = shape;
  s.horizon_s = 10.0;
  s.collision_time_s = 4.0;  // P = 0.4
  s.steer_max_rad = 0.26;
  s.brake_max_n = 8000.0;
  s.brake_release_s = 0.2;
  s.steer_balance = SteerBalance::none;  // the knots as the genes say, not their projection
  return s;
}

std::vector<double> random_genes(Rng& rng, const EncodingSettings& s) {
  std::vector<double> g(gene_count(s));
  for (double& x : g) x = rng.uniform();
  repair(g, s);
  return g;
}

// `count` random repaired gene vectors for s, drawn from one seed.
std::vector<std::vector<double>> random_gene_sets(const EncodingSettings& s, std::uint64_t seed, int count) {
  Rng rng(seed);
  std::vector<std::vector<double>> sets;
  for (int k = 0; k < count; ++k) sets.push_back(random_genes(rng, s));
  return sets;
}

// g with every steer knot mirrored about the lane centre (gene x becomes 1 - x).
std::vector<double> mirrored_steer(std::vector<double> g, const GeneLayout& L) {
  for (std::size_t k = 0; k < L.sp_count; ++k) g[L.sp_begin + k] = 1.0 - g[L.sp_begin + k];
  return g;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

const SteerShape kShapes[] = {SteerShape::clamped_spline, SteerShape::thesis_polynomial};

// Where knot k of N should sit, from the rule in encoding.hpp.
double expected_knot_s(const EncodingSettings& s, double st1, double st2, int k) {
  const double u = static_cast<double>(k) / (s.steer_points + 1);
  const double t1 = st1 * s.horizon_s, t2 = st2 * s.horizon_s;
  return t1 + u * (t2 - t1);
}

}  // namespace

TEST_CASE("gene layout is [st1, st2 | sp1..spN | bt1, bt2, bt3 | bp1]", "[encoding]") {
  const auto s = settings();
  CHECK(gene_count(s) == 11);
  const GeneLayout L = gene_layout(s);
  CHECK(L.st1 == 0);
  CHECK(L.st2 == 1);
  CHECK(L.sp_begin == 2);
  CHECK(L.sp_count == 5);
  CHECK(L.bt1 == 7);
  CHECK(L.bt3 == 9);
  CHECK(L.bp1 == 10);
  CHECK(gene_count(settings(SteerShape::clamped_spline, 8)) == 14);
}

TEST_CASE("repair puts any vector in range and order, keeps st1 < P < st2, and is idempotent", "[encoding]") {
  const auto s = settings();
  const double p = s.collision_time_s / s.horizon_s;
  const GeneLayout L = gene_layout(s);
  Rng rng(17);
  const double nasty[] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(),
                          0.4,
                          0.4 + 1e-9,
                          -0.0,
                          1.0,
                          0.0};
  for (int trial = 0; trial < 5000; ++trial) {
    std::vector<double> g(gene_count(s));
    for (double& x : g) x = trial % 3 == 0 ? nasty[rng.index(std::size(nasty))] : rng.uniform(-2.0, 3.0);
    repair(g, s);
    for (double x : g) REQUIRE((x >= 0.0 && x <= 1.0));
    REQUIRE(g[L.st1] < p);
    REQUIRE(p < g[L.st2]);
    REQUIRE(g[L.bt1] <= g[L.bt2]);
    REQUIRE(g[L.bt2] <= g[L.bt3]);
    const std::vector<double> once = g;
    repair(g, s);
    REQUIRE(same_bits(g, once));
  }

  SECTION("a valid vector is left alone") {
    std::vector<double> g{0.2, 0.7, 0.1, 0.9, 0.5, 0.3, 0.6, 0.1, 0.2, 0.5, 0.8};
    const auto before = g;
    repair(g, s);
    CHECK(same_bits(g, before));
  }
  SECTION("a window on one side of P is reflected through P") {
    std::vector<double> g{0.3, 0.1, 0.5, 0.5, 0.5, 0.5, 0.5, 0.9, 0.2, 0.5, 0.5};
    repair(g, s);
    CHECK(g[0] == Approx(0.1));
    CHECK(g[1] == Approx(0.5));  // sorted to (0.1, 0.3), then 0.3 → 2·0.4 − 0.3
    CHECK(g[7] == 0.2);          // brake times sorted
    CHECK(g[8] == 0.5);
    CHECK(g[9] == 0.9);
    std::vector<double> h{0.9, 0.6, 0.5, 0.5, 0.5, 0.5, 0.5, 0.1, 0.2, 0.3, 0.5};
    repair(h, s);
    CHECK(h[0] == Approx(0.2));  // 2·0.4 − 0.6
    CHECK(h[1] == 0.9);
    std::vector<double> c{0.95, 0.9, 0.5, 0.5, 0.5, 0.5, 0.5, 0.1, 0.2, 0.3, 0.5};
    repair(c, s);
    CHECK(c[0] == 0.0);  // 2·0.4 − 0.9 < 0, clipped
    CHECK(c[1] == 0.95);
  }
  SECTION("no collision inside the horizon: only st1 < st2") {
    auto far = s;
    far.collision_time_s = std::numeric_limits<double>::infinity();
    std::vector<double> g{0.3, 0.3, 0.5, 0.5, 0.5, 0.5, 0.5, 0.1, 0.2, 0.3, 0.5};
    repair(g, far);
    CHECK(g[0] == 0.3);
    CHECK(g[1] > 0.3);
    const auto once = g;
    repair(g, far);
    CHECK(same_bits(g, once));
    std::vector<double> top{1.0, 1.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.1, 0.2, 0.3, 0.5};
    repair(top, far);
    CHECK(top[0] < top[1]);
    CHECK(top[1] <= 1.0);
  }
}

TEST_CASE("steer is zero outside [st1, st2] and passes through the genes' points", "[encoding]") {
  for (SteerShape shape : kShapes) {
    const auto s = settings(shape, 5);
    const GeneLayout L = gene_layout(s);
    for (const auto& g : random_gene_sets(s, 3, 200)) {
      const Manoeuvre m = decode(g, s);
      const double t1 = g[L.st1] * s.horizon_s, t2 = g[L.st2] * s.horizon_s;
      CHECK(m.steer_start_s() == t1);
      CHECK(m.steer_end_s() == t2);
      for (int i = 0; i <= 400; ++i) {
        const double t = -1.0 + (s.horizon_s + 2.0) * i / 400.0;
        if (t <= t1 || t >= t2) {
          REQUIRE(m.steer_rad(t) == 0.0);
          REQUIRE(m.steer_rate_radps(t) == 0.0);
        }
      }
      for (int k = 1; k <= s.steer_points; ++k) {
        const double t = expected_knot_s(s, g[L.st1], g[L.st2], k);
        const double want = (2.0 * g[L.sp_begin + k - 1] - 1.0) * s.steer_max_rad;
        REQUIRE(m.steer_rad(t) == Approx(want).margin(1e-9));
        REQUIRE(m.steer_knot_s(static_cast<std::size_t>(k)) == Approx(t).margin(1e-12));
      }
    }
  }
}

TEST_CASE("steer value and slope are continuous, and join zero with zero slope", "[encoding]") {
  for (SteerShape shape : kShapes) {
    for (int points : {1, 2, 3, 4, 5, 9}) {
      const auto s = settings(shape, points);
      Rng rng(static_cast<std::uint64_t>(points));
      for (int trial = 0; trial < 50; ++trial) {
        const Manoeuvre m = decode(random_genes(rng, s), s);
        // The analytic rate is the derivative of the value (central differences).
        const double window = m.steer_end_s() - m.steer_start_s();
        for (int i = 1; i < 500; ++i) {
          const double t = m.steer_start_s() + window * i / 500.0, h = 1e-6;
          const double fd = (m.steer_rad(t + h) - m.steer_rad(t - h)) / (2 * h);
          REQUIRE(m.steer_rate_radps(t) == Approx(fd).epsilon(1e-5).margin(1e-5));
        }
        // At every knot, including both ends, the one-sided difference quotients
        // agree: no jump in value, none in slope. Error budget ~ |f''| h, and
        // f'' grows as the knot intervals shrink, so h is a fraction of the
        // shortest interval.
        double shortest = window;
        for (int k = 0; k <= points; ++k)
          shortest = std::min(
              shortest, m.steer_knot_s(static_cast<std::size_t>(k + 1)) - m.steer_knot_s(static_cast<std::size_t>(k)));
        const double h = 1e-6 * shortest;
        for (int k = 0; k <= points + 1; ++k) {
          const double t = m.steer_knot_s(static_cast<std::size_t>(k));
          const double left = (m.steer_rad(t) - m.steer_rad(t - h)) / h;
          const double right = (m.steer_rad(t + h) - m.steer_rad(t)) / h;
          REQUIRE(std::abs(m.steer_rad(t + h) - m.steer_rad(t - h)) < 1e-4);
          REQUIRE(left == Approx(right).margin(1e-3));
          if (k == 0 || k == points + 1) {
            REQUIRE(std::abs(m.steer_rad(t)) < 1e-12);
            REQUIRE(std::abs(left) < 1e-3);
            REQUIRE(std::abs(right) < 1e-3);
          }
        }
      }
    }
  }
}

TEST_CASE("the thesis polynomial is zero-valued and zero-sloped at both ends", "[encoding]") {
  const auto s = settings(SteerShape::thesis_polynomial, 6);
  Rng rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Manoeuvre m = decode(random_genes(rng, s), s);
    const double window = m.steer_end_s() - m.steer_start_s();
    for (double frac : {1e-4, 1e-6}) {
      const double d = frac * window;
      // Double root at each end: value O(d²), slope O(d).
      CHECK(std::abs(m.steer_rate_radps(m.steer_start_s() + d)) < 1e5 * frac);
      CHECK(std::abs(m.steer_rate_radps(m.steer_end_s() - d)) < 1e5 * frac);
      CHECK(std::abs(m.steer_rad(m.steer_start_s() + d)) < 1e5 * frac * frac * window);
      CHECK(std::abs(m.steer_rad(m.steer_end_s() - d)) < 1e5 * frac * frac * window);
    }
  }
}

TEST_CASE("mirrored steer genes give an exactly mirrored steer", "[encoding]") {
  for (SteerShape shape : kShapes) {
    const auto s = settings(shape, 5);
    const GeneLayout L = gene_layout(s);
    for (const auto& g : random_gene_sets(s, 21, 100)) {
      const Manoeuvre a = decode(g, s), b = decode(mirrored_steer(g, L), s);
      for (int i = 0; i <= 1000; ++i) {
        const double t = s.horizon_s * i / 1000.0;
        REQUIRE(b.steer_rad(t) == -a.steer_rad(t));
        REQUIRE(b.steer_rate_radps(t) == -a.steer_rate_radps(t));
        REQUIRE(b.brake_n(t) == a.brake_n(t));
      }
    }
  }
}

TEST_CASE("brake: zero, ramp, plateau at bp1·max, linear release, zero", "[encoding]") {
  const auto s = settings();
  std::vector<double> g{0.2, 0.7, 0.5, 0.5, 0.5, 0.5, 0.5, 0.1, 0.3, 0.6, 0.75};
  const Manoeuvre m = decode(g, s);
  const double peak = 0.75 * s.brake_max_n;
  CHECK(m.brake_peak_n() == peak);
  CHECK(m.brake_n(0.0) == 0.0);
  CHECK(m.brake_n(0.99) == 0.0);
  CHECK(m.brake_n(1.0) == Approx(0.0).margin(1e-9));
  CHECK(m.brake_n(2.0) == Approx(0.5 * peak));  // ramp 1 s → 3 s
  CHECK(m.brake_n(3.0) == Approx(peak));
  CHECK(m.brake_n(4.5) == peak);
  CHECK(m.brake_n(6.0) == Approx(peak));
  CHECK(m.brake_n(6.1) == Approx(0.5 * peak));  // release over 0.2 s
  CHECK(m.brake_n(6.2 + 1e-9) == 0.0);
  CHECK(m.brake_n(9.0) == 0.0);
  CHECK(m.brake_zero_s() == Approx(6.2));
  // Continuous: no step anywhere larger than the ramp's slope allows.
  double previous = m.brake_n(0.0);
  for (int i = 1; i <= 100000; ++i) {
    const double now = m.brake_n(10.0 * i / 100000.0);
    REQUIRE(std::abs(now - previous) <= peak / 0.2 * 1e-4 * 1.0001);
    previous = now;
  }
  for (int i = 0; i <= 100; ++i) CHECK(m.steer_rad(10.0 * i / 100) == Approx(0.0).margin(1e-15));  // sp = 0.5: no steer

  auto instant = s;
  instant.brake_release_s = 0.0;
  const Manoeuvre n = decode(g, instant);
  CHECK(n.brake_n(5.999) == peak);
  CHECK(n.brake_n(6.0 + 1e-9) == 0.0);
}

TEST_CASE("decode repairs first; a default manoeuvre does nothing; bad settings throw", "[encoding]") {
  const auto s = settings();
  std::vector<double> raw{0.9, 0.1, 1.4, -0.3, 0.5, 0.5, 0.5, 0.8, 0.2, 0.4, 2.0};
  auto fixed = raw;
  repair(fixed, s);
  const Manoeuvre a = decode(raw, s), b = decode(fixed, s);
  for (int i = 0; i <= 200; ++i) {
    const double t = 10.0 * i / 200;
    CHECK(a.steer_rad(t) == b.steer_rad(t));
    CHECK(a.brake_n(t) == b.brake_n(t));
  }
  const Manoeuvre none;
  CHECK(none.steer_rad(1.0) == 0.0);
  CHECK(none.brake_n(1.0) == 0.0);
  const auto zero_points = settings(SteerShape::clamped_spline, 0);
  Rng rng(1);
  const Manoeuvre z = decode(random_genes(rng, zero_points), zero_points);
  CHECK(z.steer_rad(4.0) == 0.0);

  auto bad = s;
  bad.horizon_s = 0.0;
  CHECK_THROWS_AS(decode(fixed, bad), InputError);
  bad = settings(SteerShape::thesis_polynomial, 25);
  CHECK_THROWS_AS(validate(bad), InputError);
  bad = s;
  bad.steer_points = -1;
  CHECK_THROWS_WITH(validate(bad), Catch::Contains("steer_points"));
  CHECK_THROWS_AS(decode(std::vector<double>(5, 0.5), s), std::invalid_argument);
}

namespace {
// ∫ δ dt and ∫ (t − st1·T) δ dt by the trapezoid rule on a fine grid: independent of the
// quadrature decode() uses.
std::array<double, 2> sampled_moments(const Manoeuvre& m) {
  const double a = m.steer_start_s(), b = m.steer_end_s();
  const int n = 20000;
  const double h = (b - a) / n;
  double m0 = 0.0, m1 = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = a + h * i, w = (i == 0 || i == n) ? 0.5 * h : h;
    const double d = m.steer_rad(t);
    m0 += w * d;
    m1 += w * d * (t - a);
  }
  return {m0, m1};
}
}  // namespace

TEST_CASE("steer balance: lane zeroes the steer's integral and its first moment", "[encoding]") {
  for (SteerShape shape : kShapes) {
    auto s = settings(shape, 5);
    int scaled = 0;
    for (const auto& g : random_gene_sets(s, 11, 100)) {
      s.steer_balance = SteerBalance::none;
      const Manoeuvre free = decode(g, s);
      const auto [f0, f1] = sampled_moments(free);
      const double window = free.steer_end_s() - free.steer_start_s();
      const double scale0 = s.steer_max_rad * window, scale1 = scale0 * window;
      s.steer_balance = SteerBalance::lane;
      const Manoeuvre lane = decode(g, s);
      const auto [l0, l1] = sampled_moments(lane);
      REQUIRE(std::abs(l0) < 1e-6 * scale0);
      REQUIRE(std::abs(l1) < 1e-6 * scale1);
      // Unbalanced steer is not balanced by chance (so the checks above can fail).
      CHECK(std::abs(f0) + std::abs(f1) / window > 1e-3 * scale0);
      // Same window and brake; knots stay within the steer range (scaled down when the projection overshoots).
      REQUIRE(lane.steer_start_s() == free.steer_start_s());
      REQUIRE(lane.steer_end_s() == free.steer_end_s());
      REQUIRE(lane.brake_peak_n() == free.brake_peak_n());
      double peak = 0.0;
      for (double v : lane.steer_knot_values_rad()) peak = std::max(peak, std::abs(v));
      REQUIRE(peak <= s.steer_max_rad * (1.0 + 1e-12));
      scaled += peak > s.steer_max_rad * (1.0 - 1e-12);
    }
    CHECK(scaled > 0);  // the scaling branch ran
  }
}

TEST_CASE("steer balance leaves balanced knots alone and mirrors exactly", "[encoding]") {
  auto s = settings();
  s.steer_balance = SteerBalance::lane;
  const GeneLayout L = gene_layout(s);
  for (auto g : random_gene_sets(s, 5, 50)) {
    // Knots already balanced (one projection's output, written back as genes) come back unchanged.
    const Manoeuvre once = decode(g, s);
    for (int k = 0; k < 5; ++k) g[L.sp_begin + k] = 0.5 * (once.steer_knot_values_rad()[k + 1] / s.steer_max_rad + 1.0);
    const Manoeuvre twice = decode(g, s);
    for (int k = 1; k <= 5; ++k)
      REQUIRE(twice.steer_knot_values_rad()[k] == Approx(once.steer_knot_values_rad()[k]).margin(1e-12));
  }
  const auto r = random_gene_sets(s, 6, 1).front();
  const Manoeuvre a = decode(r, s), b = decode(mirrored_steer(r, L), s);
  for (int i = 0; i <= 200; ++i) {
    const double t = s.horizon_s * i / 200.0;
    REQUIRE(a.steer_rad(t) == Approx(-b.steer_rad(t)).margin(1e-12));
  }
}

TEST_CASE("steer balance names: parse and print; unknown names are errors naming the option", "[encoding]") {
  for (SteerBalance b : {SteerBalance::none, SteerBalance::lane}) CHECK(parse_steer_balance(to_string(b), "x") == b);
  CHECK_THROWS_AS(parse_steer_balance("both", "--steer-balance"), InputError);
  CHECK_THROWS_WITH(parse_steer_balance("both", "--steer-balance"),
                    Catch::Contains("--steer-balance") && Catch::Contains("both"));
}
