#pragma once
// Which names survive all three formats. fuzzylite tokenises rules on spaces
// and looks every token up as a keyword, hedge or built-in function first, so
// a term called `very` or `max` would silently change a rule's meaning there.
#include <string>
#include <string_view>

namespace swerve::fuzzy {

// Empty if `name` is a usable identifier ([A-Za-z_][A-Za-z0-9_]*, not
// reserved), else a short reason.
std::string name_problem(std::string_view name);

// Engine and rule-block names are labels, not rule tokens: anything on one
// line without '#' (a comment in FLL/FIS/FCL) or surrounding blanks; may be
// empty. Empty if fine, else the reason.
std::string label_problem(std::string_view label);

}  // namespace swerve::fuzzy
