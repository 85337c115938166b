#include "fuzzy/learn/fit.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/learn/partition.hpp"
#include "fuzzy/learn/structure.hpp"
#include "fuzzy/learn/term_layout.hpp"
#include "fuzzy/learn/wang_mendel.hpp"
#include "generator/optim/de.hpp"
#include "generator/optim/fitness_batch.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double output_margin = 2.5;  // output range beyond the end centres, in spacings

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// The tuning objective: RMSE of each output over its training scale, summed.
struct TuneProblem {
  const TermLayout& layout;
  const Engine& rules;
  std::vector<double> x, y;  // the tuning samples
  double steer_scale, brake_scale;

  std::size_t dimension() const { return layout.genes(); }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(dimension(), 0.0), std::vector<double>(dimension(), 1.0)};
  }
  double fitness(std::span<const double> genes) const {
    const Engine e = build_engine(layout, rules, genes);
    Workspace ws = e.make_workspace();
    double s2 = 0.0, b2 = 0.0, out[output_count];
    const std::size_t n = y.size() / output_count, k = e.inputs().size();
    for (std::size_t i = 0; i < n; ++i) {
      e.process(&x[i * k], out, ws);
      const double ds = out[0] - y[i * output_count], db = out[1] - y[i * output_count + 1];
      s2 += ds * ds;
      b2 += db * db;
    }
    return std::sqrt(s2 / n) / steer_scale + std::sqrt(b2 / n) / brake_scale;
  }
  void evaluate(std::span<const double> members, std::size_t count, std::span<Evaluation> result) const {
    evaluate_fitness_batch(*this, members, count, result);
  }
};

}  // namespace

ErrorFigures evaluate_engine(const Engine& engine, const TrainingSet& set, std::span<const std::uint8_t> mask,
                             std::uint8_t want) {
  // A copy that answers NaN where no rule fires tells coverage; the answer
  // used for the error is then the engine's own default there.
  std::vector<OutputVariable> out = engine.outputs();
  for (auto& o : out) o.default_value = nan;
  const Engine probe(engine.name(), engine.inputs(), std::move(out), engine.rule_blocks());
  Workspace ws = probe.make_workspace();
  const FeatureBinding bind = bind_features(engine, engine.name());
  std::vector<double> in(bind.input_feature.size());
  ErrorFigures e;
  double s2 = 0.0, b2 = 0.0, y[output_count];
  std::size_t covered = 0;
  for (std::size_t i = 0; i < set.count(); ++i) {
    if (!mask.empty() && mask[i] != want) continue;
    for (std::size_t j = 0; j < in.size(); ++j) in[j] = set.features[i * feature_count + bind.input_feature[j]];
    probe.process(in.data(), y, ws);
    bool fired = true;
    for (std::size_t k = 0; k < output_count; ++k) {
      if (std::isnan(y[k])) {
        y[k] = engine.outputs()[k].default_value;
        fired = false;
      }
    }
    if (bind.fractions) {  // compared in rad and N
      y[bind.steer_output] *= set.output_scales[i * output_count];
      y[bind.brake_output] *= set.output_scales[i * output_count + 1];
    }
    if (bind.steer_output != 0) std::swap(y[0], y[1]);
    covered += fired ? 1 : 0;
    const double ds = y[0] - set.outputs[i * output_count], db = y[1] - set.outputs[i * output_count + 1];
    s2 += ds * ds;
    b2 += db * db;
    ++e.samples;
  }
  if (e.samples > 0) {
    const double n = static_cast<double>(e.samples);
    e.rmse_steer_rad = std::sqrt(s2 / n);
    e.rmse_brake_n = std::sqrt(b2 / n);
    e.coverage = static_cast<double>(covered) / n;
  }
  return e;
}

std::vector<std::size_t> default_fit_inputs() {
  return {feature_index("brake_ratio"),       feature_index("phase"),     feature_index("lateral_error_m"),
          feature_index("lateral_speed_mps"), feature_index("speed_mps"), feature_index("friction")};
}

