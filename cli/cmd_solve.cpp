// swerve solve: the optimal manoeuvre for one case.
#include <fmt/format.h>

#include <cstdint>
#include <memory>

#include "cli/options.hpp"
#include "generator/io/atomic_file.hpp"
#include "generator/io/dataset.hpp"
#include "generator/io/solve_report.hpp"
#include "generator/io/start_case_toml.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

struct SolveOptions {
  CaseOptions c;
  SolveSettings s;
  std::string objective = "feasibility", lateral_term = "acceleration", steer_knots, steer_balance, polish;
  std::string steer_shape{to_string(SolveSettings{}.steer_shape)};
  std::optional<double> brake_max_n;
  std::int64_t polish_evaluations = static_cast<std::int64_t>(SolveSettings{}.polish.max_evaluations);
  std::string output, from_state;
  CLI::Option *speed = nullptr, *gap = nullptr;
  bool json = false;
};

// The case: from the case options, or a mid-manoeuvre start from a file.
CaseSpec case_of(const SolveOptions& o) {
  if (!o.from_state.empty()) return read_start_case(o.from_state);
  for (const CLI::Option* opt : {o.speed, o.gap})
    if (opt->count() == 0) throw InputError(fmt::format("{} is required (or give --from-state FILE)", opt->get_name()));
  const Scenario sc = o.c.scenario();
  return {sc.speed_mps, sc.surface, *sc.obstacle, std::nullopt};
}

void run(SolveOptions& o) {
  const CaseSpec spec = case_of(o);
  o.s.model = o.c.parsed_model();
  o.s.vehicle = o.c.vehicle();
  if (o.brake_max_n) {
    if (!(*o.brake_max_n > 0.0)) throw InputError(fmt::format("--brake-max-n: must be > 0 (got {})", *o.brake_max_n));
    o.s.vehicle.actuators.brake_max_n = *o.brake_max_n;
  }
  o.s.objective.kind = parse_objective(o.objective, "--objective");
  o.s.objective.lateral_term = parse_lateral_term(o.lateral_term, "--lateral-term");
  o.s.steer_shape = parse_steer_shape(o.steer_shape, "--steer-shape");
  if (!o.steer_knots.empty()) o.s.steer_knots = parse_steer_knots(o.steer_knots, "--steer-knots");
  if (!o.steer_balance.empty()) o.s.steer_balance = parse_steer_balance(o.steer_balance, "--steer-balance");
  if (!o.polish.empty()) o.s.polish.method = parse_polish_method(o.polish, "--polish");
  if (o.polish_evaluations < 1)
    throw InputError(fmt::format("--polish-evaluations: must be at least 1 (got {})", o.polish_evaluations));
  o.s.polish.max_evaluations = static_cast<std::size_t>(o.polish_evaluations);
  validate(spec);
  validate(o.s);
  const std::filesystem::path out(o.output);
  if (out.extension() != ".h5") throw InputError(fmt::format("-o {}: the case file must end in .h5", o.output));
  AtomicOutput file(out);  // checks the directory before the search starts

  const SolveResult r = solve(spec, o.s);
  {
    h5::File f = h5::File::create(file.temp());
    begin_dataset(f, o.s, "");
    append_cases(f, {{0, &r}});
    f.close();
  }
  file.commit();
  if (o.json)
    fmt::print("{}\n", solve_summary_json(r).dump(2));
  else
    fmt::print("{}wrote {}\n", solve_summary_text(r), out.string());
}

}  // namespace

void add_solve(CLI::App& app) {
  auto o = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand("solve", "Search the optimal steer and brake inputs for one case");
  o->c.add_to(*cmd, false);  // --gap-m is required unless --from-state is given (case_of)
  CLI::Option* from =
      cmd->add_option("--from-state", o->from_state,
                      "solve a case that starts mid-manoeuvre: the car's state, its actuators, the "
                      "obstacle as of now and what was accrued, as TOML (docs/usage.md, \"Solving from a "
                      "state\"); instead of the case options");
  o->speed = cmd->get_option("--speed-kmh");
  o->gap = cmd->get_option("--gap-m");
  o->speed->required(false);
  for (const char* name : {"--speed-kmh", "--surface", "--gap-m", "--obstacle-speed-kmh", "--obstacle-decel-mps2",
                           "--obstacle-offset-m", "--obstacle-length-m", "--obstacle-width-m"})
    cmd->get_option(name)->excludes(from);
  SolveSettings& s = o->s;
  cmd->add_option("--objective", o->objective, "ranking: feasibility (default) or thesis (flags and penalties)")
      ->capture_default_str();
  cmd->add_option("--lateral-term", o->lateral_term, "f_lat: acceleration (peak |a_y|/g) or body-slip")
      ->capture_default_str();
  cmd->add_option("--brake-max-n", o->brake_max_n,
                  "brake force cap [N] (default: ideal ABS, saturates both axles; the thesis used 1000 and 100)");
  cmd->add_option("--horizon-s", s.horizon_s, "simulated time [s] (default: estimated from the case)");
  cmd->add_option("--steer-points", s.steer_points, "steer knots N (the thesis's steer order)")->capture_default_str();
  cmd->add_option("--steer-shape", o->steer_shape, "spline (clamped cubic) or polynomial (the thesis's)")
      ->capture_default_str();
  cmd->add_option(
      "--steer-knots", o->steer_knots,
      fmt::format("where the steer knots sit: uniform (docs/method.md §4) or phase (half before the collision "
                  "time, half after; default {})",
                  to_string(SolveSettings{}.steer_knots)));
  cmd->add_option("--steer-balance", o->steer_balance,
                  fmt::format("project the steer knots so the car ends straight (heading) or straight and "
                              "back in lane (lane), or not (none); default {}",
                              to_string(SolveSettings{}.steer_balance)));
  cmd->add_option("--population", s.de.population, "DE population size")->capture_default_str();
  cmd->add_option("--generations", s.de.generations, "DE generation budget")->capture_default_str();
  cmd->add_option("--stall-generations", s.de.stall_generations,
                  "stop when the best has not improved for this many generations (0: never)")
      ->capture_default_str();
  cmd->add_option("--restarts", s.restarts,
                  "searches again from a fresh population while none found a feasible member, up to this often")
      ->capture_default_str();
  cmd->add_flag("!--no-warm-start", s.warm_start,
                "start from the baselines and random members only, without the out-and-back seeds");
  cmd->add_option("--seed", s.seed, "base seed; the case derives its own from it")->capture_default_str();
  cmd->add_option(
      "--search-step-s", s.search_step_s,
      fmt::format("integration step of the search [s] (default: {:g} for the single-track model, {:g} for the others)",
                  default_search_step_s(Model::single_track), default_search_step_s(Model::double_track)));
  cmd->add_option("--polish-step-s", s.polish.step_s,
                  "integration step of the polish [s], or the search's if that is finer")
      ->capture_default_str();
  cmd->add_option("--polish", o->polish,
                  fmt::format("local polish of the result: none, bobyqa, cobyla or sbplx (NLopt); default {}",
                              to_string(SolveSettings{}.polish.method)));
  cmd->add_option("--polish-evaluations", o->polish_evaluations, "evaluation budget of the polish")
      ->capture_default_str();
  cmd->add_option("--clearance-margin-m", s.objective.clearance_margin_m,
                  "least clearance to the obstacle that counts as no collision [m]")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "case file (.h5, the dataset layout of schema/dataset.md)")->required();
  cmd->add_flag("--json", o->json, "print the summary as one JSON object instead of text");
  cmd->callback([o] { run(*o); });
}

}  // namespace swerve::cli
