// The step-size convergence study behind default_step_s: a 10 s brake-and-
// swerve manoeuvre at 30 m/s on every surface, end-position error of each step
// against a 0.125 ms reference, for the single-track and the double-track
// model. Prints a Markdown table (for the README and docs/double-track.md).
#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "generator/sim/simulate.hpp"

using namespace swerve;

int main() {
  const double deg = std::numbers::pi / 180.0;
  auto cmd = [=](double t) {
    Input u{};
    if (t > 0.5 && t < 2.5) u.steer_rad = 6.0 * deg * std::sin(2.0 * std::numbers::pi * (t - 0.5) / 2.0);
    if (t > 3.0 && t < 6.0) u.brake_n = 4000.0 * (1.0 - std::cos(2.0 * std::numbers::pi * (t - 3.0) / 3.0));
    return u;
  };
  const double steps[] = {0.008, 0.004, 0.002, 0.001, 0.0005};
  fmt::print("| model | surface |");
  for (double dt : steps) fmt::print(" {:g} ms |", dt * 1e3);
  fmt::print("\n|---|---|");
  for (double dt : steps) (void)dt, fmt::print("---|");
  fmt::print("\n");
  for (Model model : {Model::single_track, Model::double_track}) {
    for (Surface s : all_surfaces) {
      Scenario sc;
      sc.speed_mps = 30.0;
      sc.surface = s;
      auto end_of = [&](double dt) {
        SimSettings st;
        st.duration_s = 10.0;
        st.step_s = dt;
        return simulate(model, {}, sc, st, cmd).samples.back();
      };
      const Sample ref = end_of(0.000125);
      fmt::print("| {} | {} |", to_string(model), to_string(s));
      for (double dt : steps) {
        const Sample e = end_of(dt);
        fmt::print(" {:.2f} mm |", 1e3 * std::hypot(e.x_m - ref.x_m, e.y_m - ref.y_m));
      }
      fmt::print("\n");
    }
  }
}
