#pragma once
// The manoeuvres a safety engineer tries first, as members of a case's
// encoding, so that the search starts from them and its result is never worse
// than any of them (docs/method.md §9: a label beaten by a simple manoeuvre teaches the
// controller the wrong thing):
//
//   full-brake        full braking from t = 0, no steer;
//   steer-only        the out-and-back steer template (seeds.hpp) from t = 0
//                     at the friction limit's steer angle, no brake: the
//                     evasion behind docs/method.md §8's steering limit, with its return
//                     to the lane; window and amplitude scanned;
//   brake-then-steer  full braking, released over brake_release_s so that it
//                     is off at t_b (or at brake_release_s, if t_b is
//                     earlier), then the same template from t_b at the steer
//                     angle of the speed left then; t_b (before P, as the
//                     encoding requires), window and amplitude scanned.
//
// A family with parameters is scanned on a small fixed grid and its best
// member by better() at the search step stands for it. Everything depends on
// the case and the encoding only.
#include <array>
#include <string_view>
#include <vector>

#include "generator/manoeuvre/case.hpp"
#include "generator/manoeuvre/encoding.hpp"
#include "generator/manoeuvre/problem.hpp"

namespace swerve {

// Where a label came from: the search, the baseline that it did not beat, or
// (a case started mid-manoeuvre) the manoeuvre it was on, carried on.
enum class LabelSource { search, full_brake, steer_only, brake_then_steer, continuation };
inline constexpr std::array<LabelSource, 3> baseline_sources{LabelSource::full_brake, LabelSource::steer_only,
                                                             LabelSource::brake_then_steer};
std::string_view to_string(LabelSource s);

// One family's members, row-major, every row repaired. `friction_steer_rad`
// is the road-wheel angle of a car cornering at the friction limit at the
// case's speed; `mu_g_mps2` the friction-limited deceleration.
std::vector<double> baseline_family(LabelSource family, const EncodingSettings& encoding, double friction_steer_rad,
                                    double mu_g_mps2, double speed_mps, PassSide side);

// Members every case's baselines evaluate, all families together.
std::size_t baseline_member_count();

struct Baseline {
  LabelSource source = LabelSource::full_brake;
  std::vector<double> genes;
  Evaluation search_evaluation;  // at the search step
  std::size_t family_size = 0;   // members evaluated to pick it
};

// The best member of each family, in baseline_sources' order, evaluated on `problem`.
std::vector<Baseline> best_baselines(const ManoeuvreProblem& problem, double friction_steer_rad, double mu_g_mps2,
                                     double speed_mps, PassSide side);

}  // namespace swerve
