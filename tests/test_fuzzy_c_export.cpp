// The C export compiled with the system's C compiler (-std=c99 -pedantic
// -Werror) and run: it must compute what our engine computes, to 1e-9 of
// each output's range in double, on 10^5 random points.
#include <fmt/core.h>
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine/examples.hpp"
#include "fuzzy/io/c_export.hpp"
#include "fuzzy/io/exports.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzylite_check.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;
namespace fs = std::filesystem;

namespace {

// A driver that reads rows of inputs (text) and prints rows of outputs.
constexpr const char* driver = R"(#include <stdio.h>
#include "engine.h"
int main(void) {
  engine_real in[ENGINE_INPUTS], out[ENGINE_OUTPUTS];
  engine_state state;
  int i;
  engine_restart(&state);
  for (;;) {
    for (i = 0; i < ENGINE_INPUTS; ++i) {
      double x;
      if (scanf("%lf", &x) != 1) return 0;
      in[i] = (engine_real)x;
    }
    engine_process(in, out, &state);
    for (i = 0; i < ENGINE_OUTPUTS; ++i) printf(i ? " %.17g" : "%.17g", (double)out[i]);
    printf("\n");
  }
}
)";

// Worst |C - engine| / output range over the points (NaN only where both are).
double worst_difference(fz::Engine engine, fz::CReal real, std::size_t count) {
  swerve::test::fuzzylite::TempDir dir;
  const fz::CSource c = fz::to_c(engine, "engine", real);
  std::ofstream(dir.path / "engine.h") << c.header;
  std::ofstream(dir.path / "engine.c") << c.source;
  std::ofstream(dir.path / "main.c") << driver;
  const std::string compile =
      fmt::format("cd '{}' && '{}' -std=c99 -pedantic -Wall -Wextra -Werror -O2 engine.c main.c -lm -o engine 2>cc.txt",
                  dir.path.string(), SWERVE_C_COMPILER);
  const int rc = std::system(compile.c_str());
  if (rc != 0) {
    std::ifstream err(dir.path / "cc.txt");
    std::stringstream s;
    s << err.rdbuf();
    FAIL("the C export does not compile: " << s.str());
  }
  // fuzzylite_check's probes: random points over the widened ranges, then
  // every term vertex and +-5e-7 beside it (fuzzylite's 1e-6 tolerance).
  const auto rows = swerve::test::fuzzylite::probe_points(engine, count);
  {
    std::ofstream in(dir.path / "in.txt");
    for (const auto& p : rows) {
      for (std::size_t i = 0; i < p.size(); ++i) in << fmt::format("{}{:.17g}", i ? " " : "", p[i]);
      in << "\n";
    }
  }
  REQUIRE(std::system(fmt::format("cd '{}' && ./engine <in.txt >out.txt", dir.path.string()).c_str()) == 0);
  std::ifstream out(dir.path / "out.txt");
  engine.restart();
  double worst = 0.0;
  std::size_t n = 0;
  for (std::string line; std::getline(out, line); ++n) {
    REQUIRE(n < rows.size());
    std::istringstream ls(line);
    const auto ours = engine.process(rows[n]);
    for (std::size_t o = 0; o < ours.size(); ++o) {
      std::string token;
      REQUIRE(ls >> token);
      const double theirs = token.find("nan") != std::string::npos ? NAN : std::stod(token);
      if (std::isnan(ours[o]) && std::isnan(theirs)) continue;
      INFO("row " << n << ", output " << engine.outputs()[o].name << ": engine " << ours[o] << ", C " << theirs);
      REQUIRE(std::isfinite(theirs));
      const auto& v = engine.outputs()[o];
      worst = std::max(worst, std::abs(ours[o] - theirs) / (v.maximum - v.minimum));
    }
  }
  REQUIRE(n == rows.size());
  return worst;
}

}  // namespace

TEST_CASE("the C export computes our engine's outputs (double, 10^5 points)", "[fuzzy][c]") {
  const fs::path replay = fs::path(SWERVE_SOURCE_DIR) / "examples/replay";
  std::vector<fz::Engine> engines = {fz::example_portable_engine(), fz::example_full_engine(),
                                     fz::example_all_terms_engine()};
  for (const char* f : {"learned.fll", "cascade.fll"}) engines.push_back(fz::read_fll_file((replay / f).string()));
  for (const fz::Engine& e : engines) {
    INFO("engine " << e.name());
    CHECK(worst_difference(e, fz::CReal::float64, e.name() == "swerve_fuzzy" ? 100'000 : 20'000) <= 1e-9);
  }
}

TEST_CASE("the C export in float stays within float's rounding of our engine", "[fuzzy][c]") {
  const fz::Engine e = fz::read_fll_file((fs::path(SWERVE_SOURCE_DIR) / "examples/replay/learned.fll").string());
  CHECK(worst_difference(e, fz::CReal::float32, 20'000) <= 1e-4);
}

TEST_CASE("the C export names its API after the file and refuses what an ECU table cannot hold", "[fuzzy][c]") {
  const auto files = fz::export_engine(fz::example_portable_engine(), "c", "out/my-rules.v2");
  REQUIRE(files.size() == 2);
  CHECK(files[0].extension == ".c");
  CHECK(files[1].extension == ".h");
  CHECK_THAT(files[1].text, Catch::Contains("void my_rules_v2_process(const my_rules_v2_real in[MY_RULES_V2_INPUTS]"));
  CHECK_THAT(files[0].text, Catch::Contains("#include \"my_rules_v2.h\""));
  CHECK_THAT(files[0].text, !Catch::Contains("malloc"));
  CHECK(fz::c_identifier("2fast") == "_2fast");
  auto outputs = fz::example_portable_engine().outputs();
  outputs[0].resolution = 100'000;
  const fz::Engine big("big", fz::example_portable_engine().inputs(), outputs,
                       fz::example_portable_engine().rule_blocks());
  CHECK_THROWS_WITH(fz::to_c(big, "big", fz::CReal::float64), Catch::Contains("table values"));
  CHECK_THROWS_WITH(fz::parse_c_real("half", "--c-real"),
                    "--c-real: unknown C real type 'half' (expected double or float)");
}
