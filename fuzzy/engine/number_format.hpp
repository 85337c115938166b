#pragma once
// Numbers in every exported file are written shortest-round-trip: reading
// them back (here or in fuzzylite, which parses with iostreams) gives the
// same double. fuzzylite's own default of 3 decimals would move the outputs.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace swerve::fuzzy {

// "nan", "inf", "-inf" or the shortest decimal that round-trips.
std::string format_number(double x);

// Whole-token parse (accepts nan/inf); false on anything else.
bool parse_number(std::string_view text, double& out);

// An option's value of exactly `count` comma-separated finite numbers;
// otherwise InputError "OPTION: expected EXPECTED (got 'TEXT')".
std::vector<double> parse_number_list(std::string_view text, std::size_t count, std::string_view expected,
                                      std::string_view option);

}  // namespace swerve::fuzzy
