#include "generator/manoeuvre/solve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <concepts>
#include <optional>
#include <tuple>

#include "generator/manoeuvre/problem.hpp"
#include "generator/manoeuvre/seeds.hpp"
#include "generator/manoeuvre/settings_table.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve {

void validate(const SolveSettings& s) {
  SolveSettings copy = s;
  visit_solve_settings(copy, RangeCheck{});  // every row within its range
  // What no single row can check.
  const ObjectiveSettings& o = s.objective;
  if (!(o.weight_time + o.weight_lateral + o.weight_position > 0.0))
    throw SettingError("objective", "weight_position",
                       "weight_time, weight_lateral and weight_position must not all be 0");
  if (s.output_interval_s < s.step_s)
    throw SettingError("solve", "output_interval_s",
                       fmt::format("must not be below step_s ({:g}; got {:g})", s.step_s, s.output_interval_s));
  // The optimiser's and the polish's own checks, which they also make when run alone.
  validate(s.de);
  validate(s.polish);
  validate(s.refine);
}

double default_search_step_s(Model m) { return m == Model::single_track ? 0.008 : 0.004; }

double resolved_search_step_s(const SolveSettings& s) {
  return s.search_step_s.value_or(default_search_step_s(s.model));
}

namespace {

// Road-wheel angle of a neutral-steer car cornering at the friction limit.
double friction_limit_steer_rad(const CaseSpec& c, const SolveSettings& s) {
  const double mu = s.vehicle.surfaces.tyre(c.surface, s.vehicle.switches).D;
  const VehicleParams& v = s.vehicle.vehicle;
  const double speed = c.current_speed_mps();
  return v.wheelbase_m() * mu * v.gravity_mps2 / (speed * speed);
}

// Restarts after a first search whose best member fell at least this far short
// of the clearance margin rank every member that falls short below every member
// that clears, by its shortfall alone, and stop simulating it once the
// shortfall ends (ManoeuvreProblem::deciding_shortfalls). The floor puts those
// members 1e6 above any violation of a member that clears; with the stall
// rule's violation fraction (0.01) no change of shortfall then counts as
// progress, so a restart that clears nothing stops after stall_generations.
// Where the first search came within 0.1 m, the restarts rank as it did: on
// the band study some near misses are rescued only that way
// (docs/studies/2026-12-18-decided-shortfalls.md).
constexpr double kDeepShortfall_m = 0.1;
// Further search k (2, 3, ...) derives its DE seed from key kFurtherSearchKey + k
// and its refinement's from the negated key: apart from the restarts' keys
// (1 to SettingInfo's limit of 10) and the first refinement's (-1).
constexpr double kFurtherSearchKey = 1000.0;
constexpr double kShortfallFloor = 1e6;

bool fell_far_short(const ManoeuvreProblem& problem, const DeResult& search, const ObjectiveSettings& objective) {
  if (feasible(search.best)) return false;
  const std::vector<MemberResult> best = problem.simulate_members(search.best_x, 1);
  return objective.clearance_margin_m - best.front().metrics.min_clearance_m >= kDeepShortfall_m;
}

// The index the next search appended to `record` gets (the first search is 0).
std::size_t next_search_index(const DeResult& record) {
  return record.history.empty() ? 1 : record.history.back().search + 1;
}

// `into` becomes the record of both searches, one after the other: its
// history goes on with `next`'s generations, and its counters count both.
void append_record(DeResult& into, const DeResult& next) {
  // After a refinement the record's last generation is past into.generations (the DE's).
  const std::size_t generations = into.history.empty() ? 0 : into.history.back().generation + 1;
  const std::size_t evaluations = into.evaluations;
  const std::size_t search = next_search_index(into);
  for (DeGeneration g : next.history) {
    g.generation += generations;
    g.evaluations += evaluations;
    g.search = search;
    into.history.push_back(g);
  }
  into.generations += next.generations + 1;
  into.evaluations += next.evaluations;
  into.death_replacements += next.death_replacements;
}

// `into`'s history goes on with the refinement's generations (not its entry
// 0, the search's best it started from) as one more search; returns that
// search's index. Its evaluations are counted; `generations` stays the DE's.
std::size_t append_refinement(DeResult& into, const CmaesResult& refined) {
  const std::size_t search = next_search_index(into);
  for (std::size_t k = 1; k < refined.history.size(); ++k) {
    DeGeneration g = refined.history[k];
    g.generation += into.generations;
    g.evaluations += into.evaluations;
    g.search = search;
    into.history.push_back(g);
  }
  into.evaluations += refined.evaluations;
  return search;
}

// `into` takes what `next` ended with: its best member, why it stopped, its final population.
void take_outcome(DeResult& into, DeResult&& next) {
  into.best_x = std::move(next.best_x);
  into.best = next.best;
  into.stop = next.stop;
  into.population = std::move(next.population);
  into.population_evaluations = std::move(next.population_evaluations);
}

}  // namespace

