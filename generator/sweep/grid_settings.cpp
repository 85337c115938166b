#include "generator/sweep/grid_settings.hpp"

#include <fmt/format.h>

#include <numbers>

#include "generator/io/vehicle_toml.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

// A non-negative integer count (TOML integers are 64-bit).
void read_count(TomlSection& s, std::string_view key, std::size_t& out, std::int64_t min, std::int64_t max) {
  const toml::node* n = s.node(key);
  if (!n) return;
  auto i = n->value_exact<std::int64_t>();
  if (!i) s.fail_at(*n, key, fmt::format("expected an integer, got {}", type_name(*n)));
  if (*i < min || *i > max) s.fail_at(*n, key, fmt::format("must be between {} and {} (got {})", min, max, *i));
  out = static_cast<std::size_t>(*i);
}

void read_choice(TomlSection& s, std::string_view key, std::string& out, const std::vector<std::string_view>& ok) {
  s.read(key, out);
  for (std::string_view v : ok)
    if (out == v) return;
  std::string list;
  for (std::string_view v : ok) list += (list.empty() ? "" : ", ") + std::string(v);
  s.fail(key, fmt::format("unknown value '{}' (expected one of: {})", out, list));
}

void read_solve(TomlSection& s, SolveSettings& out) {
  std::string model(to_string(out.model));
  read_choice(s, "model", model, model_names());
  out.model = parse_model(model, "solve.model");
  s.read("horizon_s", out.horizon_s, NumberCheck{0.5, 120.0, true});
  s.read("steer_points", out.steer_points, NumberCheck::between(1, 20));
  std::string shape(to_string(out.steer_shape));
  read_choice(s, "steer_shape", shape, steer_shape_names());
  out.steer_shape = parse_steer_shape(shape, "solve.steer_shape");
  std::string knots(to_string(out.steer_knots));
  read_choice(s, "steer_knots", knots, steer_knots_names());
  out.steer_knots = parse_steer_knots(knots, "solve.steer_knots");
  std::string balance(to_string(out.steer_balance));
  read_choice(s, "steer_balance", balance, steer_balance_names());
  out.steer_balance = parse_steer_balance(balance, "solve.steer_balance");
  s.read("brake_release_s", out.brake_release_s, NumberCheck::between(0.0, 10.0));
  s.read("steer_amplitude_factor", out.steer_amplitude_factor, NumberCheck::between(0.0, 100.0));
  s.read("warm_start", out.warm_start);
  s.read("restarts", out.restarts, NumberCheck::between(0, 10));
  read_count(s, "reference_candidates", out.reference_candidates, 1, 100000);
  s.read("search_step_s", out.search_step_s, NumberCheck::between(1e-4, 0.01));
  s.read("search_clearance_margin_m", out.search_margins.clearance_m, NumberCheck::between(0.0, 1.0));
  s.read("search_road_margin_m", out.search_margins.road_m, NumberCheck::between(0.0, 1.0));
  s.read("search_settle_fraction", out.search_margins.settle_fraction, NumberCheck::between(0.0, 0.99));
  std::string polish(to_string(out.polish.method));
  read_choice(s, "polish", polish, polish_method_names());
  out.polish.method = parse_polish_method(polish, "solve.polish");
  read_count(s, "polish_evaluations", out.polish.max_evaluations, 1, 1000000);
  s.read("polish_initial_step", out.polish.initial_step, NumberCheck{0.0, 0.5, true});
  s.read("polish_step_s", out.polish.step_s, NumberCheck::between(1e-4, 0.01));
  s.read("step_s", out.step_s, NumberCheck::between(1e-5, 0.01));
  s.read("output_interval_s", out.output_interval_s, NumberCheck::between(1e-5, 1.0));
  if (const toml::node* n = s.node("seed")) {
    auto i = n->value_exact<std::int64_t>();
    if (!i || *i < 0) s.fail_at(*n, "seed", "expected an integer >= 0");
    out.seed = static_cast<std::uint64_t>(*i);
  }
  s.finish();
}

