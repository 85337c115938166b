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
  swerve::cli::add_export(app);
  swerve::cli::add_generate(app);
  swerve::cli::add_inspect(app);
  swerve::cli::add_merge(app);
  swerve::cli::add_replay(app);
  swerve::cli::add_fit(app);
  swerve::cli::add_settings(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; everything else is
    // bad input like any other: one line, exit 2.
    if (e.get_exit_code() == 0) return app.exit(e);
    fmt::print(stderr, "swerve: error: {} ({})\n", swerve::cli::parse_error_text(app, argc, argv, e),
               swerve::cli::help_hint(app));
    return 2;
  } catch (const swerve::InputError& e) {
    fmt::print(stderr, "swerve: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "swerve: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
