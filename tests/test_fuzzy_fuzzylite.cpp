// The exported files must mean what our engine computes: fuzzylite 6.0 (the
// reference implementation, Debian package `fuzzylite`) evaluates each export
// on the same points and must agree to 1e-6 of each output's range.
#include <catch2/catch.hpp>
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "fuzzy/examples.hpp"
#include "fuzzy/fcl.hpp"
#include "fuzzy/fis.hpp"
#include "fuzzy/fll.hpp"
#include "fuzzy/wang_mendel.hpp"

namespace fz = swerve::fuzzy;
namespace fs = std::filesystem;

namespace {

constexpr const char* fuzzylite_binary = "/usr/bin/fuzzylite";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct TempDir {
  fs::path path;
  TempDir() {
    static int counter = 0;
    path = fs::temp_directory_path() / fmt::format("swerve_fuzzylite_{}_{}", ::getpid(), counter++);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Random points over each input's range widened by 20% (to exercise
// shoulders and lock-range), plus every term vertex +-0 and +-5e-7 (to
// exercise fuzzylite's 1e-6 comparison tolerance).
std::vector<std::vector<double>> probe_points(const fz::Engine& e, std::size_t random_count) {
  std::mt19937_64 rng(20240601);
  std::vector<std::vector<double>> points;
  for (std::size_t n = 0; n < random_count; ++n) {
    std::vector<double> p;
    for (const auto& v : e.inputs()) {
      const double span = v.maximum - v.minimum;
      p.push_back(std::uniform_real_distribution<double>(v.minimum - 0.2 * span, v.maximum + 0.2 * span)(rng));
    }
    points.push_back(p);
  }
  for (std::size_t i = 0; i < e.inputs().size(); ++i) {
    for (const auto& t : e.inputs()[i].terms) {
      std::vector<double> vertices;
      std::visit([&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, fz::Triangle>) vertices = {s.a, s.b, s.c};
        else if constexpr (std::is_same_v<S, fz::Trapezoid>) vertices = {s.a, s.b, s.c, s.d};
        else if constexpr (std::is_same_v<S, fz::Gaussian>) vertices = {s.mean};
      }, t.shape);
      for (double x : vertices) {
        if (!std::isfinite(x)) continue;
        for (double dx : {0.0, 5e-7, -5e-7}) {
          std::vector<double> p = points[points.size() % random_count];
          p[i] = x + dx;
          points.push_back(p);
        }
      }
    }
  }
  return points;
}

// Runs fuzzylite's data-file mode and returns its output rows.
std::vector<std::vector<double>> run_fuzzylite(const std::string& engine_text, const std::string& format,
                                               const std::vector<std::vector<double>>& points,
                                               std::size_t output_count) {
  if (!fs::exists(fuzzylite_binary)) {
    FAIL("fuzzylite is not installed: run `apt-get install fuzzylite` (the cross-check needs /usr/bin/fuzzylite)");
  }
  TempDir dir;
  const fs::path engine = dir.path / ("engine." + format), data = dir.path / "inputs.fld",
                 out = dir.path / "outputs.fld", so = dir.path / "stdout.txt", se = dir.path / "stderr.txt";
  std::ofstream(engine) << engine_text;
  {
    std::ofstream d(data);
    for (const auto& p : points) {
      for (std::size_t i = 0; i < p.size(); ++i) d << fmt::format("{}{:.17g}", i ? " " : "", p[i]);
      d << "\n";
    }
  }
  const std::string cmd = fmt::format(
      "{} -i '{}' -if {} -o '{}' -of fld -d '{}' -decimals 15 -dheader false -dinputs false >'{}' 2>'{}'",
      fuzzylite_binary, engine.string(), format, out.string(), data.string(), so.string(), se.string());
  const int rc = std::system(cmd.c_str());
  INFO("command: " << cmd);
  REQUIRE(rc == 0);
  // fuzzylite reports import problems (e.g. a dropped rule) on stdout and
  // still exits 0, so silence on both streams is part of success.
  const std::string out_text = slurp(so), err_text = slurp(se);
  INFO("fuzzylite stdout: " << out_text << "\nstderr: " << err_text);
  REQUIRE(out_text.find_first_not_of(" \n") == std::string::npos);
  REQUIRE(err_text.empty());

  std::vector<std::vector<double>> rows;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::vector<double> row;
    for (std::string tok; ls >> tok;) row.push_back(tok == "nan" ? NAN : std::stod(tok));
    REQUIRE(row.size() == output_count);
    rows.push_back(row);
  }
  REQUIRE(rows.size() == points.size());
  return rows;
}

// Max |difference| / output range over all points and outputs.
double compare(fz::Engine engine, const std::string& text, const std::string& format, std::size_t random_count) {
  const auto points = probe_points(engine, random_count);
  REQUIRE(points.size() >= 1000);
  const auto theirs = run_fuzzylite(text, format, points, engine.outputs().size());
  engine.restart();
  double worst = 0.0;
  for (std::size_t n = 0; n < points.size(); ++n) {
    const auto ours = engine.process(points[n]);
    for (std::size_t o = 0; o < ours.size(); ++o) {
      INFO("point " << n << ", output " << engine.outputs()[o].name);
      REQUIRE(std::isfinite(ours[o]));
      REQUIRE(std::isfinite(theirs[n][o]));
      const auto& v = engine.outputs()[o];
      worst = std::max(worst, std::abs(ours[o] - theirs[n][o]) / (v.maximum - v.minimum));
    }
  }
  return worst;
}

fz::Engine fitted_engine() {
  // A Wang–Mendel rulebase over a smooth function: many rules, all shoulders.
  std::vector<fz::FitVariable> in = {{"p", 0, 1, 5}, {"q", -2, 2, 5}, {"r", 0, 10, 3}};
  std::vector<fz::FitVariable> out = {{"u", -1, 1, 5, 0.0}, {"s", 0, 5, 7, 2.5}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> xs, ys;
  for (int n = 0; n < 400; ++n) {
    const double p = U(rng), q = -2 + 4 * U(rng), r = 10 * U(rng);
    xs.insert(xs.end(), {p, q, r});
    ys.insert(ys.end(), {std::sin(3 * p) * std::tanh(q), 2.5 + 2.4 * std::cos(p + q + 0.3 * r)});
  }
  return fz::wang_mendel(in, out, xs, ys, {"fitted", 100});
}

}  // namespace

TEST_CASE("fuzzylite evaluates our FLL, FIS and FCL exports as our engine does", "[fuzzy][fuzzylite]") {
  for (const fz::Engine& engine : {fz::example_portable_engine(), fitted_engine()}) {
    INFO("engine " << engine.name());
    CHECK(compare(engine, fz::to_fll(engine), "fll", 1000) <= 1e-6);
    CHECK(compare(engine, fz::to_fis(engine), "fis", 1000) <= 1e-6);
    CHECK(compare(engine, fz::to_fcl(engine), "fcl", 1000) <= 1e-6);
  }
}

TEST_CASE("fuzzylite agrees on the FLL-only features", "[fuzzy][fuzzylite]") {
  const fz::Engine engine = fz::example_full_engine();
  // Rows are evaluated in order by both, so lock-previous state is compared too.
  CHECK(compare(engine, fz::to_fll(engine), "fll", 1500) <= 1e-6);
}
