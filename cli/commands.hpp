#pragma once
// Each subcommand lives in its own cli/cmd_*.cpp and adds itself to the app.
// The callback it installs throws swerve::InputError for user mistakes; main()
// turns that into a one-line message and exit code 2.
#include <CLI/CLI.hpp>

namespace swerve::cli {

void add_simulate(CLI::App& app);
void add_solve(CLI::App& app);
void add_eval(CLI::App& app);
void add_generate(CLI::App& app);
void add_inspect(CLI::App& app);
void add_merge(CLI::App& app);
void add_replay(CLI::App& app);
void add_fit(CLI::App& app);

}  // namespace swerve::cli
