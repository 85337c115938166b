// The numerics run of issue 9: random gene vectors (seeded) through the
// solver's own path -- repair and decode (both steer shapes), the SIMD batch
// runner at the search step with the actuator model, the MetricsAccumulator
// and assess() -- on both vehicle models and all four surfaces, counting
// everything that is not physically possible:
//   - NaN or inf in any state, command, applied input, a_y, metric or evaluation;
//   - a reversing car (forward speed vx < 0 at any step);
//   - |a_y| above the surface's friction limit D·g (the tyre forces cannot give more);
//   - energy from nowhere: the single-track car's kinetic energy
//     (translation and yaw) above its initial value plus the work the drive
//     force has done (tyres, brakes, rolling and air only take energy out);
//     for the point model, whose lateral force does no work and whose drive
//     only balances the resistance at V0, any speed above V0;
//   - applied steer or brake outside the actuator limits.
// Every --check-every'th batch is also run through ManoeuvreProblem::
// simulate_members (the solver's own entry point) and its metrics compared bit
// for bit with this program's, so the checked path is the solver's; and the
// first member of every --reference-every'th batch through the 1 ms scalar
// reference run (run_driver) with the same per-step checks.
//
//   bench_numerics [--vectors 1000000] [--seed 1] [--threads 2] [--check-every 64] [--reference-every 16]
//
// Deterministic: counts and worst values do not depend on the thread count.
// Exit status 1 if anything impossible was found.
#include <fmt/core.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "generator/manoeuvre/problem.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/sim/batch_runner.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/random.hpp"

using namespace swerve;

namespace {

// Members per batch: one case, one surface. 8 (one AVX2 register, as the bench
// was written) keeps each batch's random case and its findings what they were;
// the kernel streams them whatever its width.
constexpr std::size_t batch = 8;

// Counts of one kind of finding, with the first (lowest) batch it happened in.
struct Finding {
  std::uint64_t count = 0;
  std::uint64_t first_batch = std::numeric_limits<std::uint64_t>::max();
  void add(std::uint64_t b, std::uint64_t n = 1) {
    count += n;
    first_batch = std::min(first_batch, b);
  }
  void merge(const Finding& o) {
    count += o.count;
    first_batch = std::min(first_batch, o.first_batch);
  }
};

struct Tally {
  std::uint64_t runs = 0, steps = 0, reference_runs = 0, reference_steps = 0, cross_checked = 0;
  Finding nonfinite, reversing, ay_over_limit, energy_gain, actuator_out_of_range, metric_nonfinite,
      evaluation_nonfinite, cross_check_mismatch, decode_nonfinite;
  double worst_ay_ratio = 0.0;         // max |a_y| / (D g)
  double worst_overspeed_mps = 0.0;    // max (|v| - V0), single-track (yaw energy may turn into speed)
  double worst_point_overspeed = 0.0;  // max (|v| - V0) / V0, point model
  double worst_energy_gain = -1.0;     // max (E - E0 - W_drive) / (E0 + W_drive)
  double min_vx_mps = std::numeric_limits<double>::infinity();
  void merge(const Tally& o) {
    runs += o.runs, steps += o.steps, reference_runs += o.reference_runs, reference_steps += o.reference_steps;
    cross_checked += o.cross_checked;
    for (auto [a, b] : {std::pair{&nonfinite, &o.nonfinite},
                        {&reversing, &o.reversing},
                        {&ay_over_limit, &o.ay_over_limit},
                        {&energy_gain, &o.energy_gain},
                        {&actuator_out_of_range, &o.actuator_out_of_range},
                        {&metric_nonfinite, &o.metric_nonfinite},
                        {&evaluation_nonfinite, &o.evaluation_nonfinite},
                        {&cross_check_mismatch, &o.cross_check_mismatch},
                        {&decode_nonfinite, &o.decode_nonfinite}})
      a->merge(*b);
    worst_ay_ratio = std::max(worst_ay_ratio, o.worst_ay_ratio);
    worst_overspeed_mps = std::max(worst_overspeed_mps, o.worst_overspeed_mps);
    worst_point_overspeed = std::max(worst_point_overspeed, o.worst_point_overspeed);
    worst_energy_gain = std::max(worst_energy_gain, o.worst_energy_gain);
    min_vx_mps = std::min(min_vx_mps, o.min_vx_mps);
  }
};

// Tolerances: integration error, not physics. An a_y 0.1% over D·g, or 0.1%
// of the energy budget from nowhere, would already be a modelling error.
constexpr double ay_tolerance = 1e-3;
constexpr double energy_tolerance = 1e-3;
// The point model holds V0 at most: above it by a relative 1e-6 (8 ulps of the
// search's float lanes, which see the speed rounded to float) is energy from nowhere.
constexpr double point_overspeed_tolerance = 1e-6;

bool finite(const State& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.psi_rad) && std::isfinite(s.vx_mps) &&
         std::isfinite(s.vy_mps) && std::isfinite(s.r_radps);
}