EncodingSettings encoding_for(const CaseSpec& c, const SolveSettings& s, double horizon_s) {
  EncodingSettings e;
  e.steer_points = s.steer_points;
  e.steer_shape = s.steer_shape;
  e.steer_balance = s.steer_balance;
  e.horizon_s = horizon_s;
  e.collision_time_s = predicted_collision_time_s(c);
  const double mu = s.vehicle.surfaces.tyre(c.surface, s.vehicle.switches).D;
  e.steer_max_rad = s.vehicle.actuators.steer_max_rad;
  if (s.steer_amplitude_factor > 0.0) {
    const double slip_90 = slip_at_force_fraction_rad(s.vehicle.surfaces.tyre(c.surface, s.vehicle.switches), 0.9);
    e.steer_max_rad = std::min(e.steer_max_rad, s.steer_amplitude_factor * friction_limit_steer_rad(c, s) + slip_90);
  }
  e.brake_max_n = resolved_brake_max_n(s.vehicle.actuators, s.vehicle.vehicle, s.vehicle.switches, mu);
  e.brake_release_s = s.brake_release_s;
  if (c.start) {
    e.start_genes = true;
    e.initial_steer_rad = c.start->vehicle.applied.steer_rad;
    e.initial_brake_n = c.start->vehicle.applied.brake_n;
  }
  return e;
}

ReferenceRun run_driver(const CaseSpec& c, const SolveSettings& s, double horizon_s,
                        const std::function<Input(double)>& command, const StepObserver& each_step) {
  const Scenario sc = c.scenario();
  SimSettings st;
  st.step_s = s.step_s;
  st.duration_s = horizon_s;
  st.output_interval_s = s.output_interval_s;
  MetricsAccumulator acc(sc, s.vehicle.vehicle, horizon_s, c.accrued());
  ReferenceRun run;
  run.trajectory = simulate(s.model, s.vehicle, sc, st, command, [&](const Simulator& sim) {
    if (each_step) each_step(sim, acc.metrics());
    acc.add(sim.time_s(), sim.state(), sim.forces().ay_mps2, sim.step_s());
  });
  const Sample& end = run.trajectory.samples.back();
  acc.finish(end.t_s, State{end.x_m, end.y_m, end.psi_rad, end.vx_mps, end.vy_mps, end.r_radps},
             run.trajectory.stopped);
  run.metrics = acc.metrics();
  return run;
}

ReferenceRun run_reference(const CaseSpec& c, const SolveSettings& s, const Manoeuvre& m, double horizon_s) {
  return run_driver(c, s, horizon_s, [&](double t) { return Input{m.steer_rad(t), m.brake_n(t)}; });
}

double case_horizon_s(const CaseSpec& c, const SolveSettings& s) {
  return s.horizon_s.value_or(estimate_horizon_s(c, s.vehicle));
}

ResolvedCase resolve_case(const CaseSpec& c, const SolveSettings& s) {
  validate(c);
  validate(s);
  ResolvedCase rc;
  rc.spec = c;
  rc.horizon_s = case_horizon_s(c, s);
  rc.encoding = encoding_for(c, s, rc.horizon_s);
  rc.seed = case_seed(s.seed, c);
  rc.limits = case_limits(c, s.vehicle, s.objective.clearance_margin_m);
  return rc;
}

SolveResult solve(const CaseSpec& c, const SolveSettings& s, const Continuation* continuation) {
  return solve(resolve_case(c, s), s, continuation);
}

