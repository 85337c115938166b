#pragma once
// Numbers in every exported file are written shortest-round-trip: reading
// them back (here or in fuzzylite, which parses with iostreams) gives the
// same double. fuzzylite's own default of 3 decimals would move the outputs.
#include <string>
#include <string_view>

namespace swerve::fuzzy {

// "nan", "inf", "-inf" or the shortest decimal that round-trips.
std::string format_number(double x);

// Whole-token parse (accepts nan/inf); false on anything else.
bool parse_number(std::string_view text, double& out);

}  // namespace swerve::fuzzy
