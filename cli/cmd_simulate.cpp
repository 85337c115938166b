// swerve simulate: replay a recorded steer/brake profile through a vehicle model.
#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "cli/options.hpp"
#include "generator/io/atomic_file.hpp"
#include "generator/io/file_origin.hpp"
#include "generator/io/input_csv.hpp"
#include "generator/io/trajectory_io.hpp"
#include "generator/sim/simulate.hpp"
#include "generator/util/error.hpp"
#include "generator/util/version.hpp"

namespace swerve::cli {

namespace {

struct SimulateOptions {
  CaseOptions c;
  std::string inputs, output;
  std::optional<double> duration_s;
  double step_s = default_step_s, output_interval_s = 0.01;
};

void run(const SimulateOptions& o) {
  const Scenario sc = o.c.scenario();
  const Model model = o.c.parsed_model();
  const VehicleConfig cfg = o.c.vehicle();
  if (!(o.step_s >= 1e-5 && o.step_s <= 0.02))
    throw InputError(fmt::format("--step-s: must be between 1e-5 and 0.02 s (got {})", o.step_s));
  if (!(o.output_interval_s >= o.step_s && o.output_interval_s <= 10.0))
    throw InputError(fmt::format("--output-interval-s: must be between the step ({} s) and 10 s (got {})", o.step_s,
                                 o.output_interval_s));
  const std::filesystem::path out(o.output);
  check_writable_directory(out.parent_path());

  const InputTable table = read_input_csv(o.inputs);
  SimSettings st;
  st.step_s = o.step_s;
  st.output_interval_s = o.output_interval_s;
  st.duration_s = simulate_duration_s(table, o.duration_s);

  const Trajectory tr = simulate(model, cfg, sc, st, [&](double t) { return table.at(t); });
  write_trajectory_file(out, tr, [&](const h5::Group& root) {
    write_file_origin(root, {});
    root.set_attr("model", to_string(model));
    root.set_attr("surface", to_string(sc.surface));
    root.set_attr("speed_mps", sc.speed_mps);
    root.set_attr("step_s", st.step_s);
    root.set_attr("inputs_file", o.inputs);
  });
  const Sample& end = tr.samples.back();
  fmt::print("simulated {:.2f} s ({} model, {}): end x = {:.2f} m, y = {:.3f} m, speed {:.2f} m/s{}{}\n",
             end.t_s, to_string(model), to_string(sc.surface), end.x_m, end.y_m, end.vx_mps,
             tr.stopped ? fmt::format(", stopped at {:.2f} s", tr.stop_time_s) : "",
             sc.obstacle ? [&] {
               double clearance = 1e300;
               for (const Sample& s : tr.samples) clearance = std::min(clearance, s.clearance_m);
               return fmt::format(", min clearance {:.3f} m", clearance);
             }()
                         : std::string());
  fmt::print("wrote {}\n", out.string());
}

}  // namespace

void add_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd =
      app.add_subcommand("simulate",
                         "Drive a vehicle model with a steer/brake profile (CSV with header t_s,steer_rad,brake_n, "
                         "interpolated linearly, held after the last row) and write the outputs");
  o->c.add_to(*cmd, false);
  cmd->add_option("--inputs", o->inputs, "CSV of commands: t_s [s], steer_rad [rad, road wheel], brake_n [N, total]")
      ->required();
  cmd->add_option("--duration-s", o->duration_s, "simulated time [s] (default: the last row's t_s)");
  cmd->add_option("--step-s", o->step_s, "integration step [s]")->capture_default_str();
  cmd->add_option("--output-interval-s", o->output_interval_s, "output sample interval [s]")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "output file: .csv (one row per sample) or .h5 (one dataset per column)")
      ->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace swerve::cli
