#include "fuzzy/learn/dagger.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/learn/demand_label.hpp"
#include "generator/io/dataset.hpp"
#include "generator/io/h5.hpp"
#include "generator/io/start_case_toml.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/util/error.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve::fuzzy {

void validate(const DaggerOptions& o) {
  if (o.iterations < 1) throw InputError(fmt::format("--iterations: must be at least 1 (got {})", o.iterations));
  if (o.states_per_scenario < 1)
    throw InputError(fmt::format("--dagger-states: must be at least 1 (got {})", o.states_per_scenario));
  if (!(o.label_weight > 0.0))
    throw InputError(fmt::format("--dagger-label-weight: must be > 0 (got {})", o.label_weight));
  if (!(o.label_lookahead_s >= 0.0 && o.label_lookahead_s <= 1.0))
    throw InputError(
        fmt::format("--dagger-label-lookahead-s: must be between 0 and 1 s (got {})", o.label_lookahead_s));
  if (!(o.trajectory_weight >= 0.0))
    throw InputError(fmt::format("--dagger-trajectory-weight: must be >= 0 (got {})", o.trajectory_weight));
  validate(o.randomise);
}

SolveSettings label_solve_settings(SolveSettings s) {
  s.de.population = 24;
  s.de.generations = 40;
  s.de.stall_generations = 15;
  s.restarts = 0;
  s.searches = 1;
  s.refine.generations = 0;
  s.polish.max_evaluations = 40;
  return s;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A case's parameters as one string: the scenarios and the dataset's cases
// come from the same grid arithmetic, so equal cases have equal numbers.
std::string case_key(const CaseSpec& c) {
  const Obstacle& o = c.obstacle;
  return fmt::format("{:.17g} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}", c.speed_mps,
                     static_cast<int>(c.surface), o.gap_m, o.length_m, o.width_m, o.lateral_offset_m, o.speed_mps,
                     o.decel_mps2);
}

struct Optimal {
  std::vector<double> genes;
  double horizon_s = 0.0;
};

// The dataset's successful results by case: what a state of that scenario
// is warm-started with.
std::map<std::string, Optimal> read_optimal(const std::filesystem::path& file) {
  const h5::File f = h5::File::open_read(file);
  read_dataset_root(f);
  const h5::Table t = h5::read_table(f.root(), "summary");
  std::map<std::string, Optimal> out;
  const auto& success = summary_column<std::uint8_t>(t, "success", file);
  const auto& from_state = summary_column<std::uint8_t>(t, "from_state", file);
  const auto& index = summary_column<std::uint64_t>(t, "case_index", file);
  const auto& horizon = summary_column<double>(t, "horizon_s", file);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (!success[r] || from_state[r]) continue;
    const std::string g = "cases/" + case_group_name(index[r]);
    out[case_key(summary_case(t, r, file))] = {h5::read_column<double>(f.root(), g + "/genes"), horizon[r]};
  }
  return out;
}

// A state the rulebase visited, as a case to solve again.
struct Visit {
  std::size_t scenario = 0;
  double t_s = 0.0;
  CaseSpec state;
};

struct Replay {
  Assessment assessment;
  double cost = 0.0;
  std::vector<Visit> visits;
};

// Drives `engine` on every scenario (in parallel, one controller each) and,
// with `states` > 0, keeps that many of the states each run visits.
std::vector<Replay> replay(const Engine& engine, const Grid& scenarios, const ClosedLoopSettings& loop,
                           const SensingRandomisation& randomise, std::size_t iteration, std::size_t states) {
  SolveSettings settings = scenarios.settings;
  settings.parallel = false;
  const FeatureBinding binding = bind_features(engine, engine.name());
  std::vector<Replay> out(scenarios.cases.size());
  constexpr double candidate_interval_s = 0.05;
  tbb::parallel_for(std::size_t{0}, scenarios.cases.size(), [&](std::size_t i) {
    const CaseSpec& c = scenarios.cases[i];
    const double horizon_s = case_horizon_s(c, settings);
    const auto every = static_cast<std::size_t>(std::llround(candidate_interval_s / settings.step_s));
    // The last second of a horizon leaves a re-solve nothing to do.
    const double last_s = horizon_s - 1.0;
    std::vector<Visit> candidates;
    FuzzyController controller(engine, binding);
    const ClosedLoopSettings drawn = randomised(loop, randomise, case_seed(mix64(loop.seed + iteration), c));
    const DriverRun run =
        run_closed_loop(c, settings, horizon_s, controller, drawn, [&](const Simulator& sim, const RunMetrics& so_far) {
          if (states == 0 || sim.steps() == 0 || sim.steps() % every != 0 || sim.stopped() || sim.time_s() > last_s)
            return;
          if (sim.state().vx_mps < 1.0) return;
          CaseSpec from = case_from(c, sim, so_far);
          try {  // a car that has spun round is past helping, and no case starts from there
            validate(from);
          } catch (const InputError&) {
            return;
          }
          candidates.push_back({i, sim.time_s(), std::move(from)});
        });
    Replay& r = out[i];
    r.assessment = run.assessment;
    r.cost = run_cost(run);
    const std::size_t m = candidates.size(), n = std::min(states, m);
    for (std::size_t j = 0; j < n; ++j)  // evenly over the run, the first period included
      r.visits.push_back(std::move(candidates[(j * m) / n]));
  });
  return out;
}

