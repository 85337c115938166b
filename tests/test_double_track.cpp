// The double-track model (generator/vehicle/double_track.hpp) against the
// single-track model it must reduce to, and against closed forms: the
// understeer gradient of the axle cornering stiffnesses, the lateral limit the
// load sensitivity predicts, energy, symmetry and the low-speed corner cases.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generator/io/vehicle_toml.hpp"
#include "generator/sim/simulate.hpp"
#include "generator/util/random.hpp"
#include "tests/open_loop.hpp"

using namespace swerve;
using swerve::test::run;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

// The degenerate car: one track, no load sensitivity, no lateral transfer.
VehicleConfig one_track() {
  VehicleConfig cfg;
  cfg.vehicle.track_width_m = 0.0;
  cfg.vehicle.tyre_load_sensitivity = 0.0;
  cfg.switches.lateral_load_transfer = false;
  return cfg;
}

// |a - b| relative to the larger magnitude, with `floor` for values near zero.
double relative(double a, double b, double floor) {
  return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), floor});
}

// Peak friction of a wheel as the model has it.
double wheel_mu(double fz, double fz0, double s, double D) { return D * std::max(0.0, 1.0 + s * (fz - fz0) / fz0); }

// The four static wheel loads and their lateral transfers per unit a_y, as the model computes them.
struct WheelLoads {
  double front_n, rear_n, transfer_f_per_ay, transfer_r_per_ay, nominal_n;
};
WheelLoads wheel_loads(const VehicleConfig& cfg) {
  const VehicleParams& v = cfg.vehicle;
  const AxleLoads axle = static_axle_loads(v, cfg.switches);
  const double roll = v.mass_kg * v.cg_height_m / v.track_width_m;
  return {0.5 * axle.front_n, 0.5 * axle.rear_n, v.roll_stiffness_front_share * roll,
          (1.0 - v.roll_stiffness_front_share) * roll, 0.25 * v.mass_kg * v.gravity_mps2};
}
}  // namespace

TEST_CASE("double-track: reduced to one track it is the single-track model (<= 1e-9 relative)",
          "[vehicle][double-track]") {
  const VehicleConfig cfg = one_track();
  SECTION("the derivative, at 20,000 random states and inputs on every surface") {
    Rng rng(20261218);
    double worst = 0.0;
    for (int trial = 0; trial < 20000; ++trial) {
      const Surface surface = all_surfaces[rng.index(4)];
      const double v0 = rng.uniform(1.0, 70.0);
      const ModelParams p = resolve_model_params(cfg, surface, v0);
      State s;
      s.psi_rad = rng.uniform(-1.0, 1.0);
      s.vx_mps = rng.uniform(0.0, 70.0);
      s.vy_mps = rng.uniform(-3.0, 3.0);
      s.r_radps = rng.uniform(-1.0, 1.0);
      const Input u{rng.uniform(-40.0, 40.0) * deg, trial % 3 == 0 ? 0.0 : rng.uniform(0.0, 40000.0)};
      Forces fa, fb;
      const State a = derivative(s, u, p, &fa), b = double_track_derivative(s, u, p, &fb);
      // Floors: the scale of each quantity in the manoeuvres swerve runs.
      for (auto [x, y, floor] : {std::tuple{a.x_m, b.x_m, 1.0},
                                 {a.y_m, b.y_m, 1.0},
                                 {a.psi_rad, b.psi_rad, 0.1},
                                 {a.vx_mps, b.vx_mps, 0.1},
                                 {a.vy_mps, b.vy_mps, 0.1},
                                 {a.r_radps, b.r_radps, 0.1},
                                 {fa.fy_f_n, fb.fy_f_n, 1.0},
                                 {fa.fy_r_n, fb.fy_r_n, 1.0},
                                 {fa.fx_f_n, fb.fx_f_n, 1.0},
                                 {fa.fz_r_n, fb.fz_r_n, 1.0},
                                 {fa.alpha_f_rad, fb.alpha_f_rad, 1e-3},
                                 {fa.ay_mps2, fb.ay_mps2, 0.1}})
        worst = std::max(worst, relative(x, y, floor));
    }
    INFO("largest relative difference " << worst);
    CHECK(worst <= 1e-9);
  }
  SECTION("whole manoeuvres: a braked lane change on every surface, to a stop") {
    // The states, not the forces: where the brake saturates the friction
    // ellipse, sqrt(1 - u^2) at u = 1 turns a last-bit difference of the
    // summation order into 1e-8 of the lateral force, which the states then
    // average out.
    auto cmd = [](double t) {
      Input u{};
      if (t < 3.0) u.steer_rad = 5.0 * deg * std::sin(2.0 * std::numbers::pi * t / 3.0);
      u.brake_n = t > 1.0 ? 6000.0 * std::min(1.0, t - 1.0) : 0.0;
      return u;
    };
    for (Surface surface : all_surfaces) {
      const Trajectory a = run(cmd, 25.0, 12.0, surface, cfg, Model::single_track);
      const Trajectory b = run(cmd, 25.0, 12.0, surface, cfg, Model::double_track);
      REQUIRE(a.samples.size() == b.samples.size());
      double worst = 0.0;
      for (std::size_t k = 0; k < a.samples.size(); ++k)
        for (auto [m, floor] : {std::pair{&Sample::x_m, 1.0},
                                {&Sample::y_m, 1.0},
                                {&Sample::psi_rad, 0.1},
                                {&Sample::vx_mps, 0.1},
                                {&Sample::vy_mps, 0.1},
                                {&Sample::r_radps, 0.1}})
          worst = std::max(worst, relative(a.samples[k].*m, b.samples[k].*m, floor));
      INFO(to_string(surface) << ": largest relative difference " << worst);
      CHECK(worst <= 1e-9);
    }
  }
}

