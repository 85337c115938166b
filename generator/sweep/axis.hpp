#pragma once
// One axis of a grid file: a single value, a list, or a range.
//
//   speed_kmh = 50                                 one value
//   speed_kmh = [30, 50, 80]                       a list (no repeats)
//   speed_kmh = { start = 10, stop = 80, step = 5 }  start, start + step, ... up to stop INCLUDED
//
// A range's values are start + i·step rounded to 12 significant digits, so
// {start = 0.1, stop = 0.5, step = 0.1} gives exactly the doubles of the
// literals 0.1 ... 0.5 (a case's seed hashes its parameters: the same case
// written as a list or as a range must get the same seed).
#include <cstddef>
#include <string_view>
#include <vector>

#include "generator/io/toml_reader.hpp"
#include "generator/vehicle/params.hpp"

namespace swerve {

// More values than this on one axis is a typo, not a grid.
inline constexpr std::size_t max_axis_values = 100000;

// The axis `key` of `section` (marked known); `fallback` when the key is
// absent. Every value must pass `check`. Errors name the file, line and key.
std::vector<double> read_number_axis(TomlSection& section, std::string_view key, NumberCheck check,
                                     std::vector<double> fallback);

// A surface name or a list of them.
std::vector<Surface> read_surface_axis(TomlSection& section, std::string_view key, std::vector<Surface> fallback);

// The values of a range, without checks on the values themselves; empty when
// stop < start. Throws InputError (via `where`) when step <= 0 or the range is too long.
std::vector<double> expand_range(double start, double stop, double step, const TomlSection& where,
                                 const toml::node& node, std::string_view key);

}  // namespace swerve
