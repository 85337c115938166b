#include "fuzzy/learn/closed_loop_tune.hpp"

#include <algorithm>
#include <string_view>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/controller/features.hpp"
#include "generator/optim/de.hpp"
#include "generator/optim/fitness_batch.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {

namespace {

struct ClosedLoopProblem {
  const TermLayout& layout;
  const Engine& rules;
  const Grid& grid;
  const ClosedLoopSettings& loop;

  std::size_t dimension() const { return layout.genes(); }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(dimension(), 0.0), std::vector<double>(dimension(), 1.0)};
  }
  double fitness(std::span<const double> genes) const {
    return closed_loop_score(build_engine(layout, rules, genes), grid, loop).cost;
  }
  void evaluate(std::span<const double> members, std::size_t count, std::span<Evaluation> result) const {
    evaluate_fitness_batch(*this, members, count, result);
  }
};

}  // namespace

double lateral_shortfall_fraction(const ControlLog& log) {
  const auto column = [&](std::string_view name) {
    return static_cast<std::size_t>(std::find(log.names.begin(), log.names.end(), name) - log.names.begin());
  };
  const std::size_t w = log.names.size(), gap = column("gap_m"), need = column("clearance_needed_m"),
                    phase = column("phase");
  if (log.t_s.empty() || gap == w || need == w || phase == w) return 0.0;
  const double full_m = log.values[need];  // the shift needed at the first control instant
  if (!(full_m > 0.0)) return 0.0;
  double worst_m = 0.0;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    const double* row = log.values.data() + i * w;
    if (row[phase] < 2.0 && row[gap] <= feature_clearance_margin_m) worst_m = std::max(worst_m, row[need]);
  }
  return std::clamp(worst_m / full_m, 0.0, 1.0);
}

double scenario_cost(const Assessment& a, double shortfall_fraction) {
  if (a.outcome == Outcome::success) return a.objective;
  return failure_floor + 0.5 * (a.violation / (1.0 + a.violation) + shortfall_fraction);
}

double run_cost(const DriverRun& run) {
  const bool ok = run.assessment.outcome == Outcome::success;
  return scenario_cost(run.assessment, ok ? 0.0 : lateral_shortfall_fraction(run.controls));
}

ClosedLoopScore closed_loop_score(const Engine& engine, const Grid& grid, const ClosedLoopSettings& loop) {
  SolveSettings settings = grid.settings;
  settings.parallel = false;
  FuzzyController controller(engine, bind_features(engine, engine.name()));
  ClosedLoopScore score;
  double sum = 0.0;
  for (const CaseSpec& c : grid.cases) {
    const double horizon_s = case_horizon_s(c, settings);
    const DriverRun run = run_closed_loop(c, settings, horizon_s, controller, loop);
    sum += run_cost(run);
    score.successes += run.assessment.outcome == Outcome::success ? 1 : 0;
    ++score.scenarios;
  }
  score.cost = score.scenarios > 0 ? sum / static_cast<double>(score.scenarios) : 0.0;
  return score;
}

ClosedLoopTuneResult tune_closed_loop(const TermLayout& centre_layout, const Engine& rules,
                                      std::span<const double> centre_genes, const Grid& scenarios,
                                      const ClosedLoopTuneOptions& o) {
  if (scenarios.cases.empty()) throw InputError(scenarios.file + ": no scenario to tune on");
  if (centre_genes.size() != centre_layout.centre_genes())
    throw InputError("closed-loop tuning: the start genes do not fit the layout");
  TermLayout layout = centre_layout;
  std::vector<double> start_genes(centre_genes.begin(), centre_genes.begin() + centre_layout.centre_genes());
  if (o.consequents) {
    layout.consequent_rules = rules.rule_blocks().at(0).rules.size();
    const std::vector<double> c = consequent_genes(rules);
    start_genes.insert(start_genes.end(), c.begin(), c.end());
  }
  validate(o.loop, scenarios.settings.step_s);
  const double cpu0 = process_cpu_s(), wall0 = wall_clock_s();
  const ClosedLoopProblem problem{layout, rules, scenarios, o.loop};
  ClosedLoopTuneResult r{build_engine(layout, rules, start_genes), {start_genes.begin(), start_genes.end()}, {}, {}};
  r.start = closed_loop_score(r.engine, scenarios, o.loop);
  r.tuned = r.start;
  if (o.generations > 0) {
    const DeSettings de = term_tuning_de(o.population, o.generations);
    const DeResult d = differential_evolution(problem, de, o.seed, start_genes);
    r.generations = d.generations;
    r.evaluations = d.evaluations;
    if (d.best.objective < r.start.cost) {
      r.genes = d.best_x;
      r.engine = build_engine(layout, rules, r.genes);
      r.tuned = closed_loop_score(r.engine, scenarios, o.loop);
    }
  }
  r.cpu_s = process_cpu_s() - cpu0;
  r.wall_s = wall_clock_s() - wall0;
  return r;
}

}  // namespace swerve::fuzzy
