#pragma once
// DAgger (Ross, Gordon and Bagnell, AISTATS 2011) with swerve's optimiser as
// the expert (`swerve fit DATA.h5 --dagger SCENARIOS.toml`). Iteration k:
//   1. fit the rulebase on the training set T_k (T_0: the dataset's optimal
//      trajectories, fuzzy/learn/training_set.hpp);
//   2. drive it in closed loop on every scenario, failures included, and
//      keep up to `states_per_scenario` of the states it visits, evenly in
//      time from the first control period until the car has stopped or the
//      horizon nears its end (case_from(): state, actuators, accrued metrics);
//   3. solve each again from there (a sweep of from-state cases at the label
//      budget, warm-started with the scenario's optimal manoeuvre carried on:
//      Continuation), and label the state with what the re-solved plan
//      achieves over its next push (fuzzy/learn/demand_label.hpp: the labels
//      structure's demand and brake) and, as its outputs for the other
//      structures, the plan's command `label_lookahead_s` into it: where the
//      expert wants the wheels to be shortly (the actuators follow a command
//      at their rate limit, so the command at t = 0 itself is often the end
//      of a range the wheel never reaches). A re-solve that finds no success
//      still labels: its plan is the one that fails least by the feasibility
//      ranking (back onto the road, less penetration), which is what a
//      controller in that state must learn;
//   4. T_{k+1} = T_k plus those labels (iteration k + 1, source resolved),
//      each weighing `label_weight` trajectory samples: a state stands for
//      its share of a run (about 1 s with 6 states), a trajectory sample for
//      0.05 s.
// After the last iteration's fit is scored, the iteration with the most
// closed-loop successes on the scenarios (the lower mean cost on a tie, then
// the earlier) is the result.
//
// Each iteration's labels are a sweep (generator/sweep/sweep.hpp) into
// DIR/iteration-K/labels.h5: parallel, deterministic whatever the thread
// count, committed in batches, and resumed after a kill. Everything before a
// sweep (fits, replays, the states) is recomputed, deterministically, on a
// resume; only the labels cost time.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "fuzzy/learn/closed_loop_tune.hpp"
#include "fuzzy/learn/fit.hpp"
#include "fuzzy/learn/training_set.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/sweep/sweep.hpp"

namespace swerve::fuzzy {

struct DaggerOptions {
  std::size_t iterations = 3;  // >= 1: rounds of labelling (K + 1 fits)
  std::size_t states_per_scenario = 6;
  double label_weight = 20.0;
  // What the dataset's trajectory samples weigh in the labels structure's
  // fit (their own weight times this). 0: the first rulebase is the prior
  // alone and every rule the labels set is set by a DAgger label (the
  // open-loop labels do not drive: docs/usage.md, "DAgger").
  double trajectory_weight = 1.0;
  double label_lookahead_s = 0.1;
  ClosedLoopSettings loop;
  // Each scenario's replay in each iteration draws its own sensing (domain
  // randomisation; off by default): the states it visits, and so its labels,
  // include those that sensing errors lead to; the kept iteration is the best
  // under them.
  SensingRandomisation randomise;
  FitOptions fit;
  SweepOptions sweep;  // threads, progress, stop; resume is always on
};

// InputError naming the command-line option of the first setting out of range.
void validate(const DaggerOptions& o);

// The search budget of the labels: the scenarios' settings with a smaller
// population (24), fewer generations (40, stall 15), no restart, one search
// without refinement and a shorter polish (40 evaluations), so that an
// iteration stays short: labels at the
// scenarios' full budget cost far more and drive no better
// (docs/studies/2026-12-22-dagger-labels.md). A state a re-solve finds no way on
// from gives no label; restarts there cost the most and buy the least.
SolveSettings label_solve_settings(SolveSettings s);

struct DaggerIteration {
  std::size_t iteration = 0;  // k: fitted on T_k
  std::size_t samples = 0;    // in T_k
  std::size_t rules_from_labels = 0, rules_from_prior = 0;
  ClosedLoopScore training;         // the rulebase on the scenarios
  std::size_t states = 0;           // visited states solved again (0 after the last fit)
  std::size_t labels = 0;           // labels appended to T_{k+1} (one per state)
  std::size_t label_successes = 0;  // of them, from a re-solve that succeeded
  double replay_wall_s = 0.0, label_wall_s = 0.0, fit_wall_s = 0.0;
  bool labels_resumed = false;  // the labels were already in DIR
};

struct DaggerResult {
  std::vector<DaggerIteration> iterations;
  std::size_t best = 0;          // index into iterations
  std::optional<FitResult> fit;  // the best iteration's (set on return)
  TrainingSet best_set;          // T_best: `swerve fit` on it gives the same rulebase
  TrainingSet set;               // every label of every iteration
  bool interrupted = false;      // a stop request ended it; what was committed stays in DIR
};

// `dataset`: the source of `base`; the scenarios found in it (same case
// parameters) are warm-started with their optimal manoeuvre. `on_iteration`
// is told each iteration as soon as it is scored (progress on a terminal).
// InputError for no scenarios, 0 iterations or a DIR of another run.
DaggerResult run_dagger(const TrainingSet& base, const std::filesystem::path& dataset, const Grid& scenarios,
                        const std::filesystem::path& dir, const DaggerOptions& options,
                        const std::function<void(const DaggerIteration&)>& on_iteration = {});

}  // namespace swerve::fuzzy