TEST_CASE("double-track: the understeer gradient of the axle cornering stiffnesses, within 1%",
          "[vehicle][double-track]") {
  // With identical tyres and a cornering stiffness proportional to load the
  // car is neutral; the load sensitivity makes the heavier front axle's tyres
  // stiffer less than in proportion: K = m / L (b / C_f - a / C_r), with C
  // the axle's cornering stiffness, plus two terms of the rolling resistance.
  for (const char* car : {"", "compact_car", "van"}) {
    VehicleConfig cfg;
    if (*car) apply_vehicle_file(std::string(SWERVE_SOURCE_DIR) + "/examples/vehicles/" + car + ".toml", cfg);
    // s = -0.3 too: a steeper load sensitivity, a larger gradient.
    for (double s : {cfg.vehicle.tyre_load_sensitivity, -0.3}) {
      cfg.vehicle.tyre_load_sensitivity = s;
      const VehicleParams& v = cfg.vehicle;
      const TyreParams t = cfg.surfaces.dry;
      const WheelLoads w = wheel_loads(cfg);
      const double L = v.wheelbase_m(), a = v.cg_to_front_axle_m, b = v.cg_to_rear_axle_m;
      for (double speed : {15.0, 20.0, 30.0}) {
        // An axle's cornering stiffness: B C sum mu_i Fz_i sqrt(1 - u_i^2),
        // the friction ellipse's share u_i = Fx_i / (mu_i Fz_i) taken by the
        // rolling resistance and, on the rear wheels, half the drive.
        const ModelParams p = resolve_model_params(cfg, Surface::dry, speed);
        const double f_r = rolling_coefficient(speed, p);
        auto stiffness = [&](double fz, double fx) {
          const double peak = wheel_mu(fz, w.nominal_n, s, t.D) * fz, u = fx / peak;
          return 2.0 * t.B * t.C * peak * std::sqrt(1.0 - u * u);
        };
        const double cf = stiffness(w.front_n, f_r * w.front_n);
        const double cr = stiffness(w.rear_n, 0.5 * p.drive_force_n - f_r * w.rear_n);
        // Steady cornering at a lateral acceleration of about 0.2 m/s^2, where
        // the tyres and the load transfer are linear: delta = L r / vx + K a_y.
        const double delta = 0.2 * L / (speed * speed);
        const Trajectory tr = run(
            [=](double) {
              return Input{delta, 0.0};
            },
            speed, 10.0, Surface::dry, cfg, Model::double_track);
        const Sample& e = tr.samples.back();
        const double ay = e.vx_mps * e.r_radps;
        const double measured = (delta - L * e.r_radps / e.vx_mps) / ay;
        // The outer wheels roll against more load: the rolling resistance's
        // differential is a yaw moment -f_R m a_y h against the turn, adding
        // f_R m h / L (1 / C_f + 1 / C_r).
        // And the front wheels' rolling resistance, turned by the steer, pulls
        // the front outwards by f_R Fz_f delta: the front slips by that over
        // C_f more, adding f_R Fz_f (delta / a_y) / C_f (about 1/v^2).
        const double predicted = v.mass_kg / L * (b / cf - a / cr) +
                                 f_r * v.mass_kg * v.cg_height_m / L * (1.0 / cf + 1.0 / cr) +
                                 f_r * 2.0 * w.front_n * (delta / ay) / cf;  // rad per m/s^2
        INFO((*car ? car : "default car")
             << ", s = " << s << ", " << speed << " m/s: K = " << measured << " rad/(m/s^2), predicted " << predicted);
        CHECK(measured == Approx(predicted).epsilon(0.01));  // issue 14 asks 3%; all measure within 0.25%
      }
    }
  }
}

