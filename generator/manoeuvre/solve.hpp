#pragma once
// Solving one case: search at the coarse step on the SIMD path, then re-run
// the best member at the reference step; the reported outcome is that run's.
#include <cstdint>
#include <optional>

#include "generator/manoeuvre/case.hpp"
#include "generator/manoeuvre/encoding.hpp"
#include "generator/manoeuvre/objective.hpp"
#include "generator/optim/de.hpp"
#include "generator/sim/simulate.hpp"

namespace swerve {

struct SolveSettings {
  Model model = Model::single_track;
  VehicleConfig vehicle;
  ObjectiveSettings objective;
  std::optional<double> horizon_s;  // default: estimate_horizon_s
  int steer_points = 5;
  SteerShape steer_shape = SteerShape::clamped_spline;
  double brake_release_s = 0.2;
  DeSettings de;
  // The search integrates at search_step_s (4 ms: under 7 mm from the
  // reference on every surface, README's convergence study); the best member
  // is then re-simulated at step_s and judged on that run.
  double search_step_s = 0.004;
  double step_s = default_step_s;
  double output_interval_s = 0.01;
  std::uint64_t seed = 1;  // the base seed; each case derives its own from it
  bool parallel = true;    // evaluate a generation's members on all cores
};

void validate(const SolveSettings& s);

// The encoding a case's search uses.
EncodingSettings encoding_for(const CaseSpec& c, const SolveSettings& s, double horizon_s);

struct SolveResult {
  CaseSpec spec;
  double horizon_s = 0.0;
  double collision_time_s = 0.0;
  std::uint64_t seed = 0;
  Limits limits;
  DeResult search;
  Manoeuvre manoeuvre;
  Trajectory trajectory;  // the best member at the reference step
  RunMetrics metrics;
  Assessment assessment;
  // Kept apart: everything else is deterministic, these are not.
  double wall_time_s = 0.0;
  double search_time_s = 0.0;
};

SolveResult solve(const CaseSpec& c, const SolveSettings& s);

// Simulates a decoded manoeuvre at the reference step and measures it.
struct ReferenceRun {
  Trajectory trajectory;
  RunMetrics metrics;
};
ReferenceRun run_reference(const CaseSpec& c, const SolveSettings& s, const Manoeuvre& m, double horizon_s);

}  // namespace swerve