std::vector<std::size_t> parse_fit_inputs(std::string_view list, std::string_view option) {
  std::vector<std::size_t> out;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t end = std::min(list.find(',', pos), list.size());
    const std::string_view name = list.substr(pos, end - pos);
    const std::size_t k = feature_index(name);
    if (k == feature_count)
      throw InputError(fmt::format("{}: '{}' is not a feature (the features are: {})", option, name,
                                   fmt::join(feature_names, ", ")));
    if (std::find(out.begin(), out.end(), k) != out.end())
      throw InputError(fmt::format("{}: '{}' is given twice", option, name));
    out.push_back(k);
    pos = end + 1;
  }
  return out;
}

FitResult fit_controller(const TrainingSet& set, const FitOptions& o) {
  const Structure& st = structure(o.structure);
  const bool fixed_grid = st.fixed_grid();
  const std::vector<std::size_t> inputs = o.inputs.empty() ? default_fit_inputs() : o.inputs;
  const std::size_t ni = inputs.size();
  for (std::size_t j : inputs)
    if (j >= feature_count) throw InputError(fmt::format("fit input {} is not a feature index", j));
  if (o.terms < 2 || o.terms > 15) throw InputError(fmt::format("--terms {} is not in 2..15", o.terms));
  if (!(o.range_quantile >= 0.0 && o.range_quantile < 0.5)) throw InputError("range quantile must be in [0, 0.5)");
  FitReport rep;
  for (std::uint8_t h : set.case_heldout) (h ? rep.heldout_cases : rep.training_cases) += 1;
  FitSamples samples;
  std::vector<double>&x = samples.x, &y = samples.y;
  for (std::size_t i = 0; i < set.count(); ++i) {
    if (set.heldout[i]) {
      ++rep.heldout_samples;
      continue;
    }
    ++rep.training_samples;
    samples.w.push_back(set.weight[i]);
    samples.demand.push_back(set.demand[i]);
    samples.push_brake.push_back(set.push_brake_n[i] / set.output_scales[i * output_count + 1]);
    for (std::size_t j : inputs) x.push_back(set.features[i * feature_count + j]);
    for (std::size_t k = 0; k < output_count; ++k)
      y.push_back(set.outputs[i * output_count + k] /
                  (o.fraction_outputs ? set.output_scales[i * output_count + k] : 1.0));
  }
  if (rep.training_samples == 0) throw InputError("the training split has no samples");
  if (fixed_grid && (inputs != grid_fit_inputs(o.structure) || !o.fraction_outputs))
    throw InputError(fmt::format("the {} structure reads exactly the inputs {} and outputs fractions",
                                 to_string(o.structure), grid_input_list(o.structure)));
  if (!(o.label_min_weight > 0.0))
    throw InputError(fmt::format("--label-min-weight: must be > 0 (got {})", o.label_min_weight));
  rep.structure = o.structure;

  const double cpu0 = process_cpu_s(), wall0 = wall_clock_s();
  TermLayout L;
  std::vector<FitVariable> in_vars, out_vars;
  for (std::size_t j = 0; j < ni; ++j) {
    std::vector<double> col(rep.training_samples);
    for (std::size_t i = 0; i < col.size(); ++i) col[i] = x[i * ni + j];
    double lo = quantile(col, o.range_quantile), hi = quantile(col, 1.0 - o.range_quantile);
    if (!(hi - lo > 1e-9 * std::max(1.0, std::fabs(lo)))) {  // a constant feature: any partition around it
      const double w = 0.5 * std::max(1.0, std::fabs(lo));
      lo -= w;
      hi += w;
    }
    L.inputs.push_back({lo, hi, o.terms});
    in_vars.push_back({std::string(feature_names[inputs[j]]), lo, hi, o.terms});
  }
  // Outputs span the data's extremes; fractions their [q, 1 - q] quantiles:
  // where the tyres saturate (snow, ice) the optimiser's steer is many times
  // the friction-limited angle and would stretch the terms over nothing.
  std::vector<double> steer_abs(rep.training_samples), brake_col(rep.training_samples);
  for (std::size_t i = 0; i < rep.training_samples; ++i) {
    steer_abs[i] = std::fabs(y[i * output_count]);
    brake_col[i] = y[i * output_count + 1];
  }
  const double out_q = o.fraction_outputs ? 1.0 - o.range_quantile : 1.0;
  double steer_max = quantile(steer_abs, out_q), brake_max = quantile(brake_col, out_q);
  if (!(steer_max > 1e-6)) steer_max = 0.01;
  if (!(brake_max > 1e-3)) brake_max = 1.0;
  L.outputs = {{-steer_max, steer_max, o.terms}, {0.0, brake_max, o.terms}};
  FixedGrid grid;
  if (fixed_grid) {  // every axis fixed: the features and outputs are already in units of what the tyres allow
    grid = st.grid(set, samples, o, rep);
    L.inputs = grid.inputs;
    L.outputs = grid.outputs;
    steer_max = L.outputs[0].hi;
    brake_max = L.outputs[1].hi;
    for (std::size_t j = 0; j < ni; ++j) in_vars[j] = {in_vars[j].name, L.inputs[j].lo, L.inputs[j].hi, L.inputs[j].n};
  }
  const auto& out_names = o.fraction_outputs ? fraction_output_names : output_names;
  out_vars.clear();
  for (std::size_t k = 0; k < output_count; ++k)
    out_vars.push_back({std::string(out_names[k]), L.outputs[k].lo, L.outputs[k].hi, L.outputs[k].n, 0.0});

  WangMendelOptions wm;
  wm.engine_name = o.engine_name;
  wm.resolution = 100;  // what FIS and FCL can express
  const Engine wm_engine = fixed_grid ? wang_mendel(in_vars, out_vars, grid.cell_x, grid.cell_y, wm)
                                      : wang_mendel(in_vars, out_vars, x, y, wm);
  // Same rules, outputs on symmetric triangles in the widened range.
  std::vector<OutputVariable> outs = wm_engine.outputs();
  for (std::size_t k = 0; k < outs.size(); ++k) {
    outs[k].minimum = L.outputs[k].lo - output_margin * L.outputs[k].spacing();
    outs[k].maximum = L.outputs[k].hi + output_margin * L.outputs[k].spacing();
  }
  Engine rules(o.engine_name, wm_engine.inputs(), std::move(outs), wm_engine.rule_blocks(),
               std::string(st.description));
  const std::vector<double> untuned_genes(L.genes(), 0.5);
  Engine untuned = build_engine(L, rules, untuned_genes);
  rep.rule_count = untuned.rule_count();
  rep.rules_cpu_s = process_cpu_s() - cpu0;
  rep.rules_wall_s = wall_clock_s() - wall0;

  // Tuning on an evenly strided subset of the training samples.
  TuneProblem problem{L, rules, {}, {}, steer_max, brake_max};
  const std::size_t stride =
      std::max<std::size_t>(1, (rep.training_samples + o.tune_samples - 1) / std::max<std::size_t>(1, o.tune_samples));
  for (std::size_t i = 0; i < rep.training_samples; i += stride) {
    problem.x.insert(problem.x.end(), x.begin() + i * ni, x.begin() + (i + 1) * ni);
    problem.y.insert(problem.y.end(), y.begin() + i * output_count, y.begin() + (i + 1) * output_count);
  }
  rep.untuned_fitness = problem.fitness(untuned_genes);
  std::vector<double> best = untuned_genes;
  rep.tuned_fitness = rep.untuned_fitness;
  const double cpu1 = process_cpu_s(), wall1 = wall_clock_s();
  if (o.tune_generations > 0) {
    const DeSettings de = term_tuning_de(o.tune_population, o.tune_generations);
    const DeResult r = differential_evolution(problem, de, o.seed, untuned_genes);
    rep.tune_generations = r.generations;
    rep.tune_evaluations = r.evaluations;
    if (r.best.objective < rep.untuned_fitness) {
      best = r.best_x;
      rep.tuned_fitness = r.best.objective;
    }
  }
  rep.tune_cpu_s = process_cpu_s() - cpu1;
  rep.tune_wall_s = wall_clock_s() - wall1;
  Engine tuned = build_engine(L, rules, best);

  rep.untuned_training = evaluate_engine(untuned, set, set.heldout, 0);
  rep.untuned_heldout = evaluate_engine(untuned, set, set.heldout, 1);
  rep.tuned_training = evaluate_engine(tuned, set, set.heldout, 0);
  rep.tuned_heldout = evaluate_engine(tuned, set, set.heldout, 1);
  return {std::move(untuned), std::move(tuned), rep, L, rules, best};
}

}  // namespace swerve::fuzzy
