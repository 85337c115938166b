#pragma once
// MATLAB Fuzzy Logic Toolbox FIS, written so that MATLAB, GNU Octave's
// fuzzy-logic-toolkit and fuzzylite 6.0 all read it unchanged: only MATLAB's
// keys and membership functions, every parameter finite.
//
// The format is narrower than an Engine, and rather than write a file that
// means something else, to_fis throws InputError when the engine needs what
// FIS cannot say: several rule blocks; outputs with different aggregation or
// defuzzifier; a centroid resolution other than 100; lock-range on an input
// or on a weighted-average output (a centroid always lies in its range, so
// there it changes nothing); lock-previous; a term height other than 1; a
// term class MATLAB does not have (Binary, Concave, Cosine, Discrete, Ramp,
// Rectangle, Spike; SigmoidDifference, whose |difference| MATLAB's dsigmf
// does not take); a vertical edge (a == b or c == d) inside the inputs'
// reach; a rule mixing `and` with `or` or naming a variable twice.
//
// Two things are rewritten, exactly where they are used:
//  - an infinite vertex (a shoulder) becomes a finite one `fis_far_ranges`
//    ranges beyond its variable's range, so memberships are unchanged for
//    any value within that distance of the range;
//  - an output term's vertical edge at its range's end moves one range
//    beyond it (an output is only evaluated on its range).
// An output's default value is not written (FIS has no key for it): where no
// rule fires, fuzzylite returns NaN, Octave NaN and MATLAB the range's
// midpoint. swerve's fitted rulebases are complete grids, so some rule
// always fires.
#include <string>

#include "fuzzy/engine/engine.hpp"

namespace swerve::fuzzy {

inline constexpr double fis_far_ranges = 1000.0;

std::string to_fis(const Engine& engine);

}  // namespace swerve::fuzzy
