#pragma once
// FuzzyLite Language: fuzzylite's native format, and the one format that can
// hold everything an Engine can (resolution, lock-range on inputs, several
// rule blocks), so it round-trips exactly: read_fll(to_fll(e)) == e.
#include <string>
#include <string_view>

#include "fuzzy/engine/engine.hpp"

namespace swerve::fuzzy {

std::string to_fll(const Engine& engine);

// Throws InputError "<filename>:<line>: <problem>" for a malformed file
// (unknown keyword, bad number, term outside its range, rule naming a missing
// variable or term, ...). Descriptions of variables and rule blocks are
// accepted and dropped; `enabled: false` and activation methods other than
// General are rejected rather than half-supported.
Engine read_fll(std::string_view text, std::string_view filename);

// Reads the file; an unreadable file is an InputError naming it.
// The text of an FLL file; throws InputError if it cannot be read or is plainly
// not FLL (an HDF5 file, no 'Engine:' line).
std::string read_fll_text(const std::string& path);
Engine read_fll_file(const std::string& path);

}  // namespace swerve::fuzzy
