#include "generator/io/dataset.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "generator/io/trajectory_io.hpp"

namespace swerve {

using h5::Dtype;

std::vector<h5::Field> summary_fields() {
  return {
      {"case_index", Dtype::u64, "1"},
      {"speed_kmh", Dtype::f64, "km/h"},
      {"surface", Dtype::str, "", 8},
      {"gap_m", Dtype::f64, "m"},
      {"obstacle_speed_kmh", Dtype::f64, "km/h"},
      {"obstacle_decel_mps2", Dtype::f64, "m/s^2"},
      {"obstacle_offset_m", Dtype::f64, "m"},
      {"obstacle_length_m", Dtype::f64, "m"},
      {"obstacle_width_m", Dtype::f64, "m"},
      {"success", Dtype::u8, "1"},
      {"outcome", Dtype::str, "", 12},
      {"thesis_flag", Dtype::i32, "1"},
      {"objective", Dtype::f64, "1"},
      {"f_time", Dtype::f64, "1"},
      {"f_lateral", Dtype::f64, "1"},
      {"f_position", Dtype::f64, "1"},
      {"thesis_objective", Dtype::f64, "1"},
      {"violation", Dtype::f64, "m"},
      {"min_clearance_m", Dtype::f64, "m"},
      {"max_overlap_area_m2", Dtype::f64, "m^2"},
      {"max_road_excess_m", Dtype::f64, "m"},
      {"peak_ay_mps2", Dtype::f64, "m/s^2"},
      {"peak_beta_rad", Dtype::f64, "rad"},
      {"time_other_lane_s", Dtype::f64, "s"},
      {"final_offset_m", Dtype::f64, "m"},
      {"final_lateral_speed_mps", Dtype::f64, "m/s"},
      {"stopped", Dtype::u8, "1"},
      {"horizon_s", Dtype::f64, "s"},
      {"collision_time_s", Dtype::f64, "s"},
      {"braking_gap_m", Dtype::f64, "m"},
      {"steering_gap_m", Dtype::f64, "m"},
      {"lane_change_gap_m", Dtype::f64, "m"},
      {"combined_gap_m", Dtype::f64, "m"},
      {"gap_over_combined", Dtype::f64, "1"},
      {"evaluations", Dtype::u64, "1"},
      {"generations", Dtype::u64, "1"},
      {"seed", Dtype::u64, "1"},
  };
}

std::vector<h5::Field> timing_fields() {
  return {{"case_index", Dtype::u64, "1"}, {"wall_time_s", Dtype::f64, "s"}, {"search_time_s", Dtype::f64, "s"}};
}

std::string case_group_name(std::size_t case_index) { return fmt::format("{:06d}", case_index); }

std::string vehicle_json(const VehicleConfig& c) {
  const VehicleParams& v = c.vehicle;
  auto tyre = [](const TyreParams& t) { return nlohmann::ordered_json{{"B", t.B}, {"C", t.C}, {"D", t.D}, {"E", t.E}}; };
  nlohmann::ordered_json j;
  j["vehicle"] = {{"mass_kg", v.mass_kg},
                  {"gravity_mps2", v.gravity_mps2},
                  {"yaw_inertia_kgm2", v.yaw_inertia_kgm2},
                  {"cg_to_front_axle_m", v.cg_to_front_axle_m},
                  {"cg_to_rear_axle_m", v.cg_to_rear_axle_m},
                  {"cg_height_m", v.cg_height_m},
                  {"cg_to_pressure_centre_m", v.cg_to_pressure_centre_m},
                  {"track_width_m", v.track_width_m},
                  {"wheel_radius_m", v.wheel_radius_m},
                  {"drag_coefficient", v.drag_coefficient},
                  {"air_density_kgpm3", v.air_density_kgpm3},
                  {"frontal_area_m2", v.frontal_area_m2},
                  {"rolling_fr0", v.rolling_fr0},
                  {"rolling_fr1", v.rolling_fr1},
                  {"rolling_fr4", v.rolling_fr4},
                  {"brake_front_share", v.brake_front_share},
                  {"front_overhang_m", v.front_overhang_m},
                  {"rear_overhang_m", v.rear_overhang_m},
                  {"body_width_m", v.body_width_m}};
  j["tyres"] = {{"dry", tyre(c.surfaces.dry)},
                {"wet", tyre(c.surfaces.wet)},
                {"snow", tyre(c.surfaces.snow)},
                {"ice", tyre(c.surfaces.ice)},
                {"wet_thesis_c", c.surfaces.wet_thesis_c}};
  j["switches"] = {{"corrected_static_loads", c.switches.corrected_static_loads},
                   {"load_transfer", c.switches.load_transfer},
                   {"friction_ellipse", c.switches.friction_ellipse},
                   {"drive_release", c.switches.drive_release},
                   {"wet_published_c", c.switches.wet_published_c}};
  j["actuators"] = {{"steer_max_rad", c.actuators.steer_max_rad},
                    {"steer_rate_max_radps", c.actuators.steer_rate_max_radps},
                    {"brake_max_n", c.actuators.brake_max_n},
                    {"delay_s", c.actuators.delay_s}};
  return j.dump();
}

std::string settings_json(const SolveSettings& s) {
  const ObjectiveSettings& o = s.objective;
  const DeSettings& d = s.de;
  nlohmann::ordered_json j;
  j["model"] = to_string(s.model);
  j["objective"] = {{"kind", to_string(o.kind)},
                    {"weight_time", o.weight_time},
                    {"weight_lateral", o.weight_lateral},
                    {"weight_position", o.weight_position},
                    {"lateral_term", to_string(o.lateral_term)},
                    {"body_slip_reference_rad", o.body_slip_reference_rad},
                    {"clearance_margin_m", o.clearance_margin_m},
                    {"settle_offset_m", o.settle_offset_m},
                    {"settle_lateral_speed_mps", o.settle_lateral_speed_mps},
                    {"settle_heading_rad", o.settle_heading_rad},
                    {"thesis_small_overlap_m2", o.thesis_small_overlap_m2},
                    {"thesis_far_off_road_m", o.thesis_far_off_road_m},
                    {"thesis_penalties", {o.thesis_penalty_flag1, o.thesis_penalty_flag2, o.thesis_penalty_flag3}}};
  j["horizon_s"] = s.horizon_s ? nlohmann::ordered_json(*s.horizon_s) : nlohmann::ordered_json("estimated");
  j["encoding"] = {{"steer_points", s.steer_points},
                   {"steer_shape", s.steer_shape == SteerShape::clamped_spline ? "spline" : "polynomial"},
                   {"brake_release_s", s.brake_release_s}};
  j["optimiser"] = {{"population", d.population},
                    {"generations", d.generations},
                    {"weight_f", d.weight_f},
                    {"dither", d.dither},
                    {"weight_f_lo", d.weight_f_lo},
                    {"weight_f_hi", d.weight_f_hi},
                    {"crossover_rate", d.crossover_rate},
                    {"mutation_rate", d.mutation_rate},
                    {"death_replacement", d.death_replacement},
                    {"stall_generations", d.stall_generations},
                    {"stall_tolerance", d.stall_tolerance},
                    {"max_evaluations", d.max_evaluations}};
  j["search_step_s"] = s.search_step_s;
  j["step_s"] = s.step_s;
  j["output_interval_s"] = s.output_interval_s;
  j["seed"] = s.seed;
  return j.dump();
}

void begin_dataset(const h5::File& f, const SolveSettings& s, const std::string& grid_toml) {
  const h5::Group& root = f.root();
  root.set_attr("schema", dataset_schema_name);
  root.set_attr("schema_version", dataset_schema_version);
  root.set_attr("swerve_version", SWERVE_VERSION);
  root.set_attr("swerve_commit", SWERVE_GIT_COMMIT);
  root.set_attr("settings_json", settings_json(s));
  root.set_attr("vehicle_json", vehicle_json(s.vehicle));
  root.set_attr("grid_toml", grid_toml);
  h5::TableWriter(root, "summary", summary_fields(), "one row per solved case");
  h5::TableWriter(root, "timing", timing_fields(), "wall-clock times per case; not reproducible, kept apart");
  root.require_group("cases");
}

namespace {

void write_case_group(const h5::Group& g, const SolveResult& r) {
  const Obstacle& o = r.spec.obstacle;
  g.set_attr("speed_kmh", r.spec.speed_mps * 3.6);
  g.set_attr("surface", to_string(r.spec.surface));
  g.set_attr("gap_m", o.gap_m);
  g.set_attr("obstacle_speed_kmh", o.speed_mps * 3.6);
  g.set_attr("obstacle_decel_mps2", o.decel_mps2);
  g.set_attr("obstacle_offset_m", o.lateral_offset_m);
  g.set_attr("obstacle_length_m", o.length_m);
  g.set_attr("obstacle_width_m", o.width_m);
  g.set_attr("outcome", to_string(r.assessment.outcome));
  g.set_attr("seed", static_cast<std::int64_t>(r.seed));
  h5::write_column(g, "genes", r.search.best_x, "1", "best member: [st1, st2 | sp1..spN | bt1, bt2, bt3 | bp1]");

  // The decoded commands on the output grid, as the simulator was driven by them.
  const h5::Group in = g.create_group("inputs");
  std::vector<double> t, steer, brake;
  for (const Sample& smp : r.trajectory.samples) {
    t.push_back(smp.t_s);
    steer.push_back(r.manoeuvre.steer_rad(smp.t_s));
    brake.push_back(r.manoeuvre.brake_n(smp.t_s));
  }
  h5::write_column(in, "t_s", t, "s", "time");
  h5::write_column(in, "steer_rad", steer, "rad", "commanded road-wheel angle (before actuator limits)");
  h5::write_column(in, "brake_n", brake, "N", "commanded total brake force (before actuator limits)");

  write_trajectory(g.create_group("trajectory"), r.trajectory);

  const h5::Group h = g.create_group("history");
  std::vector<std::uint64_t> gen, evals, dead;
  std::vector<double> obj, vio;
  std::vector<std::uint8_t> feas;
  for (const DeGeneration& d : r.search.history) {
    gen.push_back(d.generation);
    obj.push_back(d.best_objective);
    vio.push_back(d.best_violation);
    feas.push_back(d.best_feasible);
    dead.push_back(d.dead);
    evals.push_back(d.evaluations);
  }
  h5::write_column(h, "generation", gen, "1", "generation (0: the initial population)");
  h5::write_column(h, "best_objective", obj, "1", "objective of the generation's best member");
  h5::write_column(h, "best_violation", vio, "m", "violation of the generation's best member (0: feasible)");
  h5::write_column(h, "best_feasible", feas, "1", "1 if the best member is feasible");
  h5::write_column(h, "dead", dead, "1", "dead members (thesis flag 4) in the population");
  h5::write_column(h, "evaluations", evals, "1", "cumulative fitness evaluations");
}

}  // namespace

void append_cases(const h5::File& f, const std::vector<std::pair<std::size_t, const SolveResult*>>& cases) {
  const h5::Group& root = f.root();
  const h5::Group groups = root.open_group("cases");
  std::vector<std::uint64_t> idx, evals, gens, seeds;
  std::vector<std::string> surface, outcome;
  std::vector<std::uint8_t> success, stopped;
  std::vector<std::int32_t> flag;
  std::vector<std::vector<double>> f64(33);
  std::vector<double> wall, search;
  for (const auto& [index, r] : cases) {
    write_case_group(groups.create_group(case_group_name(index)), *r);
    const Obstacle& o = r->spec.obstacle;
    const RunMetrics& m = r->metrics;
    const Assessment& a = r->assessment;
    idx.push_back(index);
    surface.emplace_back(to_string(r->spec.surface));
    outcome.emplace_back(to_string(a.outcome));
    success.push_back(a.outcome == Outcome::success);
    stopped.push_back(m.stopped);
    flag.push_back(a.thesis_flag);
    evals.push_back(r->search.evaluations);
    gens.push_back(r->search.generations);
    seeds.push_back(r->seed);
    const double values[] = {r->spec.speed_mps * 3.6, o.gap_m, o.speed_mps * 3.6, o.decel_mps2, o.lateral_offset_m,
                             o.length_m, o.width_m, a.objective, a.f_time, a.f_lateral, a.f_position,
                             a.thesis_objective, a.violation, m.min_clearance_m, m.max_overlap_area_m2,
                             m.max_road_excess_m, m.peak_ay_mps2, m.peak_beta_rad, m.time_other_lane_s, m.final_y_m,
                             m.final_lateral_speed_mps, r->horizon_s, r->collision_time_s, r->limits.braking_gap_m,
                             r->limits.steering_gap_m, r->limits.lane_change_gap_m, r->limits.combined_gap_m,
                             gap_over_combined_limit(o.gap_m, r->limits)};
    for (std::size_t k = 0; k < std::size(values); ++k) f64[k].push_back(values[k]);
    wall.push_back(r->wall_time_s);
    search.push_back(r->search_time_s);
  }
  using V = std::vector<h5::ColumnView>;
  auto d = [&](std::size_t k) { return h5::ColumnView(std::span<const double>(f64[k])); };
  const V summary{idx,  d(0),  surface, d(1),  d(2),  d(3),  d(4),  d(5),  d(6),  success, outcome, flag,  d(7),
                  d(8), d(9),  d(10),   d(11), d(12), d(13), d(14), d(15), d(16), d(17),   d(18),   d(19), d(20),
                  stopped, d(21), d(22), d(23), d(24), d(25), d(26), d(27), evals, gens, seeds};
  h5::TableWriter::open(root, "summary").append(summary);
  h5::TableWriter::open(root, "timing").append(V{idx, wall, search});
}

}  // namespace swerve
