#pragma once
// Has fuzzylite 6.0 (/usr/bin/fuzzylite, Debian package `fuzzylite`)
// evaluate an exported engine in its data-file mode and compares with our
// engine: shared by the export cross-check and the `swerve fit` tests.
#include <fmt/core.h>
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine/engine.hpp"

namespace swerve::test::fuzzylite {

namespace fz = swerve::fuzzy;
namespace fs = std::filesystem;

inline constexpr const char* fuzzylite_binary = "/usr/bin/fuzzylite";

inline std::string slurp(const fs::path& p) {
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
inline std::vector<std::vector<double>> probe_points(const fz::Engine& e, std::size_t random_count) {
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
      std::visit(
          [&](const auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, fz::Triangle>)
              vertices = {s.a, s.b, s.c};
            else if constexpr (std::is_same_v<S, fz::Trapezoid>)
              vertices = {s.a, s.b, s.c, s.d};
            else if constexpr (std::is_same_v<S, fz::Gaussian>)
              vertices = {s.mean};
          },
          t.shape);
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
inline std::vector<std::vector<double>> run_fuzzylite(const std::string& engine_text, const std::string& format,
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
  const std::string cmd =
      fmt::format("{} -i '{}' -if {} -o '{}' -of fld -d '{}' -decimals 15 -dheader false -dinputs false >'{}' 2>'{}'",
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
inline double compare(fz::Engine engine, const std::string& text, const std::string& format, std::size_t random_count) {
  const auto points = probe_points(engine, random_count);
  REQUIRE(points.size() >= 1000);
  const auto theirs = run_fuzzylite(text, format, points, engine.outputs().size());
  engine.restart();
  double worst = 0.0;
  for (std::size_t n = 0; n < points.size(); ++n) {
    const auto ours = engine.process(points[n]);
    for (std::size_t o = 0; o < ours.size(); ++o) {
      INFO("point " << n << ", output " << engine.outputs()[o].name);
      // NaN only where both say so: no rule fired and the default is NaN.
      if (std::isnan(ours[o]) && std::isnan(theirs[n][o])) continue;
      REQUIRE(std::isfinite(ours[o]));
      REQUIRE(std::isfinite(theirs[n][o]));
      const auto& v = engine.outputs()[o];
      worst = std::max(worst, std::abs(ours[o] - theirs[n][o]) / (v.maximum - v.minimum));
    }
  }
  return worst;
}

}  // namespace swerve::test::fuzzylite