void read_objective(TomlSection& s, ObjectiveSettings& o) {
  std::string kind(to_string(o.kind)), lateral(to_string(o.lateral_term));
  read_choice(s, "kind", kind, {"feasibility", "thesis"});
  o.kind = parse_objective(kind, "objective.kind");
  read_choice(s, "lateral_term", lateral, {"acceleration", "body-slip"});
  o.lateral_term = parse_lateral_term(lateral, "objective.lateral_term");
  const auto nonneg = NumberCheck::non_negative(), pos = NumberCheck::positive();
  s.read("weight_time", o.weight_time, nonneg);
  s.read("weight_lateral", o.weight_lateral, nonneg);
  s.read("weight_position", o.weight_position, nonneg);
  if (!(o.weight_time + o.weight_lateral + o.weight_position > 0.0))
    s.fail("weight_position", "the three weights must not all be 0");
  double slip_deg = o.body_slip_reference_rad / deg, heading_deg = o.settle_heading_rad / deg;
  s.read("body_slip_reference_deg", slip_deg, NumberCheck{0.0, 45.0, true});
  s.read("clearance_margin_m", o.clearance_margin_m, NumberCheck::between(0.0, 2.0));
  s.read("settle_offset_m", o.settle_offset_m, NumberCheck{0.0, 3.5, true});
  s.read("settle_lateral_speed_mps", o.settle_lateral_speed_mps, NumberCheck{0.0, 10.0, true});
  s.read("settle_heading_deg", heading_deg, NumberCheck{0.0, 45.0, true});
  s.read("thesis_small_overlap_m2", o.thesis_small_overlap_m2, pos);
  s.read("thesis_far_off_road_m", o.thesis_far_off_road_m, pos);
  o.body_slip_reference_rad = slip_deg * deg;
  o.settle_heading_rad = heading_deg * deg;
  if (const toml::node* n = s.node("thesis_penalties")) {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3)
      s.fail_at(*n, "thesis_penalties", "expected a list of 3 numbers (the penalties of flags 1, 2 and 3)");
    double* dst[] = {&o.thesis_penalty_flag1, &o.thesis_penalty_flag2, &o.thesis_penalty_flag3};
    for (std::size_t k = 0; k < 3; ++k) *dst[k] = number_of(*a->get(k), s, "thesis_penalties", NumberCheck{1.0, 1e6});
  }
  s.finish();
}

void read_optimiser(TomlSection& s, DeSettings& d) {
  read_count(s, "population", d.population, 3, 100000);
  read_count(s, "generations", d.generations, 0, 1000000);
  s.read("weight_f", d.weight_f, NumberCheck{0.0, 2.0, true});
  s.read("dither", d.dither);
  s.read("weight_f_lo", d.weight_f_lo, NumberCheck{0.0, 2.0, true});
  s.read("weight_f_hi", d.weight_f_hi, NumberCheck{0.0, 2.0, true});
  if (d.weight_f_lo > d.weight_f_hi) s.fail("weight_f_lo", "must not exceed weight_f_hi");
  s.read("crossover_rate", d.crossover_rate, NumberCheck::between(0.0, 1.0));
  s.read("mutation_rate", d.mutation_rate, NumberCheck::between(0.0, 1.0));
  s.read("death_replacement", d.death_replacement, NumberCheck::between(0.0, 1.0));
  read_count(s, "stall_generations", d.stall_generations, 0, 1000000);
  s.read("stall_tolerance", d.stall_tolerance, NumberCheck::non_negative());
  s.read("stall_violation_fraction", d.stall_violation_fraction, NumberCheck::between(0.0, 0.99));
  read_count(s, "max_evaluations", d.max_evaluations, 0, std::int64_t{1} << 40);
  if (d.max_evaluations != 0 && d.max_evaluations < d.population)
    s.fail("max_evaluations", fmt::format("must be 0 (no budget) or at least the population {}", d.population));
  s.finish();
}

}  // namespace

void read_settings_sections(TomlSection& root, SolveSettings& s) {
  if (auto sec = root.section("solve")) read_solve(*sec, s);
  if (auto sec = root.section("objective")) read_objective(*sec, s.objective);
  if (auto sec = root.section("optimiser")) read_optimiser(*sec, s.de);
  read_vehicle_sections(root, s.vehicle);
  if (s.output_interval_s < s.step_s)
    root.fail("solve",
              fmt::format("output_interval_s ({:g}) must not be below step_s ({:g})", s.output_interval_s, s.step_s));
  try {
    validate(s);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", root.file(), e.what()));
  }
}

void read_sensing_section(TomlSection& root, SensingSettings& s) {
  auto sec = root.section("sensing");
  if (!sec) return;
  sec->read("obstacle_noise", s.obstacle_noise, NumberCheck::between(0.0, 100.0));
  sec->read("obstacle_latency_s", s.obstacle_latency_s, NumberCheck::between(0.0, 2.0));
  sec->read("friction_bias", s.friction_bias, NumberCheck::between(-1.0, 1.0));
  if (std::abs(s.friction_bias) >= 1.0) sec->fail("friction_bias", "must be in (-1, 1)");
  sec->read("nominal_tyres", s.nominal_tyres);
  sec->read("estimate_lead_decel", s.estimate_lead_decel);
  sec->read("decel_filter_time_constant_s", s.decel_filter_time_constant_s, NumberCheck{0.0, 10.0, true});
  sec->finish();
}

}  // namespace swerve
