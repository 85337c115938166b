// `swerve eval`: probe a rulebase from the shell.
#include <fmt/core.h>
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzzy/engine/examples.hpp"
#include "fuzzy/io/fll.hpp"

namespace fz = swerve::fuzzy;
namespace fs = std::filesystem;

namespace {

struct Run {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Run eval(const std::string& rules, const std::string& stdin_text) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("swerve_eval_{}", ::getpid());
  fs::create_directories(dir);
  std::ofstream(dir / "in.txt") << stdin_text;
  const std::string cmd =
      fmt::format("'{}' eval '{}' <'{}' >'{}' 2>'{}'", SWERVE_BINARY, rules, (dir / "in.txt").string(),
                  (dir / "out.txt").string(), (dir / "err.txt").string());
  const int status = std::system(cmd.c_str());
  Run r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"), slurp(dir / "err.txt")};
  fs::remove_all(dir);
  return r;
}

}  // namespace

TEST_CASE("swerve eval prints the engine's outputs for each input row", "[fuzzy][cli]") {
  fz::Engine e = fz::example_portable_engine();
  const fs::path rules = fs::temp_directory_path() / fmt::format("swerve_eval_rules_{}.fll", ::getpid());
  std::ofstream(rules) << fz::to_fll(e);

  const Run ok = eval(rules.string(), "0.3 -0.2 7\n\n# comment\n0.9 0.5 1\n");
  CHECK(ok.exit_code == 0);
  CHECK(ok.err.empty());
  std::string expected;
  for (const auto& row : {std::vector<double>{0.3, -0.2, 7}, std::vector<double>{0.9, 0.5, 1}}) {
    const auto y = e.process(row);
    expected += fmt::format("{:.17g} {:.17g}\n", y[0], y[1]);
  }
  CHECK(ok.out == expected);

  const Run short_row = eval(rules.string(), "0.3 -0.2 7\n0.3 -0.2\n");
  CHECK(short_row.exit_code == 2);
  CHECK(short_row.err == "swerve: error: stdin:2: expected 3 values (a b c), found 2\n");

  const Run word = eval(rules.string(), "0.3 x 7\n");
  CHECK(word.exit_code == 2);
  CHECK(word.err == "swerve: error: stdin:1: value 2 ('x') is not a number\n");

  const Run missing = eval("/nonexistent/rules.fll", "");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err == "swerve: error: /nonexistent/rules.fll: cannot open file\n");
  fs::remove(rules);
}
