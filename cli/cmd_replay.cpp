// swerve replay: a fuzzy rulebase driven in closed loop through a grid's
// scenarios, scored against the optimiser and against full braking.
#include <unistd.h>

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/settings_options.hpp"
#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/io/fll.hpp"
#include "generator/io/atomic_file.hpp"
#include "generator/io/vehicle_toml.hpp"
#include "generator/replay/replay_file.hpp"
#include "generator/replay/replay_report.hpp"
#include "generator/replay/sensing_table.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

namespace fs = std::filesystem;

struct ReplayCliOptions {
  std::string rules, scenarios, output, cache, vehicle;
  GridModelOption model;
  int threads = 0;
  bool json = false, quiet = false, no_cache = false;
  ClosedLoopSettings loop;
  // The sensing options given on the command line, on top of the grid's [sensing].
  std::optional<LateOptions<SensingSettings>> sensing;
};

// The sensing table's numbers and flags (all its fields are one or the other).
void sensing_fields(SensingSettings& s, const std::function<void(const SettingInfo&, double*, bool*)>& f) {
  struct Fields {
    const std::function<void(const SettingInfo&, double*, bool*)>& f;
    void operator()(const SettingInfo& i, double& x) const { f(i, &x, nullptr); }
    void operator()(const SettingInfo& i, bool& b) const { f(i, nullptr, &b); }
  };
  visit_sensing_settings(s, Fields{f});
}

void run(const ReplayCliOptions& o) {
  const fs::path out(o.output);
  if (out.extension() != ".h5") throw InputError(fmt::format("-o {}: the replay file must end in .h5", o.output));
  if (fs::is_directory(out)) throw InputError(fmt::format("-o {}: is a directory", o.output));
  check_writable_directory(out.parent_path());

  const std::string fll = fuzzy::read_fll_text(o.rules);
  const fuzzy::Engine engine = fuzzy::read_fll(fll, o.rules);
  const fuzzy::FeatureBinding binding = fuzzy::bind_features(engine, o.rules);
  Grid grid = read_grid_file(o.scenarios);
  // Another car under the same scenarios: for the plant and the optimiser alike.
  if (!o.vehicle.empty()) apply_vehicle_file(o.vehicle, grid.settings.vehicle);
  // The same scenarios on another model of the car: a controller met on a plant it was not trained on.
  o.model.apply(grid);
  ClosedLoopSettings loop = o.loop;
  loop.sensing = grid.sensing;
  o.sensing->apply(loop.sensing);
  validate(loop, grid.settings.step_s);

  ReplayOptions ro;
  ro.threads = o.threads;
  ro.loop = loop;
  if (!o.no_cache) {
    ro.cache_dir = o.cache.empty() ? out.parent_path() / (out.stem().string() + ".optimiser-cache") : fs::path(o.cache);
    check_creatable_directory(ro.cache_dir);  // before the first search, not after it
  }
  std::unique_ptr<ProgressPrinter> progress;
  if (!o.quiet && ::isatty(STDERR_FILENO) == 1) {  // a live line on a terminal; nothing in logs
    ro.on_start = [&](std::function<ProgressCounts()> sample) {
      progress = std::make_unique<ProgressPrinter>(stderr, true, std::move(sample));
    };
    ro.on_finish = [&] {
      if (progress) progress->stop();
    };
  }
  const ReplayRun run = run_replay(grid, fuzzy::fuzzy_controller_factory(engine, binding), ro);
  progress.reset();

  ReplayHeader h;
  h.rulebase_file = o.rules;
  h.rulebase_fll = fll;
  h.feature_names.assign(fuzzy::feature_names.begin(), fuzzy::feature_names.end());
  h.scenarios_toml = grid.text;
  h.grid_name = grid.name;
  h.settings = grid.settings;
  h.settings.parallel = false;
  h.loop = loop;
  write_replay_file(out, h, run);

  const ReplayFigures f = replay_figures(run);
  if (o.json)
    fmt::print("{}\n", replay_figures_json(f, out.string()).dump(2));
  else
    fmt::print("{}", replay_figures_text(f, out.string()));
}

}  // namespace

void add_replay(CLI::App& app) {
  auto o = std::make_shared<ReplayCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Drive a fuzzy rulebase in closed loop through a grid's scenarios; compare optimiser and brake-only");
  cmd->add_option("rules", o->rules, "rulebase (.fll from swerve fit)")->required();
  cmd->add_option("scenarios", o->scenarios, "scenario grid (TOML, the format of swerve generate)")->required();
  cmd->add_option("-o,--output", o->output, "replay file to write (.h5, schema swerve-replay)")->required();
  cmd->add_option("--threads", o->threads, "scenarios run at once (0: every core)")->capture_default_str();
  cmd->add_option("--vehicle", o->vehicle,
                  "TOML file overriding the grid's vehicle, tyre, switch and actuator parameters (the car driven and "
                  "the optimiser's alike; examples/vehicles/)");
  o->model.add_to(*cmd, "of the plant and the optimiser alike");
  cmd->add_option("--control-rate-hz", o->loop.control_rate_hz,
                  "controller evaluations per second (commands held between)")
      ->capture_default_str();
  cmd->add_option("--delay-s", o->loop.delay_s, "pure delay on the controller's commands [s]")->capture_default_str();
  cmd->add_option("--sensor-noise", o->loop.sensor_noise,
                  "sensing noise as a multiple of the standard deviations in docs/usage.md (0: exact)")
      ->capture_default_str();
  o->sensing.emplace(*cmd, sensing_fields);
  cmd->add_option("--seed", o->loop.seed, "sensor-noise seed (each scenario derives its own)")->capture_default_str();
  cmd->add_option("--cache", o->cache,
                  "optimiser cache directory (default: OUTPUT's stem + .optimiser-cache beside it)");
  cmd->add_flag("--no-cache", o->no_cache, "always run the optimiser, store nothing");
  cmd->add_flag("--json", o->json, "print the figures as one JSON object");
  cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  cmd->callback([o] { run(*o); });
}

}  // namespace swerve::cli
