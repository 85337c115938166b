// Physics of the vehicle models: the thesis's chapter-2 validation manoeuvres
// plus the checks it lacked (closed-form braking, linear bicycle yaw rate,
// mirror symmetry, step convergence, robustness).
#include <catch2/catch.hpp>

#include <filesystem>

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

Input none(double) { return {}; }

// Full braking with both axles at their caps: the brake plus rolling
// resistance transmit D m g in total whatever the load transfer, and drag
// adds k v^2: d = m / (2k) ln(1 + k v0^2 / (m D g)).
double closed_form_stop_m(const VehicleConfig& cfg, Surface s, double v0) {
  const VehicleParams& v = cfg.vehicle;
  const double k = 0.5 * v.air_density_kgpm3 * v.frontal_area_m2 * v.drag_coefficient;
  const double D = cfg.surfaces.tyre(s, cfg.switches).D;
  return v.mass_kg / (2.0 * k) * std::log1p(k * v0 * v0 / (v.mass_kg * D * v.gravity_mps2));
}

// The linear bicycle model's steady yaw rate at speed vx and road-wheel angle
// delta, from the axles' cornering stiffnesses B C D Fz on dry.
double linear_yaw_rate_radps(const VehicleConfig& cfg, double vx, double delta) {
  const VehicleParams& v = cfg.vehicle;
  const TyreParams t = cfg.surfaces.dry;
  const AxleLoads loads = static_axle_loads(v, cfg.switches);
  const double cf = t.B * t.C * t.D * loads.front_n, cr = t.B * t.C * t.D * loads.rear_n;
  const double L = v.wheelbase_m(), a = v.cg_to_front_axle_m, b = v.cg_to_rear_axle_m;
  const double understeer = v.mass_kg / L * (b / cf - a / cr);
  return vx * delta / (L + understeer * vx * vx);
}

// A smooth lane change: one full sine period of steer.
std::function<Input(double)> lane_change(double amplitude_rad, double start_s, double period_s) {
  return [=](double t) {
    if (t < start_s || t > start_s + period_s) return Input{};
    return Input{amplitude_rad * std::sin(2.0 * std::numbers::pi * (t - start_s) / period_s), 0.0};
  };
}
}  // namespace

TEST_CASE("no input: straight ahead at constant speed", "[vehicle]") {
  for (Model m : {Model::single_track, Model::double_track, Model::point}) {
    const Trajectory tr = run(none, 20.0, 10.0, Surface::dry, {}, m);
    const Sample& end = tr.samples.back();
    CHECK(end.y_m == Approx(0.0).margin(1e-12));
    CHECK(end.psi_rad == Approx(0.0).margin(1e-12));
    CHECK(end.vx_mps == Approx(20.0).epsilon(1e-9));
    CHECK(end.x_m == Approx(200.0).epsilon(1e-9));
  }
}

TEST_CASE("1000 N brake for 5 s: speed falls, then holds", "[vehicle]") {
  const double v0 = 50.0 / 3.6;
  auto brake = [](double t) { return Input{0.0, t <= 5.0 ? 1000.0 : 0.0}; };
  const Trajectory tr = run(brake, v0, 10.0);
  const VehicleParams v;
  auto at = [&](double t) { return tr.samples[static_cast<std::size_t>(std::lround(t / 0.01))]; };
  // While braking the drive is released: deceleration = (brake + rolling + aero) / m.
  const double f_roll = v.mass_kg * v.gravity_mps2 * 0.0100;
  const double expected_drop = 5.0 * (1000.0 + f_roll + 60.0) / v.mass_kg;
  CHECK(v0 - at(5.0).vx_mps == Approx(expected_drop).epsilon(0.03));
  for (double t = 0.5; t <= 5.0; t += 0.5) CHECK(at(t).vx_mps < at(t - 0.5).vx_mps);
  // Released, the speed holds within 1%: the drive force that held v0 exceeds
  // the drag at the lower speed by only ~30 N.
  CHECK(std::fabs(at(10.0).vx_mps - at(5.5).vx_mps) < 0.01 * at(5.5).vx_mps);
  CHECK(at(10.0).y_m == Approx(0.0).margin(1e-12));

  // The thesis's variant never releases the drive: the brake alone decelerates.
  VehicleConfig thesis;
  thesis.switches = ModelSwitches::thesis();
  const Trajectory tt = run(brake, v0, 10.0, Surface::dry, thesis);
  const double drop = v0 - tt.samples[500].vx_mps;
  CHECK(drop == Approx(5.0 * 1000.0 / v.mass_kg).epsilon(0.02));
}

