// The step-size convergence study behind default_step_s: a 10 s brake-and-
// swerve manoeuvre at 30 m/s on every surface, end-position error of each step
// against a 0.125 ms reference, for the single-track and the double-track
// model. Prints a Markdown table (for docs/studies/2026-12-22-optimiser-figures.md and docs/double-track.md),
// then the same error at the search's steps for the search's float batch
// lanes (generator/sim/batch_kernel.hpp) beside the double scalar path's.
#include <fmt/core.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <span>

#include "generator/sim/batch_runner.hpp"
#include "generator/sim/simulate.hpp"

using namespace swerve;

namespace {
// One member driven through the batch path; keeps its end state.
struct EndOfRun {
  std::function<Input(double)> command_of;
  State end{};
  Input command(std::size_t, double t) { return command_of(t); }
  bool observe(std::size_t, const LaneSample&) { return true; }
  void finish(std::size_t, const LaneSample& s) { end = s.state; }
};
}  // namespace

int main() {
  const double deg = std::numbers::pi / 180.0;
  auto cmd = [=](double t) {
    Input u{};
    if (t > 0.5 && t < 2.5) u.steer_rad = 6.0 * deg * std::sin(2.0 * std::numbers::pi * (t - 0.5) / 2.0);
    if (t > 3.0 && t < 6.0) u.brake_n = 4000.0 * (1.0 - std::cos(2.0 * std::numbers::pi * (t - 3.0) / 3.0));
    return u;
  };
  const double duration_s = 10.0, speed_mps = 30.0;
  auto end_of = [&](Model model, Surface surface, double dt) {
    return simulate_open_road(model, {}, surface, speed_mps, duration_s, dt, cmd).samples.back();
  };
  auto batch_end_of = [&](Model model, Surface surface, double dt) {
    BatchRunner runner(model, VehicleConfig{}, surface, speed_mps, dt);
    EndOfRun client{cmd};
    runner.run(1, static_cast<std::size_t>(std::llround(duration_s / dt)), client);
    return client.end;
  };
  auto mm = [](double dx, double dy) { return fmt::format("{:.2f} mm", 1e3 * std::hypot(dx, dy)); };

  // One table: a row per model and surface, a column per step, `cell` the error text.
  auto table = [&](std::span<const double> steps, auto&& cell) {
    fmt::print("| model | surface |");
    for (double dt : steps) fmt::print(" {:g} ms |", dt * 1e3);
    fmt::print("\n|---|---|");
    for (double dt : steps) (void)dt, fmt::print("---|");
    fmt::print("\n");
    for (Model model : {Model::single_track, Model::double_track}) {
      for (Surface s : all_surfaces) {
        const Sample ref = end_of(model, s, 0.000125);
        fmt::print("| {} | {} |", to_string(model), to_string(s));
        for (double dt : steps) fmt::print(" {} |", cell(model, s, dt, ref));
        fmt::print("\n");
      }
    }
  };
  const double steps[] = {0.008, 0.004, 0.002, 0.001, 0.0005};
  table(steps, [&](Model model, Surface s, double dt, const Sample& ref) {
    const Sample e = end_of(model, s, dt);
    return mm(e.x_m - ref.x_m, e.y_m - ref.y_m);
  });
  fmt::print(
      "\nThe search's float batch lanes, against the same reference (double scalar at the same step in brackets):\n\n");
  const double search_steps[] = {0.008, 0.004, 0.002};
  table(search_steps, [&](Model model, Surface s, double dt, const Sample& ref) {
    const State b = batch_end_of(model, s, dt);
    const Sample e = end_of(model, s, dt);
    return fmt::format("{} ({})", mm(b.x_m - ref.x_m, b.y_m - ref.y_m), mm(e.x_m - ref.x_m, e.y_m - ref.y_m));
  });
}
