#pragma once
// The fuzz entry points: one function per kind of user input, each running the
// bytes through the same reading and validation code the commands use, so the
// libFuzzer targets (fuzz/fuzz_*.cpp) and the regression test
// (tests/test_fuzz_regressions.cpp) exercise exactly what a user's file meets.
//
// Contract: bad input ends as a Verdict with `accepted = false` and the
// command's one-line InputError message. Anything else escaping (another
// exception type, which the CLI reports as an internal error, exit 1), a
// crash, a hang or a sanitizer report is a finding. An accepted input is also
// checked for what must hold of it (finite horizons and trajectories, an FLL
// engine that round-trips); a violation throws std::logic_error.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace swerve::fuzz {

struct Verdict {
  bool accepted = false;
  std::string error;  // the InputError's message when rejected
};

// A grid / scenario file: parse_grid (settings and vehicle sections included),
// then what generate and replay do with it before solving: the case selection,
// the shard partition by expected cost, each case's horizon, encoding, warm-start
// seeds, seed and dataset header.
Verdict grid_input(std::string_view text);

// A vehicle parameter file (--vehicle), then a short braked swerve with it on
// both models: the trajectory must stay finite.
Verdict vehicle_input(std::string_view text);

// The inputs CSV of `swerve simulate`, with simulate's checks, then a short
// run of the table (at most 10 s at a 10 ms step): the trajectory must stay finite.
Verdict simulate_csv_input(std::string_view text);

// An FLL rulebase as `replay`/`eval` read it, its feature binding, evaluation
// on inputs inside, at and beyond the ranges, and the FLL round trip.
Verdict fll_input(std::string_view text);

// HDF5 bytes written to `scratch_dir`/input.h5 and read the ways the commands
// read files: `inspect` (overview, schema check, digest), `fit` (training set
// or dataset), `merge` (into scratch_dir/merged.h5) and generate --resume's part
// reader. Rejected if every reader rejected it. `scratch_dir` must exist and be
// private to the caller (one per process).
Verdict h5_input(std::span<const std::uint8_t> bytes, const std::filesystem::path& scratch_dir);

}  // namespace swerve::fuzz
