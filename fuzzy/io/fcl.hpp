#pragma once
// IEC 61131-7 Fuzzy Control Language, in the dialect fuzzylite 6.0's
// FclImporter reads: terms as `TERM name := Triangle a b c;` (fuzzylite class
// names, not point lists, which it would read as a Discrete term), lowercase
// rule keywords, `DEFAULT := v;`, `LOCK : PREVIOUS | RANGE;`.
// FCL cannot hold a centroid resolution (fuzzylite reads it at 100) nor
// lock-range on an input; to_fcl throws InputError for such engines.
#include <string>

#include "fuzzy/engine/engine.hpp"

namespace swerve::fuzzy {

std::string to_fcl(const Engine& engine);

}  // namespace swerve::fuzzy
