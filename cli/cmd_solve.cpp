// swerve solve: the optimal manoeuvre for one case.
#include <fmt/format.h>

#include <memory>

#include "cli/options.hpp"
#include "cli/settings_options.hpp"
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
  std::optional<double> brake_max_n;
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
  cmd->add_option("--brake-max-n", o->brake_max_n,
                  "brake force cap [N] (default: ideal ABS, saturates both axles; the thesis used 1000 and 100)");
  add_settings_options(*cmd, o->s);
  cmd->add_option("-o,--output", o->output, "case file (.h5, the dataset layout of schema/dataset.md)")->required();
  cmd->add_flag("--json", o->json, "print the summary as one JSON object instead of text");
  cmd->callback([o] { run(*o); });
}

}  // namespace swerve::cli