// The label sweep's grid: the visited states, warm-started where the dataset
// has the scenario's optimal manoeuvre. Its text (what a resume compares) is
// a digest of the states and the settings.
Grid label_grid(const std::vector<Visit>& visits, const Grid& scenarios, const std::map<std::string, Optimal>& optimal,
                std::size_t iteration) {
  Grid g;
  g.name = fmt::format("dagger-{}", iteration);
  g.description = fmt::format("states the rulebase of DAgger iteration {} visited on {}", iteration, scenarios.name);
  g.settings = label_solve_settings(scenarios.settings);
  std::string states;
  for (const Visit& v : visits) {
    g.cases.push_back(v.state);
    states += fmt::format("scenario {} t {:.17g}\n{}", v.scenario, v.t_s, start_case_toml(v.state));
    Continuation planned;
    planned.offset_s = v.t_s;
    const CaseSpec& from = scenarios.cases[v.scenario];
    if (auto it = optimal.find(case_key(from)); it != optimal.end()) {
      const EncodingSettings e = encoding_for(from, scenarios.settings, it->second.horizon_s);
      if (it->second.genes.size() == gene_count(e)) {
        planned.genes = it->second.genes;
        planned.manoeuvre = decode(planned.genes, e).shifted(v.t_s);
      }
    }
    g.continuations.push_back(std::move(planned));
  }
  g.file = fmt::format("DAgger iteration {}", iteration);
  g.text = fmt::format(
      "# DAgger iteration {} on {} ({} scenarios): {} visited states\n# states digest {}\n"
      "# settings {}\n",
      iteration, scenarios.name, scenarios.cases.size(), visits.size(), text_digest(states), settings_json(g.settings));
  return g;
}

// The labels of a finished sweep, as training samples of iteration
// `iteration`: per state, what the re-solved plan achieves over its next push
// (next_push_labels of its trajectory) and, as the sample's outputs, its
// command `lookahead_s` into the plan; returns how many came from a
// successful re-solve.
std::size_t append_labels(TrainingSet& set, const std::filesystem::path& labels, const std::vector<Visit>& visits,
                          const Grid& scenarios, std::size_t iteration, double weight, double lookahead_s) {
  const h5::File f = h5::File::open_read(labels);
  const h5::Table t = h5::read_table(f.root(), "summary");
  if (t.rows() != visits.size())
    throw InputError(fmt::format("{}: {} cases, expected {}", labels.string(), t.rows(), visits.size()));
  const VehicleConfig& cfg = scenarios.settings.vehicle;
  const auto& case_index = summary_column<std::uint64_t>(t, "case_index", labels);
  const auto& success = summary_column<std::uint8_t>(t, "success", labels);
  std::size_t successes = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::uint64_t index = case_index[r];
    successes += success[r];
    const Visit& v = visits.at(index);
    const std::string g = "cases/" + case_group_name(index) + "/inputs/";
    const std::vector<double> t_s = h5::read_column<double>(f.root(), g + "t_s");
    std::size_t at = 0;  // the first output sample at or after the lookahead
    while (at + 1 < t_s.size() && t_s[at] < lookahead_s - 1e-9) ++at;
    const double steer = h5::read_column<double>(f.root(), g + "steer_rad").at(at);
    const double brake = h5::read_column<double>(f.root(), g + "brake_n").at(at);
    const Scenario sc = v.state.scenario();
    const TyreParams tyre = cfg.surfaces.tyre(sc.surface, cfg.switches);
    const Side side = evasion_side(sc, cfg.vehicle);
    const State& ego = v.state.start->vehicle.state;
    // What the re-solved plan achieves over its next push, from the state on.
    const std::string tr = "cases/" + case_group_name(index) + "/trajectory/";
    const std::vector<double> vx = h5::read_column<double>(f.root(), tr + "vx_mps");
    const std::vector<double> yaw = h5::read_column<double>(f.root(), tr + "r_radps");
    const std::vector<double> plan_brake = h5::read_column<double>(f.root(), tr + "brake_n");
    if (vx.empty() || yaw.size() != vx.size() || plan_brake.size() != vx.size())
      throw InputError(fmt::format("{}: /{} has no trajectory to label from", labels.string(), tr));
    std::vector<double> turn(vx.size());
    for (std::size_t k = 0; k < turn.size(); ++k)
      turn[k] = turn_ratio(vx[k], yaw[k], tyre.D, cfg.vehicle.gravity_mps2, side);
    const PushLabels push = next_push_labels(turn, plan_brake, demand_limit(tyre.D));
    TrainingSample sample;
    sample.features = features(ego, sense_obstacle(sc, cfg.vehicle, 0.0), sc.road, cfg.vehicle, tyre, side);
    sample.steer_rad = side_sign(side) * steer;
    sample.brake_n = brake;
    sample.demand = push.demand.front();
    sample.push_brake_n = push.brake_n.front();
    sample.scales = output_scales(ego.vx_mps, tyre.D, slip_at_force_fraction_rad(tyre, 0.9), cfg.vehicle);
    sample.case_index = v.scenario;
    sample.time_s = v.t_s;
    sample.iteration = iteration;
    sample.source = SampleSource::resolved;
    sample.weight = weight;
    set.add(sample);
  }
  return successes;
}

