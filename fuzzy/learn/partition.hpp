#pragma once
// The fuzzy partition Wang–Mendel starts from: N evenly spaced triangles
// whose neighbours cross at 0.5, the two end ones as shoulders open to
// -inf/+inf so that values outside the range saturate instead of falling out
// of every term.
#include <cstddef>
#include <string>
#include <vector>

#include "fuzzy/engine/term.hpp"

namespace swerve::fuzzy {

// Term names: low/medium/high style for 2, 3, 5 and 7 terms, else mf1..mfN.
std::vector<std::string> partition_term_names(std::size_t term_count);

// term_count >= 2, minimum < maximum (InputError otherwise).
std::vector<Term> uniform_partition(double minimum, double maximum, std::size_t term_count);

// The same shape of partition on given centres (increasing, at least 2):
// neighbours cross at 0.5 between their centres, the ends are shoulders.
// What tuning moves when it moves a uniform partition's centres.
std::vector<Term> partition_from_centres(const std::vector<double>& centres);

// Index of the first term of highest membership at x (Wang–Mendel's "the set
// in which the sample has the highest membership"); writes that membership.
std::size_t best_term(const std::vector<Term>& terms, double x, double& membership_out);

}  // namespace swerve::fuzzy
