#pragma once
// Closed-loop tuning of a fitted rulebase, as MATLAB's tunefis with a custom
// cost: the project's DE moves the term centres (fuzzy/learn/term_layout.hpp)
// to make the controller DRIVE better on training scenarios, not to fit the
// optimiser's samples better. Each member's rulebase drives every scenario
// (replay's run_closed_loop: same model, actuators, control rate, assess()),
// and its cost is the mean over the scenarios of the optimiser's own
// feasibility ranking turned into one number, plus how far sideways the car
// still had to go where it reached the obstacle:
//   success: the objective f (the gentle-manoeuvre terms, < failure_floor)
//   failure: failure_floor + (v / (1 + v) + lateral_shortfall_fraction) / 2,
//            v the violation
// so a success always costs less than any failure, a failure less the closer
// it comes (bounded, so one hopeless scenario cannot outweigh the others),
// and among successes the gentler one wins. The shortfall term is what
// teaches the swerve: by the violation alone (the clearance shortfall, i.e.
// the penetration depth) braking straight into the obstacle and stopping a
// little way into it outranks a swerve that misses by half a car width, so a
// tuning started from a braking controller has no slope towards steering.
//
// With `consequents`, the genes also choose every rule's conclusions.
// The starting genes are a seeded member and DE's replacement is greedy: the
// tuned rulebase never costs more on the tuning scenarios than the start.
// Members are evaluated in parallel (TBB), each scenario serially within a
// member, so the result does not depend on the thread count.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzzy/engine/engine.hpp"
#include "fuzzy/learn/term_layout.hpp"
#include "generator/replay/closed_loop.hpp"
#include "generator/sweep/grid.hpp"

namespace swerve::fuzzy {

// Above any successful run's objective (f_time, f_lat, f_pos are each well below 1 for a success).
inline constexpr double failure_floor = 1.0;

// The sideways shift still missing where the car came within the clearance
// margin of the obstacle (before it was past), as a fraction of the shift
// needed at the start: 1 for braking straight into it, 0 for a car that never
// came near it or was clear sideways by then. From the controller's log of
// features (clearance_needed_m, gap_m, phase); 0 for a log without them.
double lateral_shortfall_fraction(const ControlLog& log);

// One scenario's cost (see above): the objective on success.
double scenario_cost(const Assessment& a, double shortfall_fraction);
// The cost of a closed-loop run: scenario_cost with the shortfall from its control log.
double run_cost(const DriverRun& run);

struct ClosedLoopScore {
  double cost = 0.0;  // mean over the scenarios
  std::size_t scenarios = 0, successes = 0;
};

// The rulebase driving every case of `grid` at the grid's settings.
ClosedLoopScore closed_loop_score(const Engine& engine, const Grid& grid, const ClosedLoopSettings& loop);

struct ClosedLoopTuneOptions {
  std::size_t generations = 20;
  std::size_t population = 20;
  std::uint64_t seed = 1;
  bool consequents = false;  // also tune every rule's conclusions (TermLayout::consequent_rules)
  ClosedLoopSettings loop;
};

struct ClosedLoopTuneResult {
  Engine engine;
  std::vector<double> genes;
  ClosedLoopScore start, tuned;
  std::size_t generations = 0, evaluations = 0;
  double cpu_s = 0.0, wall_s = 0.0;  // process CPU (all threads) and wall time of the tuning
};

// InputError for an empty grid or invalid settings.
ClosedLoopTuneResult tune_closed_loop(const TermLayout& layout, const Engine& rules,
                                      std::span<const double> start_genes, const Grid& scenarios,
                                      const ClosedLoopTuneOptions& options);

}  // namespace swerve::fuzzy
