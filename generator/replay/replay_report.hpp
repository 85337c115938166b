#pragma once
// The figures of a replay (issue 6's "what it must show"): success rates of
// the three drivers overall, by surface and by speed band; the controller's
// success among the scenarios each reference solves; the median ratio of the
// controller's peak lateral acceleration to the optimiser's; closed-loop speed.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generator/replay/replay.hpp"

namespace swerve {

struct SuccessCounts {
  std::string group;  // "all", a surface, or a speed band "60-90 km/h"
  std::size_t scenarios = 0, fuzzy = 0, optimiser = 0, brake = 0;
};

struct ReplayFigures {
  std::vector<SuccessCounts> overall, by_surface, by_speed;
  std::size_t optimiser_successes = 0, fuzzy_among_optimiser = 0;
  std::size_t brake_successes = 0, fuzzy_among_brake = 0;
  std::size_t both_success = 0;         // fuzzy and optimiser succeed: the peak a_y comparison's set
  double median_peak_ay_ratio = 0.0;    // median over that set of fuzzy / optimiser peak |a_y| (NaN if empty)
  double median_peak_ay_fuzzy_mps2 = 0.0, median_peak_ay_optimiser_mps2 = 0.0;  // over that set
  // The same ratio over the part of that set where brake-only fails: where
  // both must steer. Over the whole set, scenarios that both drivers solve by
  // braking (the fuzzy straight, the optimiser with a token steer) pull the
  // median towards 0 and say nothing about how hard the swerves are.
  std::size_t both_success_swerve = 0;
  double median_peak_ay_ratio_swerve = 0.0;  // NaN if empty
  // Timing (not reproducible).
  double fuzzy_cpu_s = 0.0;  // closed-loop runs, summed over scenarios
  double scenarios_per_cpu_s = 0.0;
  std::size_t optimiser_cached = 0;
  double wall_s = 0.0, cpu_s = 0.0;
  int threads = 0;
};

// Speed bands of the summary, [lo, hi) km/h.
inline constexpr double speed_band_edges_kmh[] = {0.0, 60.0, 90.0, 120.0, 1e9};

ReplayFigures replay_figures(const ReplayRun& run);
std::string replay_figures_text(const ReplayFigures& f, const std::string& output);
nlohmann::ordered_json replay_figures_json(const ReplayFigures& f, const std::string& output);

}  // namespace swerve