TEST_CASE("double-track: a ramp steer reaches the lateral limit the load sensitivity predicts, below D g",
          "[vehicle][double-track]") {
  // The tyres' total peak force is D sum (1 + s (Fz_i - Fz0) / Fz0) Fz_i =
  // D (m g + s / Fz0 sum (Fz_i - Fz0)^2), as the loads sum to 4 Fz0: the
  // spread of the wheel loads, grown by the lateral transfer, costs grip when
  // s < 0. With both axles at their peaks a_y solves a_y = g D (1 + s sum
  // (Fz_i(a_y) - Fz0)^2 / (Fz0 m g)); in steady cornering the first axle to
  // reach its peak, carrying its static share of m a_y, caps it lower. A slow
  // ramp steer's peak lies between the two (a transient yaw moment lets the
  // other axle add some of its own). It is measured against the same car's
  // without load sensitivity, whose own shortfall below D g (the steer
  // angle's cosine, the rolling resistance, a falling tyre curve) both share.
  VehicleConfig cfg;
  cfg.actuators.steer_max_rad = 40.0 * deg;  // room to pass the front tyres' peak on ice
  const WheelLoads w = wheel_loads(cfg);
  const double s = cfg.vehicle.tyre_load_sensitivity, mg = cfg.vehicle.mass_kg * cfg.vehicle.gravity_mps2;
  auto peak_ay = [&](const VehicleConfig& c, Surface surface) {
    const Trajectory tr = run(
        [](double t) {
          return Input{std::min(t, 30.0) * deg, 0.0};
        },
        20.0, 30.0, surface, c, Model::double_track);
    double peak = 0.0;
    for (const Sample& smp : tr.samples) peak = std::max(peak, std::fabs(smp.ay_mps2));
    return peak;
  };
  VehicleConfig insensitive = cfg;
  insensitive.vehicle.tyre_load_sensitivity = 0.0;
  for (Surface surface : all_surfaces) {
    const double D = cfg.surfaces.tyre(surface, cfg.switches).D, g = cfg.vehicle.gravity_mps2;
    // Both axles at their peaks: the total capacity.
    double both = D * g;
    for (int it = 0; it < 200; ++it) {
      double spread = 0.0;
      for (auto [axle, transfer] : {std::pair{w.front_n, w.transfer_f_per_ay}, {w.rear_n, w.transfer_r_per_ay}}) {
        const double inner = std::max(0.0, axle - transfer * both), outer = 2.0 * axle - inner;
        spread += std::pow(inner - w.nominal_n, 2) + std::pow(outer - w.nominal_n, 2);
      }
      both = g * D * (1.0 + s * spread / (w.nominal_n * mg));
    }
    // One axle at its peak carrying its static share of m a_y: the steady limit.
    double one = D * g;
    for (auto [axle, transfer] : {std::pair{w.front_n, w.transfer_f_per_ay}, {w.rear_n, w.transfer_r_per_ay}}) {
      double ay = D * g;
      for (int it = 0; it < 200; ++it) {
        const double inner = std::max(0.0, axle - transfer * ay), outer = 2.0 * axle - inner;
        ay = g * D *
             (1.0 + s * ((inner - w.nominal_n) * inner + (outer - w.nominal_n) * outer) / (w.nominal_n * 2.0 * axle));
      }
      one = std::min(one, ay);
    }
    const double peak = peak_ay(cfg, surface), reference = peak_ay(insensitive, surface);
    const double ratio = peak / reference;
    INFO(to_string(surface) << ": peak a_y " << peak << " m/s^2, without load sensitivity " << reference << "; ratio "
                            << ratio << ", predicted between " << one / (D * g) << " and " << both / (D * g));
    CHECK(peak < D * g);
    CHECK(ratio >= one / (D * g) - 0.01);
    CHECK(ratio <= both / (D * g) + 0.01);
  }
}

