#pragma once
// The inputs CSV of `swerve simulate`: header t_s,steer_rad,brake_n (no other
// column), t_s strictly increasing, brake_n >= 0, every value finite (csv.hpp).
// Errors are InputError "FILE:LINE: column k 'name': problem" or "FILE: row N: ...".
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "generator/sim/input_table.hpp"

namespace swerve {

InputTable read_input_csv(const std::filesystem::path& path);
// The same on text already read; `file` names it in messages.
InputTable parse_input_csv(std::string_view text, const std::string& file);

// How long `simulate` runs: --duration-s if given, else the last row's time;
// it must lie in (0, 600] s (InputError naming --duration-s otherwise).
double simulate_duration_s(const InputTable& table, std::optional<double> duration_s);

}  // namespace swerve
