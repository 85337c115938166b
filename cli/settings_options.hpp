#pragma once
// The command-line options of the settings table's rows that have one
// (generator/manoeuvre/settings_table.hpp): each writes its field of `s` when
// given, checked against the row's range and named by its option in errors.
#include "cli/commands.hpp"
#include "generator/manoeuvre/solve.hpp"

namespace swerve::cli {

// `s` must outlive the parse (the options write into it); its values at the
// call are the defaults the help shows.
void add_settings_options(CLI::App& cmd, SolveSettings& s);

}  // namespace swerve::cli