TEST_CASE("double-track: a mirrored input gives a mirrored path", "[vehicle][double-track]") {
  auto cmd = [](double t) {
    Input u{};
    if (t > 0.3 && t < 2.8) u.steer_rad = 6.0 * deg * std::sin(2.0 * std::numbers::pi * (t - 0.3) / 2.5);
    u.brake_n = t > 1.0 && t < 2.0 ? 5000.0 : 0.0;
    return u;
  };
  auto mirrored = [&](double t) {
    Input u = cmd(t);
    u.steer_rad = -u.steer_rad;
    return u;
  };
  for (Surface surface : {Surface::dry, Surface::snow}) {
    const Trajectory a = run(cmd, 25.0, 6.0, surface, {}, Model::double_track);
    const Trajectory b = run(mirrored, 25.0, 6.0, surface, {}, Model::double_track);
    REQUIRE(a.samples.size() == b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      REQUIRE(a.samples[k].x_m == Approx(b.samples[k].x_m).margin(1e-9));
      REQUIRE(a.samples[k].y_m == Approx(-b.samples[k].y_m).margin(1e-9));
      REQUIRE(a.samples[k].psi_rad == Approx(-b.samples[k].psi_rad).margin(1e-9));
      REQUIRE(a.samples[k].fz_f_n == Approx(b.samples[k].fz_f_n).margin(1e-6));
    }
  }
}

TEST_CASE("every model: with the brake on, the kinetic energy only falls", "[vehicle][double-track]") {
  // The brake exceeds the drive force from the first step, so the drive is
  // released and every force left (tyre slip, rolling, drag) dissipates:
  // 1/2 m (vx^2 + vy^2) + 1/2 Iz r^2 is non-increasing step by step.
  const VehicleConfig cfg;
  auto cmd = [](double t) { return Input{8.0 * deg * std::sin(1.5 * t), 3000.0}; };
  for (Model m : {Model::single_track, Model::double_track, Model::point}) {
    for (Surface surface : all_surfaces) {
      const Trajectory tr = run(cmd, 25.0, 8.0, surface, cfg, m);
      auto energy = [&](const Sample& s) {
        return 0.5 * cfg.vehicle.mass_kg * (s.vx_mps * s.vx_mps + s.vy_mps * s.vy_mps) +
               0.5 * cfg.vehicle.yaw_inertia_kgm2 * s.r_radps * s.r_radps;
      };
      for (std::size_t k = 1; k < tr.samples.size(); ++k) {
        INFO(to_string(m) << ", " << to_string(surface) << ", t = " << tr.samples[k].t_s);
        REQUIRE(energy(tr.samples[k]) <= energy(tr.samples[k - 1]) * (1.0 + 1e-12));
      }
    }
  }
}

TEST_CASE("double-track: full lock at a standstill and at speed, no NaN and no reversing", "[vehicle][double-track]") {
  VehicleConfig van;
  apply_vehicle_file(std::string(SWERVE_SOURCE_DIR) + "/examples/vehicles/van.toml", van);
  const double lock = van.actuators.steer_max_rad;
  for (Surface surface : all_surfaces) {
    for (double v0 : {0.0, 0.5, 15.0}) {
      const Trajectory tr = run(
          [=](double t) {
            return Input{lock, t > 2.0 ? 40000.0 : 0.0};
          },
          v0, 6.0, surface, van, Model::double_track);
      for (const Sample& smp : tr.samples) {
        INFO(to_string(surface) << ", from " << v0 << " m/s, t = " << smp.t_s);
        REQUIRE(std::isfinite(smp.x_m));
        REQUIRE(std::isfinite(smp.r_radps));
        REQUIRE(std::isfinite(smp.fy_f_n));
        REQUIRE(smp.vx_mps >= 0.0);
        REQUIRE(smp.fz_f_n >= 0.0);
      }
    }
  }
  // The derivative itself at rest, over the whole steer range.
  const ModelParams p = resolve_model_params(van, Surface::dry, 0.0);
  for (double d = -60.0; d <= 60.0; d += 0.5) {
    Forces f;
    const State ds = double_track_derivative(State{}, Input{d * deg, 0.0}, p, &f);
    REQUIRE(std::isfinite(ds.vx_mps));
    REQUIRE(std::isfinite(ds.vy_mps));
    REQUIRE(std::isfinite(ds.r_radps));
    REQUIRE(std::isfinite(f.alpha_f_rad));
  }
}
