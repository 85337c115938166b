#pragma once
// A solved case as a summary: one JSON object (`--json`) or a few lines for people.
#include <nlohmann/json.hpp>
#include <string>

#include "generator/manoeuvre/solve.hpp"

namespace swerve {

nlohmann::ordered_json solve_summary_json(const SolveResult& r);
std::string solve_summary_text(const SolveResult& r);

}  // namespace swerve