// One run's energy budget: the drive's work so far, integrated step by step.
struct EnergyBudget {
  double drive_work_j = 0.0;
};

// The per-step checks, shared by the batch and the reference runs.
struct StepChecker {
  Model model;
  double v0_mps, ay_limit_mps2, steer_max_rad, brake_max_n;
  const ModelParams* params;
  double energy_j(const State& s) const {
    return 0.5 * params->mass_kg * (s.vx_mps * s.vx_mps + s.vy_mps * s.vy_mps) +
           0.5 * params->yaw_inertia_kgm2 * s.r_radps * s.r_radps;
  }
  // The drive force of the model (released as the brake comes on) times the forward speed, for dt.
  void add_drive_work(const State& s, const Input& applied, double dt_s, EnergyBudget& e) const {
    const double drive =
        params->switches.drive_release ? std::max(0.0, params->drive_force_n - applied.brake_n) : params->drive_force_n;
    e.drive_work_j += drive * s.vx_mps * dt_s;
  }
  void check(std::uint64_t b, const State& s, const Input& applied, double ay, bool ay_known, const EnergyBudget& e,
             Tally& t) const {
    if (!finite(s) || !std::isfinite(applied.steer_rad) || !std::isfinite(applied.brake_n) ||
        (ay_known && !std::isfinite(ay))) {
      t.nonfinite.add(b);
      return;
    }
    t.min_vx_mps = std::min(t.min_vx_mps, s.vx_mps);
    if (s.vx_mps < 0.0) t.reversing.add(b);
    if (ay_known) {
      const double ratio = std::fabs(ay) / ay_limit_mps2;
      t.worst_ay_ratio = std::max(t.worst_ay_ratio, ratio);
      if (ratio > 1.0 + ay_tolerance) t.ay_over_limit.add(b);
    }
    const double over = std::hypot(s.vx_mps, s.vy_mps) - v0_mps;
    if (model == Model::point) {
      t.worst_point_overspeed = std::max(t.worst_point_overspeed, over / v0_mps);
      if (over > point_overspeed_tolerance * v0_mps) t.energy_gain.add(b);
    } else {
      t.worst_overspeed_mps = std::max(t.worst_overspeed_mps, over);
      const double e0 = 0.5 * params->mass_kg * v0_mps * v0_mps, budget = e0 + e.drive_work_j;
      const double gain = (energy_j(s) - budget) / budget;
      t.worst_energy_gain = std::max(t.worst_energy_gain, gain);
      if (gain > energy_tolerance) t.energy_gain.add(b);
    }
    if (std::fabs(applied.steer_rad) > steer_max_rad * (1.0 + 1e-12) || applied.brake_n < 0.0 ||
        applied.brake_n > brake_max_n * (1.0 + 1e-12))
      t.actuator_out_of_range.add(b);
  }
};

// The solver's search client (manoeuvre/problem.cpp) without the early cut,
// plus the checks at every step.
struct CheckingClient {
  std::span<const Manoeuvre> manoeuvres;
  std::span<MetricsAccumulator> metrics;
  double step_s;
  const StepChecker& checker;
  std::uint64_t batch_index;
  Tally& tally;
  std::vector<EnergyBudget> energy;

