#include "generator/replay/replay_report.hpp"
#include "generator/util/statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace swerve {

namespace {

bool ok(const DriverRun& d) { return d.assessment.outcome == Outcome::success; }

void count(SuccessCounts& c, const ScenarioResult& r) {
  ++c.scenarios;
  c.fuzzy += ok(r.controller);
  c.optimiser += ok(r.optimiser.run);
  c.brake += ok(r.brake);
}

// Peak |a_y| of the controller over the optimiser's, where both swerve.
double peak_ay_ratio(const ScenarioResult& r) {
  return r.controller.metrics.peak_ay_mps2 / r.optimiser.run.metrics.peak_ay_mps2;
}

std::string band_name(std::size_t b) {
  const double lo = speed_band_edges_kmh[b], hi = speed_band_edges_kmh[b + 1];
  if (lo <= 0.0) return fmt::format("< {:g} km/h", hi);
  if (hi >= 1e9) return fmt::format(">= {:g} km/h", lo);
  return fmt::format("{:g}-{:g} km/h", lo, hi);
}

std::string pct(std::size_t k, std::size_t n) {
  return n == 0 ? std::string("-") : fmt::format("{:.1f}%", 100.0 * static_cast<double>(k) / static_cast<double>(n));
}

nlohmann::ordered_json rate(std::size_t k, std::size_t n) {
  if (n == 0) return nullptr;
  return static_cast<double>(k) / static_cast<double>(n);
}

nlohmann::ordered_json number(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nullptr; }

}  // namespace

ReplayFigures replay_figures(const ReplayRun& run) {
  ReplayFigures f;
  f.overall.push_back({"all"});
  constexpr std::size_t bands = std::size(speed_band_edges_kmh) - 1;
  for (Surface s : {Surface::dry, Surface::wet, Surface::snow, Surface::ice}) {
    SuccessCounts c{std::string(to_string(s))};
    for (const ScenarioResult& r : run.scenarios)
      if (r.spec.surface == s) count(c, r);
    if (c.scenarios) f.by_surface.push_back(c);
  }
  for (std::size_t b = 0; b < bands; ++b) {
    SuccessCounts c{band_name(b)};
    for (const ScenarioResult& r : run.scenarios) {
      const double v = r.spec.speed_mps * 3.6;
      if (v >= speed_band_edges_kmh[b] && v < speed_band_edges_kmh[b + 1]) count(c, r);
    }
    if (c.scenarios) f.by_speed.push_back(c);
  }
  std::vector<double> ratio_swerve, ay_f, ay_o, ay_f_brake;
  for (const ScenarioResult& r : run.scenarios) {
    count(f.overall[0], r);
    const bool fz = ok(r.controller), op = ok(r.optimiser.run), br = ok(r.brake);
    f.optimiser_successes += op;
    f.fuzzy_among_optimiser += op && fz;
    f.brake_successes += br;
    f.fuzzy_among_brake += br && fz;
    if (fz && op) {
      ++f.both_success;
      ay_f.push_back(r.controller.metrics.peak_ay_mps2);
      ay_o.push_back(r.optimiser.run.metrics.peak_ay_mps2);
      if (br)
        ay_f_brake.push_back(r.controller.metrics.peak_ay_mps2);
      else if (r.optimiser.run.metrics.peak_ay_mps2 > 0.0)
        ratio_swerve.push_back(peak_ay_ratio(r));
    }
    f.fuzzy_cpu_s += r.timing.fuzzy_cpu_s;
    f.optimiser_cached += r.timing.optimiser_cached;
  }
  f.both_success_swerve = ratio_swerve.size();
  f.median_peak_ay_ratio_swerve = median(ratio_swerve);
  f.both_success_brake = ay_f_brake.size();
  f.median_peak_ay_fuzzy_brake_mps2 = median(ay_f_brake);
  f.median_peak_ay_fuzzy_mps2 = median(ay_f);
  f.median_peak_ay_optimiser_mps2 = median(ay_o);
  f.scenarios_per_cpu_s = f.fuzzy_cpu_s > 0.0 ? static_cast<double>(run.scenarios.size()) / f.fuzzy_cpu_s : 0.0;
  f.wall_s = run.wall_s;
  f.cpu_s = run.cpu_s;
  f.threads = run.threads;
  return f;
}

