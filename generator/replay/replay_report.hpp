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
  std::size_t both_success = 0;  // fuzzy and optimiser succeed: the peak a_y comparison's set
  double median_peak_ay_fuzzy_mps2 = 0.0, median_peak_ay_optimiser_mps2 = 0.0;  // over that set (NaN if empty)
  // That set split by brake-only. Where brake-only fails both must steer, and
  // the median ratio of fuzzy to optimiser peak |a_y| (over the scenarios
  // where the optimiser's is > 0) says how hard the controller's swerves are. Where it succeeds the optimiser's label
  // is full braking (a_y 0), so a ratio is meaningless and the controller's own peak |a_y| is reported instead.
  std::size_t both_success_swerve = 0;
  double median_peak_ay_ratio_swerve = 0.0;  // NaN if empty
  std::size_t both_success_brake = 0;
  double median_peak_ay_fuzzy_brake_mps2 = 0.0;  // NaN if empty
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