SolveResult solve(const ResolvedCase& rc, const SolveSettings& s, const Continuation* continuation) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const CaseSpec& c = rc.spec;
  SolveResult r;
  r.spec = c;
  r.horizon_s = rc.horizon_s;
  r.collision_time_s = rc.encoding.collision_time_s;
  r.seed = rc.seed;
  r.limits = rc.limits;

  const EncodingSettings& enc = rc.encoding;
  const ObjectiveSettings search_obj = search_objective(s.objective, s.search_margins);
  const double search_step_s = resolved_search_step_s(s);
  const ManoeuvreProblem problem(s.model, s.vehicle, c, enc, search_obj, search_step_s, s.parallel);
  const std::size_t dim = gene_count(enc);
  const double mu = s.vehicle.surfaces.tyre(c.surface, s.vehicle.switches).D;
  const PassSide side = passing_shift(c, s.vehicle, s.objective.clearance_margin_m).side;
  const double friction_steer_rad = friction_limit_steer_rad(c, s);
  const std::vector<Baseline> baselines =
      best_baselines(problem, friction_steer_rad, mu * s.vehicle.vehicle.gravity_mps2, c.current_speed_mps(), side);
  for (const Baseline& b : baselines) r.baseline_evaluations += b.family_size;

  // The baselines lead the initial population, then the warm-start seeds.
  std::vector<double> seeds;
  for (const Baseline& b : baselines) seeds.insert(seeds.end(), b.genes.begin(), b.genes.end());
  if (s.warm_start) {
    const std::vector<double> more = manoeuvre_seeds(enc, friction_steer_rad, side);
    seeds.insert(seeds.end(), more.begin(), more.end());
  }
  seeds.resize(std::min(seeds.size(), s.de.population * dim));
  // Every objective term is >= 0, so a feasible member of objective 0 (full
  // braking that stops in time) cannot be beaten: no search is run then.
  const bool optimal = std::any_of(baselines.begin(), baselines.end(), [](const Baseline& b) {
    return feasible(b.search_evaluation) && b.search_evaluation.objective <= 0.0;
  });
  DeSettings de = s.de;
  if (optimal) de.generations = de.feasible_generations = 0;
  r.search = differential_evolution(problem, de, r.seed, seeds);
  // A search that found no feasible member has usually converged on the wrong
  // side of a constraint; a fresh population from another seed often does not.
  // Where it fell far short of the obstacle, the restarts look for a way past
  // it first (restart_problem).
  const ManoeuvreProblem restart_problem =
      fell_far_short(problem, r.search, search_obj) ? problem.deciding_shortfalls(kShortfallFloor) : problem;
  for (int k = 1; k <= s.restarts && !feasible(r.search.best); ++k) {
    const std::uint64_t seed = derive_seed(r.seed, std::array<double, 1>{static_cast<double>(k)});
    DeResult again = differential_evolution(restart_problem, s.de, seed, seeds);
    const bool improved = better(again.best, r.search.best);
    append_record(r.search, again);
    if (improved) take_outcome(r.search, std::move(again));
  }
  // The optional CMA-ES refinement (cmaes.hpp) of a feasible search; what it
  // finds is judged at the reference step with the rest of its population.
  const auto refine = [&](DeResult& search, double seed_key) -> std::optional<std::size_t> {
    if (s.refine.generations == 0 || optimal || !feasible(search.best)) return std::nullopt;
    const std::uint64_t seed = derive_seed(r.seed, std::array<double, 1>{seed_key});
    const CmaesResult refined = cmaes_refine(problem, s.refine, seed, search.best_x, search.best, search.population);
    const std::size_t index = append_refinement(search, refined);
    if (better(refined.best, search.best)) {
      // The refined member takes the place of the population's worst.
      auto& evals = search.population_evaluations;
      std::size_t worst = 0;
      for (std::size_t i = 1; i < evals.size(); ++i)
        if (better(evals[worst], evals[i])) worst = i;
      std::copy(refined.best_x.begin(), refined.best_x.end(),
                search.population.begin() + static_cast<std::ptrdiff_t>(worst * dim));
      evals[worst] = refined.best;
      search.best = refined.best;
      search.best_x = refined.best_x;
    }
    return index;
  };
  r.refinement_search = refine(r.search, -1.0);
  // Further independent searches (SolveSettings::searches) of a case that a
  // search (the first or a restart) solved, each from a population of its own
  // seed (with the same baselines and warm-start members) and refined alike:
  // which basin a search ends in is mostly chance
  // (docs/studies/2026-12-25-independent-searches.md). Their best members join
  // the re-ranking.
  std::vector<DeResult> further;
  for (int k = 2; k <= s.searches && !optimal && feasible(r.search.best); ++k) {
    const double key = kFurtherSearchKey + static_cast<double>(k);
    DeResult again = differential_evolution(problem, s.de, derive_seed(r.seed, std::array<double, 1>{key}), seeds);
    refine(again, -key);
    append_record(r.search, again);
    further.push_back(std::move(again));
  }
  r.search_time_s = std::chrono::duration<double>(clock::now() - t0).count();

  // The search ranks at the coarse step; the baselines and the few best
  // members of the final population are ranked again at the reference step,
  // and the winner there is the result. Baselines come first, so a search
  // member must beat them strictly to become the label.
  struct Candidate {
    LabelSource source;
    std::span<const double> genes;
    Evaluation search_evaluation;
  };
  std::vector<Candidate> candidates;
  for (const Baseline& b : baselines) candidates.push_back({b.source, b.genes, b.search_evaluation});
  // The reference_candidates best members of each search's final population, in its ranking's order.
  const auto add_best_members = [&](const DeResult& search) {
    std::vector<std::size_t> order(search.population_evaluations.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return better(search.population_evaluations[a], search.population_evaluations[b]);
    });
    for (std::size_t k = 0; k < std::min(s.reference_candidates, order.size()); ++k)
      candidates.push_back({LabelSource::search,
                            std::span<const double>(search.population.data() + order[k] * dim, dim),
                            search.population_evaluations[order[k]]});
  };
  add_best_members(r.search);
  for (const DeResult& f : further) add_best_members(f);
  auto judge = [&](const Manoeuvre& m) {
    ReferenceRun run = run_reference(c, s, m, r.horizon_s);
    const Assessment a = assess(run.metrics, s.objective, s.vehicle.vehicle.gravity_mps2, Road{}.lane_width_m);
    return std::pair{std::move(run), a};
  };
  auto take = [&](std::span<const double> genes, Manoeuvre m, ReferenceRun run, const Assessment& a) {
    r.best_genes.assign(genes.begin(), genes.end());
    r.genes_offset_s = 0.0;
    r.manoeuvre = std::move(m);
    r.trajectory = std::move(run.trajectory);
    r.metrics = run.metrics;
    r.assessment = a;
  };
  std::size_t best_search_index = 0;
  for (const Candidate& cand : candidates) {
    Manoeuvre m = decode(cand.genes, enc);
    auto [run, a] = judge(m);
    r.judged.push_back({cand.source, {cand.genes.begin(), cand.genes.end()}, cand.search_evaluation, a});
    if (r.judged.size() > 1 && !better(a.evaluation, r.assessment.evaluation)) continue;
    r.label_source = cand.source;
    best_search_index = r.judged.size() - 1;
    take(cand.genes, std::move(m), std::move(run), a);
  }
  // Carrying on as planned is judged last: it wins only if strictly better.
  if (continuation) {
    auto [run, a] = judge(continuation->manoeuvre);
    r.judged.push_back({LabelSource::continuation, continuation->genes, Evaluation{}, a});
    if (better(a.evaluation, r.assessment.evaluation)) {
      take(continuation->genes, continuation->manoeuvre, std::move(run), a);
      r.genes_offset_s = continuation->offset_s;
      r.label_source = LabelSource::continuation;
    }
  }

  // Polish the winner at the polish step (the search's, if that is finer), with
  // the search's margins; keep it only if the reference step agrees.
  if (s.polish.method != PolishMethod::none && r.label_source != LabelSource::continuation &&
      !(feasible(r.assessment.evaluation) && r.assessment.objective <= 0.0)) {
    const std::vector<double> start = r.best_genes;
    Evaluation start_evaluation = candidates[best_search_index].search_evaluation;
    const double polish_step_s = std::min(s.polish.step_s, search_step_s);
    std::optional<ManoeuvreProblem> finer;  // the polish's own problem, where its step is finer
    if (polish_step_s != search_step_s) {
      finer.emplace(s.model, s.vehicle, c, enc, search_obj, polish_step_s, s.parallel);
      finer->evaluate(start, 1, std::span(&start_evaluation, 1));
    }
    const PolishResult p = polish(finer ? *finer : problem, start, start_evaluation, s.polish);
    r.polish_evaluations = p.evaluations;
    if (p.genes != start) {
      Manoeuvre m = decode(p.genes, enc);
      auto [run, a] = judge(m);
      if (better(a.evaluation, r.assessment.evaluation)) {
        take(p.genes, std::move(m), std::move(run), a);
        r.polished = true;
      }
    }
  }
  r.wall_time_s = std::chrono::duration<double>(clock::now() - t0).count();
  return r;
}

}  // namespace swerve
