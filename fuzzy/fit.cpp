#include "fuzzy/fit.hpp"

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "fuzzy/partition.hpp"
#include "fuzzy/wang_mendel.hpp"
#include "generator/optim/de.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double centre_travel = 0.4;    // of a spacing, each side
constexpr double output_margin = 2.5;    // output range beyond the end centres, in spacings

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// A variable's baseline centres and spacing.
struct Axis {
  double lo, hi;
  std::size_t n;
  double spacing() const { return (hi - lo) / static_cast<double>(n - 1); }
  double base(std::size_t k) const { return k + 1 == n ? hi : lo + spacing() * static_cast<double>(k); }
  std::vector<double> centres(std::span<const double> genes) const {
    std::vector<double> c(n);
    for (std::size_t k = 0; k < n; ++k) c[k] = base(k) + 2.0 * centre_travel * (genes[k] - 0.5) * spacing();
    return c;
  }
};

// Output terms: symmetric triangles on the centres (the ends mirrored
// outwards), inside a range widened by output_margin spacings.
std::vector<Term> output_terms(const std::vector<double>& c) {
  const auto names = partition_term_names(c.size());
  std::vector<Term> terms;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double left = k > 0 ? c[k] - c[k - 1] : c[1] - c[0];
    const double right = k + 1 < c.size() ? c[k + 1] - c[k] : c[k] - c[k - 1];
    const double half = std::min(left, right);  // symmetric: a lone rule's centroid is the centre
    terms.push_back({names[k], Triangle{c[k] - half, c[k], c[k] + half}});
  }
  return terms;
}

struct Layout {
  std::vector<Axis> inputs, outputs;
  std::size_t genes() const { return (inputs.size() + outputs.size()) * inputs.front().n; }
};

Engine build(const Layout& L, const Engine& rules, std::span<const double> genes) {
  std::vector<InputVariable> in = rules.inputs();
  std::vector<OutputVariable> out = rules.outputs();
  std::size_t g = 0;
  for (std::size_t j = 0; j < in.size(); ++j) {
    in[j].terms = partition_from_centres(L.inputs[j].centres(genes.subspan(g, L.inputs[j].n)));
    // Wide enough for the end centres' travel (the range is only a declaration: inputs are not clamped).
    in[j].minimum = L.inputs[j].lo - centre_travel * L.inputs[j].spacing();
    in[j].maximum = L.inputs[j].hi + centre_travel * L.inputs[j].spacing();
    g += L.inputs[j].n;
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].terms = output_terms(L.outputs[k].centres(genes.subspan(g, L.outputs[k].n)));
    g += L.outputs[k].n;
  }
  return Engine(rules.name(), std::move(in), std::move(out), rules.rule_blocks(), rules.description());
}

// The tuning objective: RMSE of each output over its training scale, summed.
struct TuneProblem {
  const Layout& layout;
  const Engine& rules;
  std::vector<double> x, y;  // the tuning samples
  double steer_scale, brake_scale;

