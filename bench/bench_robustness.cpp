// The robustness matrix (issue 12, item 4): a rulebase replayed on a scenario
// file under each perturbation of a real car alone, and under all of them
// combined, beside the optimiser and brake-only on the same car. For each
// row: the controller's successes among the optimiser's, among brake-only's,
// and the median ratio of its peak |a_y| to the optimiser's over the swerves
// both solve. Perturbations of the car itself (actuators, another vehicle)
// change all three drivers: the optimiser plans through the same actuators.
// Sensing perturbations are the controller's alone.
//
//   bench_robustness RULES.fll SCENARIOS.toml [--threads N] [--cache DIR] [--json FILE]
//                    [--only NAME[,NAME...]] [--seed K]
//
// The optimiser's references are cached per car in DIR (default
// robustness.optimiser-cache), so a rerun costs only the closed-loop runs.
#include <fmt/core.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/io/fll.hpp"
#include "generator/io/vehicle_toml.hpp"
#include "generator/replay/replay.hpp"
#include "generator/replay/replay_report.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/util/error.hpp"

using namespace swerve;

namespace {

// One row of the matrix: what it changes, on the grid's settings (the car,
// for every driver) and on the controller's loop (its sensing).
struct Perturbation {
  std::string name, description;
  std::function<void(SolveSettings&, ClosedLoopSettings&)> apply;
};

void realistic_actuators(SolveSettings& s) {
  s.vehicle.actuators.delay_s += 0.1;
  s.vehicle.actuators.brake_time_constant_s = 0.15;
}
void noisy_sensing(ClosedLoopSettings& l) {
  l.sensor_noise = 1.0;
  l.sensing.obstacle_noise = 1.0;
  l.sensing.obstacle_latency_s = 0.05;
}

std::vector<Perturbation> perturbations(const std::string& vehicles_dir) {
  const auto vehicle = [vehicles_dir](const std::string& file) {
    return [path = vehicles_dir + "/" + file](SolveSettings& s, ClosedLoopSettings&) {
      apply_vehicle_file(path, s.vehicle);
    };
  };
  return {
      {"none", "the simulator's ideal car, exact sensing", [](SolveSettings&, ClosedLoopSettings&) {}},
      {"actuators", "100 ms dead time and a 150 ms brake build-up (all drivers)",
       [](SolveSettings& s, ClosedLoopSettings&) { realistic_actuators(s); }},
      {"sensing",
       "sensor noise K = 1 on the ego state, its motion sensors and the obstacle track, 50 ms obstacle latency",
       [](SolveSettings&, ClosedLoopSettings& l) { noisy_sensing(l); }},
      {"mu-20", "the controller's friction estimate starting 20% low",
       [](SolveSettings&, ClosedLoopSettings& l) { l.sensing.friction_bias = -0.2; }},
      {"mu+20", "the controller's friction estimate starting 20% high",
       [](SolveSettings&, ClosedLoopSettings& l) { l.sensing.friction_bias = 0.2; }},
      {"lead-decel", "the lead's deceleration estimated from the sensed speeds",
       [](SolveSettings&, ClosedLoopSettings& l) { l.sensing.estimate_lead_decel = true; }},
      {"compact-car", "examples/vehicles/compact_car.toml, the controller assuming nominal tyres",
       [vehicle](SolveSettings& s, ClosedLoopSettings& l) {
         vehicle("compact_car.toml")(s, l);
         l.sensing.nominal_tyres = true;
       }},
      {"van", "examples/vehicles/van.toml, the controller assuming nominal tyres",
       [vehicle](SolveSettings& s, ClosedLoopSettings& l) {
         vehicle("van.toml")(s, l);
         l.sensing.nominal_tyres = true;
       }},
      {"combined", "actuators, sensing, mu 20% low and the lead's deceleration estimated, together",
       [](SolveSettings& s, ClosedLoopSettings& l) {
         realistic_actuators(s);
         noisy_sensing(l);
         l.sensing.friction_bias = -0.2;
         l.sensing.estimate_lead_decel = true;
         l.sensing.nominal_tyres = true;
       }},
  };
}

std::string ratio(std::size_t a, std::size_t b) {
  return b ? fmt::format("{}/{} ({:.1f}%)", a, b, 100.0 * static_cast<double>(a) / static_cast<double>(b))
           : fmt::format("{}/0", a);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string rules, scenarios, cache = "robustness.optimiser-cache", json_out;
    std::string vehicles = std::string(SWERVE_SOURCE_DIR) + "/examples/vehicles";
    int threads = 0;
    std::uint64_t seed = 1;
    std::vector<std::string> only;
    CLI::App app{"bench_robustness: a rulebase's successes under each perturbation of a real car, and all combined"};
    app.add_option("rules", rules, "the rulebase (.fll)")->required();
    app.add_option("scenarios", scenarios, "the scenario grid (.toml)")->required();
    app.add_option("--threads", threads, "worker threads (0: every core)")->capture_default_str();
    app.add_option("--cache", cache, "folder of the optimiser's references per car")->capture_default_str();
    app.add_option("--json", json_out, "also write the rows as JSON to this file");
    app.add_option("--only", only, "only these perturbations (comma-separated names)")->delimiter(',');
    app.add_option("--seed", seed, "seed of the sensing noise")->capture_default_str();
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return app.exit(e);
    }
    const fuzzy::Engine engine = fuzzy::read_fll_file(rules);
    const fuzzy::FeatureBinding binding = fuzzy::bind_features(engine, rules);
    const Grid base = read_grid_file(scenarios);

    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    fmt::print("rulebase {}, scenarios {} ({} cases), seed {}\n\n", rules, scenarios, base.cases.size(), seed);
    fmt::print(
        "| perturbation | controller among optimiser's successes | among brake-only's | swerve a_y ratio "
        "(median) | what it is |\n|---|---|---|---|---|\n");
    for (const Perturbation& p : perturbations(vehicles)) {
      if (!only.empty() && std::find(only.begin(), only.end(), p.name) == only.end()) continue;
      Grid grid = base;
      ReplayOptions ro;
      ro.threads = threads;
      ro.loop.seed = seed;
      ro.loop.sensing = grid.sensing;  // the grid's [sensing], then the row's perturbation
      p.apply(grid.settings, ro.loop);
      validate(ro.loop, grid.settings.step_s);
      ro.cache_dir = cache;
      const ReplayRun run = run_replay(grid, fuzzy::fuzzy_controller_factory(engine, binding), ro);
      const ReplayFigures f = replay_figures(run);
      fmt::print("| {} | {} | {} | {:.3f} | {} |\n", p.name, ratio(f.fuzzy_among_optimiser, f.optimiser_successes),
                 ratio(f.fuzzy_among_brake, f.brake_successes), f.median_peak_ay_ratio_swerve, p.description);
      std::fflush(stdout);
      rows.push_back({{"perturbation", p.name},
                      {"description", p.description},
                      {"optimiser_successes", f.optimiser_successes},
                      {"controller_among_optimiser", f.fuzzy_among_optimiser},
                      {"brake_successes", f.brake_successes},
                      {"controller_among_brake", f.fuzzy_among_brake},
                      {"swerves_both_solve", f.both_success_swerve},
                      {"median_peak_ay_ratio_swerve", std::isfinite(f.median_peak_ay_ratio_swerve)
                                                          ? nlohmann::ordered_json(f.median_peak_ay_ratio_swerve)
                                                          : nlohmann::ordered_json(nullptr)}});
    }
    if (!json_out.empty()) {
      nlohmann::ordered_json j{{"rules", rules}, {"scenarios", scenarios}, {"seed", seed}, {"rows", rows}};
      const std::string tmp = json_out + ".tmp";
      std::ofstream(tmp) << j.dump(2) << "\n";
      std::filesystem::rename(tmp, json_out);
      fmt::print("\nwrote {}\n", json_out);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_robustness: error: {}\n", e.what());
    return 2;
  }
  return 0;
}
