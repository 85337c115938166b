// swerve eval: probe a rulebase. Reads rows of input values (space-separated,
// in the FLL file's input order) on stdin, prints one row of outputs per line.
#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "fuzzy/engine/number_format.hpp"
#include "fuzzy/io/fll.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

void run_eval(const std::string& path) {
  fuzzy::Engine engine = fuzzy::read_fll_file(path);
  const std::size_t n_in = engine.inputs().size();
  std::vector<double> row(n_in);
  std::string names;
  for (const auto& v : engine.inputs()) names += (names.empty() ? "" : " ") + v.name;
  std::string line, out;
  for (std::size_t line_no = 1; std::getline(std::cin, line); ++line_no) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line.front() == '#') continue;
    std::istringstream words(line);
    std::size_t n = 0;
    for (std::string word; words >> word; ++n) {
      if (n >= n_in) {
        throw InputError(
            fmt::format("stdin:{}: expected {} value{} ({}), found more", line_no, n_in, n_in == 1 ? "" : "s", names));
      }
      if (!fuzzy::parse_number(word, row[n])) {
        throw InputError(fmt::format("stdin:{}: value {} ('{}') is not a number", line_no, n + 1, word));
      }
    }
    if (n != n_in) {
      throw InputError(
          fmt::format("stdin:{}: expected {} value{} ({}), found {}", line_no, n_in, n_in == 1 ? "" : "s", names, n));
    }
    const auto y = engine.process(row);
    out.clear();
    for (std::size_t k = 0; k < y.size(); ++k) fmt::format_to(std::back_inserter(out), "{}{:.17g}", k ? " " : "", y[k]);
    out += '\n';
    std::fwrite(out.data(), 1, out.size(), stdout);
  }
  if (std::cin.bad()) throw InputError("stdin: read error");
}

}  // namespace

void add_eval(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Evaluate a fuzzy rulebase (FLL) on rows of inputs read from stdin (space-separated, in the file's "
      "input order; blank and #-lines skipped); prints one row of outputs per line (%.17g)");
  cmd->add_option("rules", *path, "rulebase in FuzzyLite Language (.fll)")->required();
  cmd->callback([path] { run_eval(*path); });
}

}  // namespace swerve::cli
