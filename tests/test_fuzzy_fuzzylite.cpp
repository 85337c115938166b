// The exported files must mean what our engine computes: fuzzylite 6.0 (the
// reference implementation, Debian package `fuzzylite`) evaluates each export
// on the same points and must agree to 1e-6 of each output's range.
#include <fmt/core.h>
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine/examples.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/wang_mendel.hpp"
#include "fuzzylite_check.hpp"
#include "generator/util/error.hpp"

namespace fz = swerve::fuzzy;
using swerve::test::fuzzylite::compare;

namespace {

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

namespace {
// FIS has no default value: fuzzylite reads it with NaN, which is what our
// engine gives where no rule fires once its defaults are NaN too.
fz::Engine without_defaults(const fz::Engine& e) {
  auto outputs = e.outputs();
  for (auto& v : outputs) v.default_value = NAN;
  return fz::Engine(e.name(), e.inputs(), outputs, e.rule_blocks(), e.description());
}
}  // namespace

TEST_CASE("fuzzylite evaluates our FLL, FIS and FCL exports as our engine does", "[fuzzy][fuzzylite]") {
  for (const fz::Engine& engine : {fz::example_portable_engine(), fitted_engine()}) {
    INFO("engine " << engine.name());
    CHECK(compare(engine, fz::to_fll(engine), "fll", 1000) <= 1e-6);
    CHECK(compare(without_defaults(engine), fz::to_fis(engine), "fis", 1000) <= 1e-6);
    CHECK(compare(engine, fz::to_fcl(engine), "fcl", 1000) <= 1e-6);
  }
}

TEST_CASE("fuzzylite computes every term class as our engine does", "[fuzzy][fuzzylite]") {
  const fz::Engine engine = fz::example_all_terms_engine();
  CHECK(compare(engine, fz::to_fll(engine), "fll", 3000) <= 1e-12);
  CHECK(compare(engine, fz::to_fcl(engine), "fcl", 3000) <= 1e-12);
}

TEST_CASE("fuzzylite's own Mamdani examples read and evaluate as fuzzylite does", "[fuzzy][fuzzylite]") {
  // Debian's fuzzylite package ships some of fuzzylite's examples; the ones
  // our engine reads must give fuzzylite's numbers.
  const std::filesystem::path dir = "/usr/share/doc/fuzzylite/examples/original/mamdani";
  if (!std::filesystem::exists(dir)) FAIL("fuzzylite's examples are missing: apt-get install fuzzylite");
  std::size_t read = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".fll") continue;
    const std::string text = swerve::test::fuzzylite::slurp(entry.path());
    std::optional<fz::Engine> engine;
    try {
      engine.emplace(fz::read_fll(text, entry.path().filename().string()));
    } catch (const swerve::InputError& e) {
      // What we do not read yet (hedges, chained engines, maximum
      // defuzzifiers) must be refused with a reason, never misread.
      INFO(e.what());
      CHECK(std::string(e.what()).find("fll:") != std::string::npos);
      continue;
    }
    INFO("example " << entry.path().filename());
    CHECK(compare(*engine, text, "fll", 1000) <= 1e-12);
    ++read;
  }
  CHECK(read >= 3);  // AllTerms, SimpleDimmer, the Octave tip calculator
}

TEST_CASE("fuzzylite agrees on the FLL-only features", "[fuzzy][fuzzylite]") {
  const fz::Engine engine = fz::example_full_engine();
  // Rows are evaluated in order by both, so lock-previous state is compared too.
  CHECK(compare(engine, fz::to_fll(engine), "fll", 1500) <= 1e-6);
}
