#pragma once
// Each subcommand lives in its own cli/cmd_*.cpp and adds itself to the app.
// The callback it installs throws swerve::InputError for user mistakes; main()
// turns that into a one-line message and exit code 2.
#include <CLI/CLI.hpp>

namespace swerve::cli {

void add_simulate(CLI::App& app);
void add_solve(CLI::App& app);
void add_eval(CLI::App& app);
void add_export(CLI::App& app);
void add_generate(CLI::App& app);
void add_inspect(CLI::App& app);
void add_merge(CLI::App& app);
void add_replay(CLI::App& app);
void add_fit(CLI::App& app);
void add_settings(CLI::App& app);

}  // namespace swerve::cli

namespace swerve::cli {

// CLI11's message for a command-line error, made one line and specific (an
// unknown subcommand is named as such rather than "A subcommand is required").
std::string parse_error_text(const CLI::App& app, int argc, char** argv, const CLI::ParseError& e);
// "swerve simulate --help lists the options", for the subcommand that was parsed.
std::string help_hint(const CLI::App& app);

}  // namespace swerve::cli