TEST_CASE("constant steer: the path curves; at 15 degrees the car slides and its yaw rate settles", "[vehicle]") {
  SECTION("small angle curves smoothly") {
    const Trajectory tr = run([](double) { return Input{2.0 * deg, 0.0}; }, 15.0, 6.0);
    double last_psi = -1.0;
    for (std::size_t k = 50; k < tr.samples.size(); k += 50) {
      CHECK(tr.samples[k].psi_rad > last_psi);
      last_psi = tr.samples[k].psi_rad;
    }
    CHECK(tr.samples.back().y_m > 5.0);
    CHECK(std::fabs(tr.samples.back().beta_rad) < 2.0 * deg);
  }
  SECTION("large angle at speed: the car slides, then corners at the friction limit") {
    const Trajectory tr = run([](double) { return Input{15.0 * deg, 0.0}; }, 25.0, 8.0);
    double peak_beta = 0.0, peak_alpha_f = 0.0;
    for (const Sample& s : tr.samples) {
      peak_beta = std::max(peak_beta, std::fabs(s.beta_rad));
      peak_alpha_f = std::max(peak_alpha_f, std::fabs(s.alpha_f_rad));
    }
    CHECK(peak_beta > 5.0 * deg);  // a slide, not a curve
    CHECK(peak_alpha_f > 0.2);     // beyond the peak of the dry magic formula (B alpha ~ 2)
    // Over the last two seconds the lateral acceleration holds near D g and the
    // heading rate settles onto its steady value a_y / v_x (the car slows as the
    // steered front wheels drag, so the rate itself creeps up with 1/v).
    for (std::size_t k = tr.samples.size() - 200; k < tr.samples.size(); ++k) {
      const Sample& s = tr.samples[k];
      CHECK(std::fabs(s.ay_mps2) > 0.88 * 9.81);
      CHECK(std::fabs(s.ay_mps2) < 1.0 * 9.81);
      CHECK(s.r_radps == Approx(s.ay_mps2 / s.vx_mps).epsilon(0.06));
    }
  }
}

TEST_CASE("steer and return: heading settles at a new constant", "[vehicle]") {
  auto cmd = [](double t) { return Input{t < 1.0 ? 3.0 * deg : 0.0, 0.0}; };
  const Trajectory tr = run(cmd, 20.0, 6.0);
  const Sample& end = tr.samples.back();
  CHECK(std::fabs(end.r_radps) < 1e-3);
  CHECK(end.psi_rad > 0.05);
  CHECK(std::fabs(end.vy_mps) < 1e-3);
}

TEST_CASE("steer one way then the other: a lane change ends nearly straight", "[vehicle]") {
  const Trajectory tr = run(lane_change(2.0 * deg, 0.5, 3.0), 20.0, 6.0);
  double peak_psi = 0.0;
  for (const Sample& s : tr.samples) peak_psi = std::max(peak_psi, std::fabs(s.psi_rad));
  const Sample& end = tr.samples.back();
  CHECK(end.y_m > 1.0);
  CHECK(std::fabs(end.psi_rad) < 0.25 * peak_psi);
}

