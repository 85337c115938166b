#pragma once
// Warm starts for a case's search: a few members built from the case alone,
// shaped like the manoeuvre every successful solution resembles (out of the
// lane, past the obstacle, back, straightened). A uniform random population
// rarely contains one whose steer lobes alternate in the right order, and at
// tight gaps DE spends its budget finding that order instead of refining it.
//
// The steer window starts at t = 0 and ends at a multiple of the predicted
// collision time; its knots follow the out-and-back template
//   g(u) = sin(4 pi u) for u < 1/2,  -sin(4 pi u) after
// (lateral acceleration out, straighten, back, straighten), scaled to a
// fraction of the friction-limited steer angle, on the side the car passes
// the obstacle (passing_shift: the smaller shift that stays on the road). Some seeds brake at the same time,
// some do not. Seeds depend only on the case and the encoding, so a case's
// result still depends on nothing else.
#include <vector>

#include "generator/manoeuvre/case.hpp"
#include "generator/manoeuvre/encoding.hpp"

namespace swerve {

// The out-and-back template at u in [0, 1] of the steer window.
double out_and_back(double u);

// Row-major seeds x gene_count(encoding), every row repaired.
// `friction_steer_rad`: the road-wheel angle of a car cornering at the
// friction limit at the case's speed.
std::vector<double> manoeuvre_seeds(const EncodingSettings& encoding, double friction_steer_rad, PassSide side);

}  // namespace swerve
