#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "generator/util/error.hpp"
#include "generator/util/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swerve: optimal collision-avoidance manoeuvres and a fuzzy controller learnt from them"};
  app.require_subcommand(1);
  app.set_version_flag("--version", swerve::swerve_version() + " (" + swerve::swerve_commit() + ")");
  swerve::cli::add_simulate(app);
  swerve::cli::add_solve(app);
  swerve::cli::add_eval(app);
  swerve::cli::add_generate(app);
  swerve::cli::add_inspect(app);
  swerve::cli::add_merge(app);
  swerve::cli::add_replay(app);
  swerve::cli::add_fit(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const swerve::InputError& e) {
    fmt::print(stderr, "swerve: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "swerve: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