  Input command(std::size_t i, double t) {
    const Input wish{manoeuvres[i].steer_rad(t), manoeuvres[i].brake_n(t)};
    if (!std::isfinite(wish.steer_rad) || !std::isfinite(wish.brake_n)) tally.decode_nonfinite.add(batch_index);
    return wish;
  }
  bool observe(std::size_t i, const LaneSample& s) {
    ++tally.steps;
    checker.check(batch_index, s.state, s.applied, s.ay_mps2, true, energy[i], tally);
    checker.add_drive_work(s.state, s.applied, step_s, energy[i]);
    metrics[i].add(s.t_s, s.state, s.ay_mps2, step_s);
    return !(s.stopped && metrics[i].rest_is_static(s.t_s, s.state));
  }
  void finish(std::size_t i, const LaneSample& s) {
    checker.check(batch_index, s.state, s.applied, 0.0, false, energy[i], tally);
    metrics[i].finish(s.t_s, s.state, s.stopped);
  }
};

bool metrics_finite(const RunMetrics& m) {
  // first_contact_s is NaN without contact; min_clearance_m is +inf without an obstacle only.
  return std::isfinite(m.duration_s) && std::isfinite(m.min_clearance_m) && std::isfinite(m.max_overlap_area_m2) &&
         std::isfinite(m.max_road_excess_m) && std::isfinite(m.peak_ay_mps2) && std::isfinite(m.peak_beta_rad) &&
         std::isfinite(m.time_other_lane_s) && std::isfinite(m.final_x_m) && std::isfinite(m.final_y_m) &&
         std::isfinite(m.final_psi_rad) && std::isfinite(m.final_lateral_speed_mps) &&
         std::isfinite(m.final_speed_mps) && std::isfinite(m.unresolved_m) &&
         (std::isnan(m.first_contact_s) || std::isfinite(m.first_contact_s));
}

bool same_bits(const RunMetrics& a, const RunMetrics& b) {
  auto eq = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return eq(a.duration_s, b.duration_s) && eq(a.min_clearance_m, b.min_clearance_m) &&
         eq(a.max_overlap_area_m2, b.max_overlap_area_m2) && eq(a.first_contact_s, b.first_contact_s) &&
         eq(a.max_road_excess_m, b.max_road_excess_m) && eq(a.peak_ay_mps2, b.peak_ay_mps2) &&
         eq(a.peak_beta_rad, b.peak_beta_rad) && eq(a.time_other_lane_s, b.time_other_lane_s) &&
         eq(a.final_x_m, b.final_x_m) && eq(a.final_y_m, b.final_y_m) && eq(a.final_psi_rad, b.final_psi_rad) &&
         eq(a.final_lateral_speed_mps, b.final_lateral_speed_mps) && eq(a.final_speed_mps, b.final_speed_mps) &&
         a.stopped == b.stopped && eq(a.unresolved_m, b.unresolved_m);
}

constexpr std::array<Surface, 4> surfaces{Surface::dry, Surface::wet, Surface::snow, Surface::ice};

// A random but valid case for batch b: 5-250 km/h, static, slower or braking
// obstacle 3-150 m ahead, offset within +-1 m.
CaseSpec random_case(Rng& rng, std::uint64_t b) {
  CaseSpec c;
  c.surface = surfaces[b % surfaces.size()];
  c.speed_mps = rng.uniform(5.0, 250.0) / 3.6;
  c.obstacle.gap_m = rng.uniform(3.0, 150.0);
  c.obstacle.lateral_offset_m = rng.uniform(-1.0, 1.0);
  const double kind = rng.uniform(0.0, 1.0);
  if (kind > 0.5) c.obstacle.speed_mps = rng.uniform(0.0, 0.9) * c.speed_mps;
  if (kind > 0.8) c.obstacle.decel_mps2 = rng.uniform(0.5, 9.0);
  return c;
}