TEST_CASE("full braking distance matches the closed form on every surface", "[vehicle]") {
  const VehicleConfig cfg;
  const VehicleParams& v = cfg.vehicle;
  for (Surface s : all_surfaces) {
    for (double kmh : {30.0, 80.0, 130.0}) {
      const double v0 = kmh / 3.6, D = cfg.surfaces.tyre(s, cfg.switches).D;
      const double expected = closed_form_stop_m(cfg, s, v0);
      const double duration = 1.5 * v0 / (D * v.gravity_mps2) + 1.0;
      const Trajectory tr = run([](double) { return Input{0.0, 1e9}; }, v0, duration, s);
      INFO(to_string(s) << " " << kmh << " km/h");
      REQUIRE(tr.stopped);
      for (const Sample& smp : tr.samples) REQUIRE(smp.vx_mps >= 0.0);
      CHECK(tr.samples.back().x_m == Approx(expected).epsilon(0.02));
    }
  }
}

TEST_CASE("actuator lags: a pre-filter on the command, costing at most a delay of tau", "[vehicle]") {
  // The lags act before the car: braking through a lagged brake is braking
  // through an ideal one fed the lagged command. A first-order build-up
  // withholds as much force as a pure delay of tau before saturation and less
  // after it, so it costs between 0 and v0 tau of stopping distance.
  for (Surface s : {Surface::dry, Surface::wet, Surface::snow}) {
    for (double tau : {0.1, 0.3}) {
      VehicleConfig lagged;
      lagged.actuators.brake_time_constant_s = tau;
      const double v0 = 90.0 / 3.6, D = lagged.surfaces.tyre(s, lagged.switches).D;
      const double duration = 1.5 * v0 / (D * lagged.vehicle.gravity_mps2) + 2.0;
      const double cap = resolved_brake_max_n(lagged.actuators, lagged.vehicle, lagged.switches, D);
      const Trajectory ideal = run([](double) { return Input{0.0, 1e9}; }, v0, duration, s);
      const Trajectory slow = run([](double) { return Input{0.0, 1e9}; }, v0, duration, s, lagged);
      const Trajectory filtered = run(
          [&](double t) {
            return Input{0.0, cap * (1.0 - std::exp(-t / tau))};
          },
          v0, duration, s);
      INFO(to_string(s) << ", tau " << tau << " s");
      REQUIRE(slow.stopped);
      REQUIRE(slow.samples.size() == filtered.samples.size());
      for (std::size_t k = 0; k < slow.samples.size(); k += 50) {
        REQUIRE(slow.samples[k].x_m == Approx(filtered.samples[k].x_m).margin(1e-9));
        REQUIRE(slow.samples[k].brake_n == Approx(filtered.samples[k].brake_n).margin(1e-6));
      }
      const double lost = slow.samples.back().x_m - ideal.samples.back().x_m;
      CHECK(lost > 0.2 * v0 * tau);
      CHECK(lost <= v0 * tau);
    }
  }
}

TEST_CASE("the example vehicles load and obey the closed forms", "[vehicle]") {
  // examples/vehicles/: other cars with published parameters. Each must be a
  // valid file, brake to the closed-form distance and turn at the linear
  // bicycle model's steady yaw rate, like the default car.
  std::size_t n = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(SWERVE_SOURCE_DIR) / "examples/vehicles")) {
    if (entry.path().extension() != ".toml") continue;
    ++n;
    const VehicleConfig cfg = load_vehicle_file(entry.path().string());
    const VehicleParams& v = cfg.vehicle;
    INFO(entry.path().filename().string());
    CHECK(v.mass_kg != VehicleConfig{}.vehicle.mass_kg);  // really another car
    const double v0 = 80.0 / 3.6, D = cfg.surfaces.dry.D;
    const Trajectory stop = run(
        [](double) {
          return Input{0.0, 1e9};
        },
        v0, 1.5 * v0 / (D * v.gravity_mps2) + 1.0, Surface::dry, cfg);
    REQUIRE(stop.stopped);
    CHECK(stop.samples.back().x_m == Approx(closed_form_stop_m(cfg, Surface::dry, v0)).epsilon(0.02));
    const double delta = 0.3 * deg;
    const Trajectory turn = run([=](double) { return Input{delta, 0.0}; }, 20.0, 8.0, Surface::dry, cfg);
    const Sample& end = turn.samples.back();
    CHECK(end.r_radps == Approx(linear_yaw_rate_radps(cfg, end.vx_mps, delta)).epsilon(0.02));
  }
  CHECK(n >= 2);
}