bool better_score(const ClosedLoopScore& a, const ClosedLoopScore& b) {
  return a.successes != b.successes ? a.successes > b.successes : a.cost < b.cost;
}

}  // namespace

DaggerResult run_dagger(const TrainingSet& base, const std::filesystem::path& dataset, const Grid& scenarios,
                        const std::filesystem::path& dir, const DaggerOptions& o,
                        const std::function<void(const DaggerIteration&)>& on_iteration) {
  validate(o);
  if (scenarios.cases.empty()) throw InputError(fmt::format("{}: no scenario to run DAgger on", scenarios.file));
  const std::map<std::string, Optimal> optimal = read_optimal(dataset);
  DaggerResult out;
  out.set = base;
  for (double& w : out.set.weight) w *= o.trajectory_weight;
  std::optional<ClosedLoopScore> best;
  for (std::size_t k = 0; k <= o.iterations; ++k) {
    DaggerIteration it;
    it.iteration = k;
    it.samples = out.set.count();
    auto t0 = std::chrono::steady_clock::now();
    FitResult fit = fit_controller(out.set, o.fit);
    it.fit_wall_s = seconds_since(t0);
    it.rules_from_labels = fit.report.rules_from_labels;
    it.rules_from_prior = fit.report.rules_from_prior;
    t0 = std::chrono::steady_clock::now();
    const bool label = k < o.iterations;
    const std::vector<Replay> runs =
        replay(fit.engine, scenarios, o.loop, o.randomise, k, label ? o.states_per_scenario : 0);
    it.replay_wall_s = seconds_since(t0);
    double cost = 0.0;
    std::vector<Visit> visits;
    for (const Replay& r : runs) {
      it.training.successes += r.assessment.outcome == Outcome::success ? 1 : 0;
      cost += r.cost;
      visits.insert(visits.end(), r.visits.begin(), r.visits.end());
    }
    it.training.scenarios = runs.size();
    it.training.cost = cost / static_cast<double>(runs.size());
    if (!best || better_score(it.training, *best)) {
      best = it.training;
      out.best = out.iterations.size();
      out.fit = std::move(fit);
      out.best_set = out.set;  // T_k
    }
    if (label) {
      it.states = visits.size();
      const Grid g = label_grid(visits, scenarios, optimal, k);
      const std::filesystem::path labels = dir / fmt::format("iteration-{}", k) / "labels.h5";
      std::filesystem::create_directories(labels.parent_path());
      SweepOptions sweep = o.sweep;
      sweep.resume = true;
      t0 = std::chrono::steady_clock::now();
      const SweepReport rep = run_sweep(g, labels, sweep);
      it.label_wall_s = seconds_since(t0);
      it.labels_resumed = rep.already_complete || rep.resumed == rep.total;
      if (!rep.complete) {
        out.interrupted = true;
        out.iterations.push_back(it);
        if (on_iteration) on_iteration(it);
        break;
      }
      it.label_successes =
          append_labels(out.set, labels, visits, scenarios, k + 1, o.label_weight, o.label_lookahead_s);
      it.labels = visits.size();
    }
    out.iterations.push_back(it);
    if (on_iteration) on_iteration(it);
  }
  return out;
}

}  // namespace swerve::fuzzy
