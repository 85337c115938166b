#pragma once
// "Class p1 p2 ... [height]" as FLL and FCL write a term (fuzzylite's
// Term::parameters(): the height only when it is not 1).
#include <string>
#include <vector>

#include "fuzzy/engine/term.hpp"

namespace swerve::fuzzy {

std::string shape_parameters(const Shape& s);

// Builds a shape from fuzzylite's class name and parameters; returns an
// empty string on success or the problem.
std::string parse_shape(const std::string& class_name, const std::vector<double>& parameters, Shape& out);

}  // namespace swerve::fuzzy