TEST_CASE("small-angle steady yaw rate matches the linear bicycle model", "[vehicle]") {
  for (bool corrected : {true, false}) {
    VehicleConfig cfg;
    cfg.switches.corrected_static_loads = corrected;
    const double delta = 0.3 * deg;
    for (double speed : {10.0, 20.0, 30.0}) {
      const Trajectory tr = run([=](double) { return Input{delta, 0.0}; }, speed, 8.0, Surface::dry, cfg);
      const Sample& end = tr.samples.back();
      const double expected = linear_yaw_rate_radps(cfg, end.vx_mps, delta);
      INFO("corrected loads " << corrected << ", " << speed << " m/s");
      CHECK(end.r_radps == Approx(expected).epsilon(0.02));
    }
  }
}

TEST_CASE("point model: small-angle lateral acceleration v^2 delta / L, saturating at D g", "[vehicle]") {
  const VehicleConfig cfg;
  const double L = cfg.vehicle.wheelbase_m();
  const Trajectory small = run(
      [](double) {
        return Input{0.5 * deg, 0.0};
      },
      20.0, 2.0, Surface::dry, cfg, Model::point);
  const Sample& e = small.samples.back();
  CHECK(e.ay_mps2 == Approx(e.vx_mps * e.vx_mps * 0.5 * deg / L).epsilon(1e-6));
  const Trajectory big = run(
      [](double) {
        return Input{15.0 * deg, 0.0};
      },
      30.0, 2.0, Surface::snow, cfg, Model::point);
  CHECK(std::fabs(big.samples.back().ay_mps2) <= 0.3 * 9.81 * (1.0 + 1e-9));
  CHECK(std::fabs(big.samples.back().ay_mps2) == Approx(0.3 * 9.81).epsilon(0.01));
}

TEST_CASE("a mirrored steer input gives a mirrored path", "[vehicle]") {
  auto cmd = lane_change(4.0 * deg, 0.3, 2.5);
  auto mirrored = [&](double t) {
    Input u = cmd(t);
    u.steer_rad = -u.steer_rad;
    u.brake_n = t > 1.0 && t < 2.0 ? 3000.0 : 0.0;
    return u;
  };
  auto braked = [&](double t) {
    Input u = cmd(t);
    u.brake_n = t > 1.0 && t < 2.0 ? 3000.0 : 0.0;
    return u;
  };
  for (Model m : {Model::single_track, Model::double_track, Model::point}) {
    const Trajectory a = run(braked, 25.0, 6.0, Surface::wet, {}, m);
    const Trajectory b = run(mirrored, 25.0, 6.0, Surface::wet, {}, m);
    REQUIRE(a.samples.size() == b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      REQUIRE(a.samples[k].x_m == Approx(b.samples[k].x_m).margin(1e-9));
      REQUIRE(a.samples[k].y_m == Approx(-b.samples[k].y_m).margin(1e-9));
      REQUIRE(a.samples[k].psi_rad == Approx(-b.samples[k].psi_rad).margin(1e-9));
      REQUIRE(a.samples[k].r_radps == Approx(-b.samples[k].r_radps).margin(1e-9));
    }
  }
}

