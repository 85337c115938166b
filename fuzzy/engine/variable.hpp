#pragma once
// Linguistic variables. Ranges carry the unit of the quantity the variable
// names (a variable called gap_m has its range in metres); the engine itself
// is unit-agnostic, so the fields are plain `minimum`/`maximum`.
#include <limits>
#include <string>
#include <vector>

#include "fuzzy/engine/norms.hpp"
#include "fuzzy/engine/term.hpp"

namespace swerve::fuzzy {

struct InputVariable {
  std::string name;
  double minimum = 0.0;
  double maximum = 1.0;
  std::vector<Term> terms;
  // Clamp the input into [minimum, maximum] before fuzzifying.
  bool lock_range = false;
};

struct OutputVariable {
  std::string name;
  double minimum = 0.0;
  double maximum = 1.0;
  std::vector<Term> terms;
  // Taken when no rule fires for this output (fuzzylite: `default`).
  double default_value = std::numeric_limits<double>::quiet_NaN();
  SNorm aggregation = SNorm::maximum;
  Defuzzifier defuzzifier = Defuzzifier::centroid;
  // Centroid: number of midpoint-rule samples over [minimum, maximum].
  // 100 is fuzzylite's default and the only value FIS and FCL can express.
  int resolution = 100;
  // Clamp the defuzzified value into [minimum, maximum].
  bool lock_range = false;
  // When no rule fires, repeat the last finite output instead of the default.
  bool lock_previous = false;
};

}  // namespace swerve::fuzzy
