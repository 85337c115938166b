#pragma once
// Solving one case: search at the coarse step on the SIMD path, then re-run
// the best member at the reference step; the reported outcome is that run's.
#include <cstdint>
#include <optional>

#include "generator/manoeuvre/baselines.hpp"
#include "generator/manoeuvre/case.hpp"
#include "generator/manoeuvre/encoding.hpp"
#include "generator/manoeuvre/objective.hpp"
#include "generator/manoeuvre/polish.hpp"
#include "generator/optim/cmaes.hpp"
#include "generator/optim/de.hpp"
#include "generator/sim/simulate.hpp"

namespace swerve {

// The optimiser budget and operators swerve uses by default, from the
// convergence study (docs/studies/2026-12-22-optimiser-figures.md): the thesis's operators, but per-gene
// mutation 0.02 instead of 0.1 (at 0.1 most trials of an 11-gene member have
// a gene redrawn at random, which stops the search from refining), F
// dithered in [0.5, 0.9]. Budget: 240 generations and a stall rule of 60, with
// restarts (SolveSettings::restarts) for a search that holds no feasible
// member. Against 120 and 30 it solves more band cases at a lower objective
// and brings the swerves nearer a 10x reference, for more CPU
// (docs/studies/2026-12-18-float-lanes.md); longer single searches without
// restarts solve fewer (docs/studies/2026-12-22-optimiser-figures.md).
inline DeSettings default_de_settings() {
  DeSettings d;
  d.population = 40;
  d.generations = 240;
  d.mutation_rate = 0.02;
  d.dither = true;
  d.stall_generations = 60;
  // A search that only creeps along a plateau of misses stalls: fewer
  // evaluations, and the same results on the band study
  // (docs/studies/2026-12-18-restarts.md).
  d.stall_violation_fraction = 0.01;
  return d;
}

struct SolveSettings {
  Model model = Model::single_track;
  VehicleConfig vehicle;
  ObjectiveSettings objective;
  std::optional<double> horizon_s;  // default: estimate_horizon_s
  // The steer and brake encoding (encoding.hpp), with its defaults.
  int steer_points = default_steer_points;
  SteerShape steer_shape = SteerShape::clamped_spline;
  SteerBalance steer_balance = default_steer_balance;
  double brake_release_s = default_brake_release_s;
  // The steer genes span +-min(steer_max, factor x L mu g / v^2 + alpha_90):
  // the road-wheel angle of a neutral-steer car cornering at the friction
  // limit, times the factor, plus the slip angle at which the tyre gives 90%
  // of its peak force. At 90 km/h on dry that is +-7.9 degrees where the
  // actuator allows 15: steer beyond it only spins the car, and sampling it
  // wastes most of the search. 0: the actuator's full range (the thesis's).
  double steer_amplitude_factor = 1.5;
  DeSettings de = default_de_settings();
  // Start the search from manoeuvre_seeds() (seeds.hpp) as well as the
  // baselines (baselines.hpp, always) and random members.
  bool warm_start = true;
  // Searches run again from a fresh population (another seed derived from the
  // case's) while none has found a feasible member, at most this many times.
  // With the default budget 4 restarts solve more band cases than 2
  // (docs/studies/2026-12-22-optimiser-figures.md, "Optimiser figures"); they
  // cost only where a search fails, which most do not.
  int restarts = 4;
  // Independent searches of a case (each a DE from its own seed, refined as
  // below); the further ones run only once a search (the first or a restart)
  // has found a feasible member.
  int searches = 1;
  // The search integrates at search_step_s, unset: the model's
  // default_search_step_s(); the best members are then re-simulated at step_s
  // and judged on that run. Read it through resolved_search_step_s().
  std::optional<double> search_step_s;
  double step_s = default_step_s;
  double output_interval_s = 0.01;
  // The search (and the polish) judge success by these margins more strictly
  // than the reference run, so that a member feasible at search_step_s stays
  // feasible at step_s however long the search polishes it
  // (docs/studies/2026-12-22-optimiser-figures.md, "Optimal labels").
  SearchMargins search_margins{0.02, 0.02, 0.1};
  // How many of the search's best members are re-run at step_s to pick the
  // result; the baselines (baselines.hpp) are re-run with them.
  std::size_t reference_candidates = 8;
  // A CMA-ES refinement of a feasible search result (cmaes.hpp), before the re-ranking.
  CmaesSettings refine;
  // The local polish of the result (polish.hpp), kept only if the reference step says it is better.
  PolishSettings polish;
  std::uint64_t seed = 1;  // the base seed; each case derives its own from it
  bool parallel = true;    // evaluate a generation's members on all cores
};

void validate(const SolveSettings& s);

// The search's step where none is set: 8 ms for the single-track model (in
// float lanes its end point stays within the search's 0.02 m margins of the
// reference on every surface, and the band study's labels are as good as at
// 4 ms for much less CPU: docs/studies/2026-12-21-search-step.md), 4 ms for
// the double-track model (at 8 ms it strays beyond those margins) and the
// point model.
double default_search_step_s(Model m);
// s.search_step_s, or the model's default.
double resolved_search_step_s(const SolveSettings& s);

// The encoding a case's search uses.
EncodingSettings encoding_for(const CaseSpec& c, const SolveSettings& s, double horizon_s);

// A case with what every consumer derives from it and the settings, computed
// once by resolve_case and read by the solver, the replay, the optimiser
// cache, the sweep's estimate and DAgger alike.
struct ResolvedCase {
  CaseSpec spec;
  double horizon_s = 0.0;     // the settings' horizon, or estimate_horizon_s()
  std::uint64_t seed = 0;     // case_seed(settings' base seed, spec)
  Limits limits;              // case_limits() at the objective's clearance margin
  EncodingSettings encoding;  // encoding_for() at that horizon; its collision_time_s is the case's
};
// Validates the case and the settings (InputError).
ResolvedCase resolve_case(const CaseSpec& c, const SolveSettings& s);
// resolve_case's horizon alone, for a consumer that needs nothing else.
double case_horizon_s(const CaseSpec& c, const SolveSettings& s);

// A candidate re-run at the reference step.
struct ReferenceJudgement {
  LabelSource source = LabelSource::search;
  std::vector<double> genes;
  Evaluation search_evaluation;  // at the search step, with the search's margins
  Assessment assessment;         // at the reference step
};

struct SolveResult {
  CaseSpec spec;
  double horizon_s = 0.0;
  double collision_time_s = 0.0;
  std::uint64_t seed = 0;
  Limits limits;
  // The record of every search: the first, its restarts, its CMA-ES
  // refinement (if it ran; its history's entries of `refinement_search`) and
  // the further searches (each with its own refinement). `history` and
  // `evaluations` cover them all; `best`, `best_x`, `population` and `stop`
  // are the first search's (or the restart that replaced it).
  DeResult search;
  std::optional<std::size_t> refinement_search;
  std::vector<double> best_genes;  // the result's genes (re-ranked at the reference step)
  // 0, or for a continuation's label, where its genes' clock is ahead of the case's.
  double genes_offset_s = 0.0;
  // The origin of the result: the search, or a baseline the search did not beat.
  LabelSource label_source = LabelSource::search;
  bool polished = false;  // the polish improved the result at the reference step
  std::size_t baseline_evaluations = 0, polish_evaluations = 0;
  // Every candidate re-run at the reference step: the baselines (in
  // baseline_sources' order) first, then each search's best members.
  std::vector<ReferenceJudgement> judged;
  Manoeuvre manoeuvre;
  Trajectory trajectory;  // the best member at the reference step
  RunMetrics metrics;
  Assessment assessment;
  // Kept apart: everything else is deterministic, these are not.
  double wall_time_s = 0.0;
  double search_time_s = 0.0;
};

// What a case started mid-manoeuvre was doing (case_from()): the manoeuvre,
// already shifted onto the case's clock, and its genes as they were (in the
// encoding of the case it came from, `offset_s` before this one began).
struct Continuation {
  Manoeuvre manoeuvre;
  std::vector<double> genes;
  double offset_s = 0.0;
};

// With a continuation, it is judged at the reference step beside the
// baselines: the result is never worse than carrying on as planned.
SolveResult solve(const CaseSpec& c, const SolveSettings& s, const Continuation* continuation = nullptr);
// The same for a case already resolved with these settings.
SolveResult solve(const ResolvedCase& rc, const SolveSettings& s, const Continuation* continuation = nullptr);

// Simulates a decoded manoeuvre at the reference step and measures it.
struct ReferenceRun {
  Trajectory trajectory;
  RunMetrics metrics;
};
ReferenceRun run_reference(const CaseSpec& c, const SolveSettings& s, const Manoeuvre& m, double horizon_s);

// Any driver at the reference step, measured the same way: `command(t)` is its
// wish for time t; `each_step`, when given, sees the simulator at the start of
// every step, and the metrics of the steps before it (a closed-loop driver
// senses there; case_from() starts a case there).
using StepObserver = std::function<void(const Simulator&, const RunMetrics& so_far)>;
ReferenceRun run_driver(const CaseSpec& c, const SolveSettings& s, double horizon_s,
                        const std::function<Input(double)>& command, const StepObserver& each_step = {});

}  // namespace swerve
