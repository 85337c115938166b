#pragma once
// MATLAB Fuzzy Logic Toolbox FIS, as fuzzylite 6.0's FisImporter reads it.
// The format is narrower than an Engine, and rather than write a file that
// means something else, to_fis throws InputError when the engine needs what
// FIS cannot say: several rule blocks; outputs with different aggregation or
// defuzzifier; a centroid resolution other than 100 (fuzzylite reads FIS at
// its default of 100); lock-range on an input; a rule mixing `and` with `or`
// (FIS has one connector per rule) or naming a variable twice.
// Output default/lock values are written with fuzzylite's FIS extensions
// (Default=, LockPrevious=, LockRange=).
#include <string>

#include "fuzzy/engine.hpp"

namespace swerve::fuzzy {

std::string to_fis(const Engine& engine);

}  // namespace swerve::fuzzy