TEST_CASE("halving the default step moves the end of a 10 s manoeuvre by under 1 mm", "[vehicle]") {
  // Smooth inputs, like the optimiser's splines and ramps: a step input would
  // make any fixed-step scheme first order in its timing.
  auto cmd = [](double t) {
    Input u = lane_change(6.0 * deg, 0.5, 2.0)(t);
    if (t > 3.0 && t < 6.0) u.brake_n = 4000.0 * (1.0 - std::cos(2.0 * std::numbers::pi * (t - 3.0) / 3.0));
    return u;
  };
  for (Model m : {Model::single_track, Model::double_track}) {
    for (Surface s : all_surfaces) {
      const Trajectory a = run(cmd, 30.0, 10.0, s, {}, m, default_step_s);
      const Trajectory b = run(cmd, 30.0, 10.0, s, {}, m, 0.5 * default_step_s);
      const double moved =
          std::hypot(a.samples.back().x_m - b.samples.back().x_m, a.samples.back().y_m - b.samples.back().y_m);
      INFO(to_string(m) << ", " << to_string(s) << ": end moved " << moved << " m");
      CHECK(moved < 1e-3);
    }
  }
}

TEST_CASE("braking to a standstill while steering: no NaN, no reversing, a clean stop", "[vehicle]") {
  for (Model m : {Model::single_track, Model::double_track, Model::point}) {
    for (Surface s : all_surfaces) {
      auto cmd = [](double t) { return Input{10.0 * deg * std::sin(t), 30000.0}; };
      const Trajectory tr = run(cmd, 8.0, 15.0, s, {}, m);
      REQUIRE(tr.stopped);
      for (const Sample& smp : tr.samples) {
        REQUIRE(std::isfinite(smp.x_m));
        REQUIRE(std::isfinite(smp.y_m));
        REQUIRE(std::isfinite(smp.r_radps));
        REQUIRE(smp.vx_mps >= 0.0);
      }
      const Sample& end = tr.samples.back();
      CHECK(end.vx_mps == 0.0);
      CHECK(end.r_radps == 0.0);
    }
  }
}

TEST_CASE("10,000 random smooth input profiles: no NaN or inf, no reversing", "[vehicle]") {
  Rng rng(20261214);
  const VehicleConfig cfg;
  int stops = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    // Sum of three random sines for steer, a random brake pulse, random speed and surface.
    double amp[3], freq[3], phase[3];
    for (int i = 0; i < 3; ++i) {
      amp[i] = rng.uniform(0.0, 12.0 * deg);
      freq[i] = rng.uniform(0.1, 2.0);
      phase[i] = rng.uniform(0.0, 6.3);
    }
    const double b_on = rng.uniform(0.0, 2.0), b_off = b_on + rng.uniform(0.0, 3.0), b = rng.uniform(0.0, 40000.0);
    auto cmd = [&](double t) {
      double s = 0.0;
      for (int i = 0; i < 3; ++i) s += amp[i] * std::sin(freq[i] * t + phase[i]);
      return Input{s, t > b_on && t < b_off ? b : 0.0};
    };
    const Surface surface = all_surfaces[rng.index(4)];
    const double speed = rng.uniform(1.0, 250.0) / 3.6;
    const Model model = trial % 5 == 0 ? Model::point : trial % 5 == 1 ? Model::double_track : Model::single_track;
    Scenario sc;
    sc.speed_mps = speed;
    sc.surface = surface;
    SimSettings st;
    st.duration_s = 3.0;
    st.step_s = 0.004;  // the coarsest step swerve integrates at (the optimiser's search step)
    st.output_interval_s = 0.1;
    const Trajectory tr = simulate(model, cfg, sc, st, cmd);
    stops += tr.stopped;
    for (const Sample& smp : tr.samples) {
      for (const SampleColumn& c : sample_columns) {
        if (c.obstacle_only) continue;
        if (!std::isfinite(smp.*c.member)) FAIL("trial " << trial << ": " << c.name << " not finite");
      }
      if (smp.vx_mps < 0.0) FAIL("trial " << trial << ": reversing");
    }
  }
  CHECK(stops > 100);  // the set includes many full stops, so the low-speed path is exercised
}