// Genes mostly in [0, 1], some on the bounds and some outside (repair's job).
void random_genes(Rng& rng, std::span<double> g) {
  for (double& x : g) {
    const double u = rng.uniform(0.0, 1.0);
    if (u < 0.05)
      x = 0.0;
    else if (u < 0.10)
      x = 1.0;
    else if (u < 0.15)
      x = rng.uniform(-0.5, 1.5);
    else
      x = rng.uniform(0.0, 1.0);
  }
}

void run_batch(std::uint64_t b, std::uint64_t seed, std::size_t members, std::size_t check_every,
               std::size_t reference_every, Tally& t) {
  Rng rng(derive_seed(seed, std::array{static_cast<double>(b)}));
  const CaseSpec c = random_case(rng, b);
  SolveSettings base;
  base.parallel = false;
  const double horizon = estimate_horizon_s(c, base.vehicle);
  const std::size_t genes = gene_count(encoding_for(c, base, horizon));
  std::vector<double> x(members * genes);
  random_genes(rng, x);
  for (SteerShape shape : {SteerShape::clamped_spline, SteerShape::thesis_polynomial}) {
    for (Model model : {Model::single_track, Model::point}) {
      SolveSettings s = base;
      s.model = model;
      s.steer_shape = shape;
      const EncodingSettings enc = encoding_for(c, s, horizon);
      std::vector<Manoeuvre> manoeuvres;
      std::vector<MetricsAccumulator> metrics;
      const Scenario sc = c.scenario();
      const double step_s = resolved_search_step_s(s);
      const std::size_t steps = static_cast<std::size_t>(std::ceil(horizon / step_s - 1e-9));
      for (std::size_t i = 0; i < members; ++i) {
        manoeuvres.push_back(decode(std::span<const double>(x).subspan(i * genes, genes), enc));
        metrics.emplace_back(sc, s.vehicle.vehicle, static_cast<double>(steps) * step_s, AccruedMetrics{},
                             decisive_range(s.objective));
      }
      BatchRunner runner(model, s.vehicle, c.surface, c.speed_mps, step_s);
      const StepChecker checker{model,
                                c.speed_mps,
                                runner.params().tyre.D * s.vehicle.vehicle.gravity_mps2,
                                s.vehicle.actuators.steer_max_rad,
                                runner.brake_max_n(),
                                &runner.params()};
      CheckingClient client{manoeuvres, metrics, step_s, checker, b, t, std::vector<EnergyBudget>(members)};
      runner.run(members, steps, client);
      t.runs += members;
      for (std::size_t i = 0; i < members; ++i) {
        const RunMetrics& m = metrics[i].metrics();
        if (!metrics_finite(m)) t.metric_nonfinite.add(b);
        const Assessment a = assess(m, s.objective, s.vehicle.vehicle.gravity_mps2, sc.road.lane_width_m);
        if (!std::isfinite(a.evaluation.objective) || !std::isfinite(a.evaluation.violation))
          t.evaluation_nonfinite.add(b);
      }
      if (check_every > 0 && b % check_every == 0) {
        const ManoeuvreProblem problem(model, s.vehicle, c, enc, s.objective, step_s, false);
        const std::vector<MemberResult> ref = problem.simulate_members(x, members);
        for (std::size_t i = 0; i < members; ++i)
          if (!same_bits(ref[i].metrics, metrics[i].metrics())) t.cross_check_mismatch.add(b);
        t.cross_checked += members;
      }
      if (reference_every > 0 && b % reference_every == 0) {
        ++t.reference_runs;
        const Manoeuvre& m = manoeuvres[0];
        EnergyBudget energy;
        const ReferenceRun run = run_driver(
            c, s, horizon,
            [&](double tt) {
              return Input{m.steer_rad(tt), m.brake_n(tt)};
            },
            [&](const Simulator& sim, const RunMetrics&) {
              ++t.reference_steps;
              checker.check(b, sim.state(), sim.applied(), sim.forces().ay_mps2, true, energy, t);
              checker.add_drive_work(sim.state(), sim.applied(), sim.step_s(), energy);
            });
        if (!metrics_finite(run.metrics)) t.metric_nonfinite.add(b);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t vectors = 1'000'000, seed = 1;
  int threads = 2;
  std::size_t check_every = 64, reference_every = 16;
  CLI::App app{"bench_numerics: random gene vectors through the solver's path, counting what is not physical"};
  app.add_option("--vectors", vectors, "gene vectors in all")->capture_default_str();
  app.add_option("--seed", seed, "seed of the gene vectors")->capture_default_str();
  app.add_option("--threads", threads, "worker threads")->capture_default_str();
  app.add_option("--check-every", check_every, "every K-th batch also through the solver's entry point")
      ->capture_default_str();
  app.add_option("--reference-every", reference_every, "every K-th batch's first member also through the 1 ms run")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::max(1, threads));
  const std::uint64_t batches = (vectors + batch - 1) / batch;
  std::vector<Tally> tallies(batches);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_s();
  tbb::parallel_for(std::uint64_t{0}, batches, [&](std::uint64_t b) {
    const std::size_t members = static_cast<std::size_t>(std::min<std::uint64_t>(batch, vectors - b * batch));
    run_batch(b, seed, members, check_every, reference_every, tallies[b]);
  });
  const double cpu_s = process_cpu_s() - cpu0;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Tally t;
  for (const Tally& x : tallies) t.merge(x);  // in batch order: the same result whatever the threads

  fmt::print(
      "bench_numerics: {} gene vectors (seed {}), each through 2 steer shapes x 2 models; surfaces "
      "dry/wet/snow/ice in turn\n",
      vectors, seed);
  fmt::print("  batch runs (search step, SIMD)  {} runs, {} steps\n", t.runs, t.steps);
  fmt::print("  reference runs (1 ms, scalar)   {} runs, {} steps\n", t.reference_runs, t.reference_steps);
  fmt::print("  cross-checked against ManoeuvreProblem::simulate_members: {} runs\n", t.cross_checked);
  auto line = [](const char* what, const Finding& f) {
    if (f.count == 0)
      fmt::print("  {:<44} 0\n", what);
    else
      fmt::print("  {:<44} {} (first in batch {})\n", what, f.count, f.first_batch);
  };
  line("non-finite state, input or a_y (steps)", t.nonfinite);
  line("non-finite decoded command (steps)", t.decode_nonfinite);
  line("reversing: vx < 0 (steps)", t.reversing);
  line("|a_y| above D g (steps)", t.ay_over_limit);
  line("energy from nowhere (steps)", t.energy_gain);
  line("applied steer/brake outside limits (steps)", t.actuator_out_of_range);
  line("non-finite metrics (runs)", t.metric_nonfinite);
  line("non-finite objective or violation (runs)", t.evaluation_nonfinite);
  line("metrics differ from the solver's (runs)", t.cross_check_mismatch);
  fmt::print("  worst |a_y| / (D g) {:.6f}; worst energy above E0 + drive work {:.3e} of it; least vx {:.3e} m/s\n",
             t.worst_ay_ratio, t.worst_energy_gain, t.min_vx_mps);
  fmt::print(
      "  (single-track: speed above V0 by up to {:.3e} m/s, yaw energy turned into speed and the drive's work;\n"
      "  point model: above V0 by up to {:.3e} of it)\n",
      t.worst_overspeed_mps, t.worst_point_overspeed);
  fmt::print("  time: {:.1f} s CPU, {:.1f} s wall on {} threads\n", cpu_s, wall_s, threads);
  const std::uint64_t bad = t.nonfinite.count + t.decode_nonfinite.count + t.reversing.count + t.ay_over_limit.count +
                            t.energy_gain.count + t.actuator_out_of_range.count + t.metric_nonfinite.count +
                            t.evaluation_nonfinite.count + t.cross_check_mismatch.count;
  return bad == 0 ? 0 : 1;
}
