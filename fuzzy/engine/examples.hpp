#pragma once
// Small engines that between them use every feature of the engine; the
// cross-check against fuzzylite, the round-trip tests and the docs use them.
#include "fuzzy/engine/engine.hpp"

namespace swerve::fuzzy {

// Expressible in all three formats (FIS as MATLAB reads it): Min/Max/centroid
// at resolution 100, triangles, shoulders to +-inf, output terms with a
// vertical edge at their range's end, Gaussians, `not`, `or`, weights,
// several conclusions per rule, and input regions where no rule fires
// (outputs take their defaults there).
Engine example_portable_engine();

// Every term class, on one input and one output (after fuzzylite's own
// AllTerms example): rule k maps the input's k-th term to the output's.
Engine example_all_terms_engine();

// FLL only: two rule blocks with product / algebraic sum / bounded
// difference operators, parentheses mixing `and` with `or`, bounded-sum
// aggregation, resolution 200, lock-range on an input and an output,
// lock-previous, and a weighted-average output with Constant terms.
Engine example_full_engine();

}  // namespace swerve::fuzzy
