#pragma once
// Every setting of a grid's [solve], [objective] and [optimiser] sections
// (rows as in generator/util/setting.hpp), in the order settings_json stores
// them, with `swerve solve`'s option where it has one. The defaults are
// SolveSettings{}'s. The grid reader and `swerve settings`
// (generator/sweep/grid_settings), settings_json (generator/io/dataset),
// validate(SolveSettings) and `swerve solve`'s options (cli/settings_options)
// all walk it.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "generator/manoeuvre/solve.hpp"
#include "generator/util/setting.hpp"

namespace swerve {

// A walk that only reads walks a copy.
template <class V>
void visit_solve_settings(SolveSettings& m, V&& v) {
  ObjectiveSettings& o = m.objective;
  DeSettings& d = m.de;
  const auto nonneg = NumberCheck::non_negative(), pos = NumberCheck::positive();
  const auto in = NumberCheck::between;
  const auto encoding = rows_of(v, "solve", "encoding");
  const auto objective = rows_of(v, "objective", "objective");
  const auto optimiser = rows_of(v, "optimiser", "optimiser");
  const auto search_margins = rows_of(v, "solve", "search_margins");
  const auto solve = rows_of(v, "solve", "");

  solve("model", "", "the vehicle model the search and the reference run simulate: single-track, double-track or point",
        {}, Choice<Model>{m.model, model_names, parse_model});

  objective("kind", "", "ranking: feasibility (the project's) or thesis (flags and penalties)", {},
            Choice<ObjectiveKind>{o.kind, objective_kind_names, parse_objective}, "--objective");
  objective("weight_time", "", "weight of the time in the other lane", nonneg, o.weight_time);
  objective("weight_lateral", "", "weight of the lateral term", nonneg, o.weight_lateral);
  objective("weight_position", "", "weight of the distance from the lane centre at the end", nonneg, o.weight_position);
  objective("lateral_term", "", "f_lat: acceleration (peak |a_y|/g) or body-slip (peak |beta| over its reference)", {},
            Choice<LateralTerm>{o.lateral_term, lateral_term_names, parse_lateral_term}, "--lateral-term");
  v(in_degrees("objective", "body_slip_reference_deg", "body_slip_reference_rad", "deg",
               "the body slip that scores 1 in the body-slip lateral term", NumberCheck{0.0, 45.0, true}),
    o.body_slip_reference_rad);
  objective("clearance_margin_m", "m", "least clearance to the obstacle that counts as no collision", in(0.0, 2.0),
            o.clearance_margin_m, "--clearance-margin-m");
  objective("settle_offset_m", "m", "success: |y| from the lane centre at the end at most this",
            NumberCheck{0.0, 3.5, true}, o.settle_offset_m);
  objective("settle_lateral_speed_mps", "m/s", "success: |dY/dt| at the end at most this", NumberCheck{0.0, 10.0, true},
            o.settle_lateral_speed_mps);
  v(in_degrees("objective", "settle_heading_deg", "settle_heading_rad", "deg",
               "success: |heading| at the end at most this", NumberCheck{0.0, 45.0, true}),
    o.settle_heading_rad);
  objective("thesis_small_overlap_m2", "m2",
            "thesis ranking: a collision overlap up to this is flag 1 (small), beyond it flag 4", pos,
            o.thesis_small_overlap_m2);
  objective("thesis_far_off_road_m", "m",
            "thesis ranking: off the road by up to this is flag 1 (small), beyond it flag 4", pos,
            o.thesis_far_off_road_m);
  objective("thesis_penalties", "", "thesis ranking: the objective's multipliers for flags 1, 2 and 3",
            NumberCheck{1.0, 1e6}, Penalties{o.thesis_penalties});

  v(SettingInfo{"solve", "horizon_s", "", "horizon_s", "s", "simulated time", NumberCheck{0.5, 120.0, true},
                "--horizon-s", 1.0, "estimated"},
    m.horizon_s);
  encoding("steer_points", "", "steer knots N (the thesis's steer order)", in(1, 20), m.steer_points, "--steer-points");
  encoding("steer_shape", "", "the steer curve through the knots: spline (clamped cubic) or polynomial (the thesis's)",
           {}, Choice<SteerShape>{m.steer_shape, steer_shape_names, parse_steer_shape}, "--steer-shape");
  encoding("steer_balance", "",
           "project the steer knots so that the car ends straight and back in lane (lane), or not (none)", {},
           Choice<SteerBalance>{m.steer_balance, steer_balance_names, parse_steer_balance}, "--steer-balance");
  encoding("brake_release_s", "s", "duration of the brake's linear release", in(0.0, 10.0), m.brake_release_s);
  encoding("steer_amplitude_factor", "",
           "steer genes span this times the friction-limit steer angle plus the 90%-force slip angle (0: the "
           "actuator's full range)",
           in(0.0, 100.0), m.steer_amplitude_factor);
  encoding("warm_start", "", "start the search from the out-and-back seeds as well as the baselines and random members",
           {}, m.warm_start, "!--no-warm-start");
  encoding("restarts", "", "search again from a fresh population while none found a feasible member, up to this often",
           in(0, 10), m.restarts, "--restarts");
  encoding("searches", "",
           "independent searches of a case once one has found a feasible member, the best judged at step_s", in(1, 10),
           m.searches, "--searches");

  optimiser("population", "", "DE population size", in(3, 100000), d.population, "--population");
  optimiser("generations", "", "DE generation budget", in(0, 1e6), d.generations, "--generations");
  optimiser("weight_f", "", "DE weighting factor F (without dither)", NumberCheck{0.0, 2.0, true}, d.weight_f);
  optimiser("dither", "", "draw F per generation from [weight_f_lo, weight_f_hi]", {}, d.dither);
  optimiser("weight_f_lo", "", "dither: least F", NumberCheck{0.0, 2.0, true}, d.weight_f_lo, "--weight-f-lo");
  optimiser("weight_f_hi", "", "dither: largest F", NumberCheck{0.0, 2.0, true}, d.weight_f_hi, "--weight-f-hi");
  optimiser("crossover_rate", "", "DE crossover rate CR", in(0.0, 1.0), d.crossover_rate, "--crossover-rate");
  optimiser("mutation_rate", "", "chance that a trial gene is redrawn at random", in(0.0, 1.0), d.mutation_rate,
            "--mutation-rate");
  optimiser("death_replacement", "", "share of the worst members replaced at random each generation", in(0.0, 1.0),
            d.death_replacement);
  optimiser("stall_generations", "", "stop when the best has not improved for this many generations (0: never)",
            in(0, 1e6), d.stall_generations, "--stall-generations");
  optimiser("stall_tolerance", "", "an improvement smaller than this does not count against the stall", nonneg,
            d.stall_tolerance, "--stall-tolerance");
  optimiser("stall_violation_fraction", "",
            "while no member is feasible, an improvement of the least violation by less than this fraction "
            "counts as a stall",
            in(0.0, 0.99), d.stall_violation_fraction, "--stall-violation-fraction");
  optimiser("feasible_generations", "", "DE generation budget once a member is feasible (0: generations)", in(0, 1e6),
            d.feasible_generations, "--feasible-generations");
  optimiser("feasible_stall_generations", "", "the stall rule once a member is feasible (0: stall_generations)",
            in(0, 1e6), d.feasible_stall_generations, "--feasible-stall-generations");
  optimiser("max_evaluations", "", "evaluation budget (0: none; else at least the population)", in(0, 1099511627776.0),
            d.max_evaluations);

  v(SettingInfo{"solve", "search_step_s", "", "search_step_s", "s", "integration step of the search", in(1e-4, 0.01),
                "--search-step-s", 1.0, "the model's default"},
    m.search_step_s);
  solve("step_s", "s", "integration step of the reference run that judges results", in(1e-5, 0.01), m.step_s);
  solve("output_interval_s", "s", "interval of the stored trajectories (at least step_s)", in(1e-5, 1.0),
        m.output_interval_s);
  search_margins("search_clearance_margin_m", "m", "the search's clearance margin beyond the objective's", in(0.0, 1.0),
                 m.search_margins.clearance_m, "--search-clearance-margin-m");
  search_margins("search_road_margin_m", "m", "how far from the road edges the search keeps the body", in(0.0, 1.0),
                 m.search_margins.road_m, "--search-road-margin-m");
  search_margins("search_settle_fraction", "", "the share of each settle threshold the search takes off it",
                 in(0.0, 0.99), m.search_margins.settle_fraction, "--search-settle-fraction");
  solve("reference_candidates", "",
        "how many of the search's best members are re-run at step_s (with the baselines) to pick the result",
        in(1, 100000), m.reference_candidates);
  v(SettingInfo{"solve",
                "polish",
                "polish",
                "method",
                "",
                "local polish of the result (NLopt): none, bobyqa, cobyla, sbplx or cobyla_constraints",
                {},
                "--polish"},
    Choice<PolishMethod>{m.polish.method, polish_method_names, parse_polish_method});
  v(SettingInfo{"solve", "refine_generations", "refine", "generations", "",
                "CMA-ES generations refining a feasible search result before the re-ranking (0: none)", in(0, 1e6),
                "--refine-generations"},
    m.refine.generations);
  v(SettingInfo{"solve", "refine_lambda", "refine", "lambda", "", "CMA-ES samples a generation", in(4, 100000),
                "--refine-lambda"},
    m.refine.lambda);
  v(SettingInfo{"solve", "refine_stall_generations", "refine", "stall_generations", "",
                "CMA-ES stops after this many generations without improvement (0: never)", in(0, 1e6),
                "--refine-stall-generations"},
    m.refine.stall_generations);
  v(SettingInfo{"solve", "refine_spread", "refine", "spread", "",
                "CMA-ES starts with this times the search population's spread", NumberCheck{0.0, 100.0, true},
                "--refine-spread"},
    m.refine.spread);
  v(SettingInfo{"solve", "polish_evaluations", "polish", "max_evaluations", "", "evaluation budget of the polish",
                in(1, 1e6), "--polish-evaluations"},
    m.polish.max_evaluations);
  v(SettingInfo{"solve", "polish_initial_step", "polish", "initial_step", "",
                "the polish's first step, as a fraction of each gene's range", NumberCheck{0.0, 0.5, true},
                "--polish-initial-step"},
    m.polish.initial_step);
  v(SettingInfo{"solve", "polish_step_s", "polish", "step_s", "s",
                "integration step of the polish, or the search's if that is finer", in(1e-4, 0.01), "--polish-step-s"},
    m.polish.step_s);
  solve("seed", "", "base seed; each case derives its own from it", in(0, 9.2e18), m.seed, "--seed");
}

}  // namespace swerve