  std::size_t dimension() const { return layout.genes(); }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const {
    return {std::vector<double>(dimension(), 0.0), std::vector<double>(dimension(), 1.0)};
  }
  double fitness(std::span<const double> genes) const {
    const Engine e = build(layout, rules, genes);
    Workspace ws = e.make_workspace();
    double s2 = 0.0, b2 = 0.0, out[output_count];
    const std::size_t n = y.size() / output_count;
    for (std::size_t i = 0; i < n; ++i) {
      e.process(&x[i * feature_count], out, ws);
      const double ds = out[0] - y[i * output_count], db = out[1] - y[i * output_count + 1];
      s2 += ds * ds;
      b2 += db * db;
    }
    return std::sqrt(s2 / n) / steer_scale + std::sqrt(b2 / n) / brake_scale;
  }
  void evaluate(std::span<const double> members, std::size_t count, std::span<Evaluation> result) const {
    const std::size_t d = dimension();
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
      result[i] = Evaluation{fitness(members.subspan(i * d, d)), 0.0, false};
    });
  }
};

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ErrorFigures evaluate_engine(const Engine& engine, const TrainingSet& set, std::span<const std::uint8_t> mask,
                             std::uint8_t want) {
  // A copy that answers NaN where no rule fires tells coverage; the answer
  // used for the error is then the engine's own default there.
  std::vector<OutputVariable> out = engine.outputs();
  for (auto& o : out) o.default_value = nan;
  const Engine probe(engine.name(), engine.inputs(), std::move(out), engine.rule_blocks());
  Workspace ws = probe.make_workspace();
  ErrorFigures e;
  double s2 = 0.0, b2 = 0.0, y[output_count];
  std::size_t covered = 0;
  for (std::size_t i = 0; i < set.count(); ++i) {
    if (!mask.empty() && mask[i] != want) continue;
    probe.process(&set.features[i * feature_count], y, ws);
    bool fired = true;
    for (std::size_t k = 0; k < output_count; ++k) {
      if (std::isnan(y[k])) {
        y[k] = engine.outputs()[k].default_value;
        fired = false;
      }
    }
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

FitResult fit_controller(const TrainingSet& set, const FitOptions& o) {
  if (o.terms < 2 || o.terms > 15) throw InputError(fmt::format("--terms {} is not in 2..15", o.terms));
  if (!(o.range_quantile >= 0.0 && o.range_quantile < 0.5)) throw InputError("range quantile must be in [0, 0.5)");
  FitReport rep;
  for (std::uint8_t h : set.case_heldout) (h ? rep.heldout_cases : rep.training_cases) += 1;
  std::vector<double> x, y;
  for (std::size_t i = 0; i < set.count(); ++i) {
    if (set.heldout[i]) {
      ++rep.heldout_samples;
      continue;
    }
    ++rep.training_samples;
    x.insert(x.end(), set.features.begin() + i * feature_count, set.features.begin() + (i + 1) * feature_count);
    y.insert(y.end(), set.outputs.begin() + i * output_count, set.outputs.begin() + (i + 1) * output_count);
  }
  if (rep.training_samples == 0) throw InputError("the training split has no samples");

  const double cpu0 = cpu_seconds(), wall0 = wall_seconds();
  Layout L;
  std::vector<FitVariable> in_vars, out_vars;
  for (std::size_t j = 0; j < feature_count; ++j) {
    std::vector<double> col(rep.training_samples);
    for (std::size_t i = 0; i < col.size(); ++i) col[i] = x[i * feature_count + j];
    double lo = quantile(col, o.range_quantile), hi = quantile(col, 1.0 - o.range_quantile);
    if (!(hi - lo > 1e-9 * std::max(1.0, std::fabs(lo)))) {  // a constant feature: any partition around it
      const double w = 0.5 * std::max(1.0, std::fabs(lo));
      lo -= w;
      hi += w;
    }
    L.inputs.push_back({lo, hi, o.terms});
    in_vars.push_back({std::string(feature_names[j]), lo, hi, o.terms});
  }
  double steer_max = 0.0, brake_max = 0.0;
  for (std::size_t i = 0; i < rep.training_samples; ++i) {
    steer_max = std::max(steer_max, std::fabs(y[i * output_count]));
    brake_max = std::max(brake_max, y[i * output_count + 1]);
  }
  if (!(steer_max > 1e-6)) steer_max = 0.01;
  if (!(brake_max > 1e-3)) brake_max = 1.0;
  L.outputs = {{-steer_max, steer_max, o.terms}, {0.0, brake_max, o.terms}};
  out_vars = {{"steer_rad", -steer_max, steer_max, o.terms, 0.0}, {"brake_n", 0.0, brake_max, o.terms, 0.0}};

  WangMendelOptions wm;
  wm.engine_name = o.engine_name;
  wm.resolution = 100;  // what FIS and FCL can express
  const Engine wm_engine = wang_mendel(in_vars, out_vars, x, y, wm);
  // Same rules, outputs on symmetric triangles in the widened range.
  std::vector<OutputVariable> outs = wm_engine.outputs();
  for (std::size_t k = 0; k < outs.size(); ++k) {
    outs[k].minimum = L.outputs[k].lo - output_margin * L.outputs[k].spacing();
    outs[k].maximum = L.outputs[k].hi + output_margin * L.outputs[k].spacing();
  }
  const Engine rules(o.engine_name, wm_engine.inputs(), std::move(outs), wm_engine.rule_blocks(),
                     "Mamdani controller fitted by swerve fit (Wang-Mendel, tuned by DE); inputs side-normalised to a left evasion");
  const std::vector<double> baseline_genes(L.genes(), 0.5);
  Engine baseline = build(L, rules, baseline_genes);
  rep.rule_count = baseline.rule_count();
  rep.wang_mendel_cpu_s = cpu_seconds() - cpu0;
  rep.wang_mendel_wall_s = wall_seconds() - wall0;

  // Tuning on an evenly strided subset of the training samples.
  TuneProblem problem{L, rules, {}, {}, steer_max, brake_max};
  const std::size_t stride = std::max<std::size_t>(1, (rep.training_samples + o.tune_samples - 1) / std::max<std::size_t>(1, o.tune_samples));
  for (std::size_t i = 0; i < rep.training_samples; i += stride) {
    problem.x.insert(problem.x.end(), x.begin() + i * feature_count, x.begin() + (i + 1) * feature_count);
    problem.y.insert(problem.y.end(), y.begin() + i * output_count, y.begin() + (i + 1) * output_count);
  }
  rep.baseline_fitness = problem.fitness(baseline_genes);
  std::vector<double> best = baseline_genes;
  rep.tuned_fitness = rep.baseline_fitness;
  const double cpu1 = cpu_seconds(), wall1 = wall_seconds();
  if (o.tune_generations > 0) {
    DeSettings de;
    de.population = std::max<std::size_t>(o.tune_population, 4);
    de.generations = o.tune_generations;
    de.dither = true;
    de.crossover_rate = 0.3;   // move a few centres at a time
    de.mutation_rate = 0.02;
    de.stall_generations = 0;  // run the budget asked for
    const DeResult r = differential_evolution(problem, de, o.seed, baseline_genes);
    rep.tune_generations = r.generations;
    rep.tune_evaluations = r.evaluations;
    if (r.best.objective < rep.baseline_fitness) {
      best = r.best_x;
      rep.tuned_fitness = r.best.objective;
    }
  }
  rep.tune_cpu_s = cpu_seconds() - cpu1;
  rep.tune_wall_s = wall_seconds() - wall1;
  Engine tuned = build(L, rules, best);

  rep.baseline_training = evaluate_engine(baseline, set, set.heldout, 0);
  rep.baseline_heldout = evaluate_engine(baseline, set, set.heldout, 1);
  rep.tuned_training = evaluate_engine(tuned, set, set.heldout, 0);
  rep.tuned_heldout = evaluate_engine(tuned, set, set.heldout, 1);
  return {std::move(baseline), std::move(tuned), rep};
}

}  // namespace swerve::fuzzy