std::string replay_figures_text(const ReplayFigures& f, const std::string& output) {
  std::string s;
  auto table = [&](const char* title, const std::vector<SuccessCounts>& rows) {
    s += fmt::format("{:<16} {:>9} {:>8} {:>10} {:>11}\n", title, "scenarios", "fuzzy", "optimiser", "brake-only");
    for (const SuccessCounts& c : rows)
      s += fmt::format("{:<16} {:>9} {:>8} {:>10} {:>11}\n", c.group, c.scenarios, pct(c.fuzzy, c.scenarios),
                       pct(c.optimiser, c.scenarios), pct(c.brake, c.scenarios));
  };
  s += "success rate\n";
  table("", f.overall);
  table("by surface", f.by_surface);
  table("by speed", f.by_speed);
  s += fmt::format(
      "fuzzy succeeds in {} of the {} scenarios the optimiser solves ({}), in {} of the {} brake-only "
      "solves ({})\n",
      f.fuzzy_among_optimiser, f.optimiser_successes, pct(f.fuzzy_among_optimiser, f.optimiser_successes),
      f.fuzzy_among_brake, f.brake_successes, pct(f.fuzzy_among_brake, f.brake_successes));
  if (f.both_success)
    s += fmt::format(
        "peak lateral acceleration where both succeed ({} scenarios): medians fuzzy {:.2f}, optimiser "
        "{:.2f} m/s^2; where brake-only fails ({}): median ratio fuzzy/optimiser {:.3f}; where it "
        "succeeds ({}, the optimiser brakes): fuzzy median {:.2f} m/s^2\n",
        f.both_success, f.median_peak_ay_fuzzy_mps2, f.median_peak_ay_optimiser_mps2, f.both_success_swerve,
        f.median_peak_ay_ratio_swerve, f.both_success_brake, f.median_peak_ay_fuzzy_brake_mps2);
  else
    s += "peak lateral acceleration: no scenario where both fuzzy and optimiser succeed\n";
  s += fmt::format(
      "closed loop: {:.1f} scenarios per CPU second ({:.3f} s CPU for {}); optimiser: {} of {} from the "
      "cache\n",
      f.scenarios_per_cpu_s, f.fuzzy_cpu_s, f.overall[0].scenarios, f.optimiser_cached, f.overall[0].scenarios);
  s += fmt::format("{} threads, {:.1f} s wall, {:.1f} s CPU; wrote {}\n", f.threads, f.wall_s, f.cpu_s, output);
  return s;
}

nlohmann::ordered_json replay_figures_json(const ReplayFigures& f, const std::string& output) {
  auto rows = [](const std::vector<SuccessCounts>& v) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const SuccessCounts& c : v)
      a.push_back({{"group", c.group},
                   {"scenarios", c.scenarios},
                   {"fuzzy_successes", c.fuzzy},
                   {"optimiser_successes", c.optimiser},
                   {"brake_successes", c.brake},
                   {"fuzzy_success_rate", rate(c.fuzzy, c.scenarios)},
                   {"optimiser_success_rate", rate(c.optimiser, c.scenarios)},
                   {"brake_success_rate", rate(c.brake, c.scenarios)}});
    return a;
  };
  nlohmann::ordered_json j;
  j["output"] = output;
  j["scenarios"] = f.overall[0].scenarios;
  j["overall"] = rows(f.overall)[0];
  j["by_surface"] = rows(f.by_surface);
  j["by_speed"] = rows(f.by_speed);
  j["fuzzy_among_optimiser_successes"] = {{"optimiser_successes", f.optimiser_successes},
                                          {"fuzzy_successes", f.fuzzy_among_optimiser},
                                          {"rate", rate(f.fuzzy_among_optimiser, f.optimiser_successes)}};
  j["fuzzy_among_brake_successes"] = {{"brake_successes", f.brake_successes},
                                      {"fuzzy_successes", f.fuzzy_among_brake},
                                      {"rate", rate(f.fuzzy_among_brake, f.brake_successes)}};
  j["peak_ay"] = {{"scenarios_both_succeed", f.both_success},
                  {"median_fuzzy_mps2", number(f.median_peak_ay_fuzzy_mps2)},
                  {"median_optimiser_mps2", number(f.median_peak_ay_optimiser_mps2)},
                  {"scenarios_both_succeed_brake_fails", f.both_success_swerve},
                  {"median_ratio_where_brake_fails", number(f.median_peak_ay_ratio_swerve)},
                  {"scenarios_both_succeed_brake_succeeds", f.both_success_brake},
                  {"median_fuzzy_mps2_where_brake_succeeds", number(f.median_peak_ay_fuzzy_brake_mps2)}};
  j["timing"] = {{"closed_loop_cpu_s", f.fuzzy_cpu_s},
                 {"closed_loop_scenarios_per_cpu_s", f.scenarios_per_cpu_s},
                 {"optimiser_from_cache", f.optimiser_cached},
                 {"threads", f.threads},
                 {"wall_s", f.wall_s},
                 {"cpu_s", f.cpu_s}};
  return j;
}

}  // namespace swerve
