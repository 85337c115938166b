#include "generator/manoeuvre/polish.hpp"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "generator/util/error.hpp"
#include "generator/util/named.hpp"

namespace swerve {

namespace {

constexpr double kInfeasibleFloor = 1e3;

double scalar(const Evaluation& e) {
  if (e.dead || !std::isfinite(e.objective) || !std::isfinite(e.violation)) return 2.0 * kInfeasibleFloor;
  return e.violation <= 0.0 ? e.objective : kInfeasibleFloor + e.violation;
}

nlopt_algorithm algorithm(PolishMethod m) {
  switch (m) {
    case PolishMethod::cobyla:
    case PolishMethod::cobyla_constraints: return NLOPT_LN_COBYLA;
    case PolishMethod::sbplx: return NLOPT_LN_SBPLX;
    default: return NLOPT_LN_BOBYQA;
  }
}

// Every evaluation counts against the budget; the best member seen is the result.
void record(PolishResult& best, const Evaluation& e, const std::vector<double>& genes) {
  ++best.evaluations;
  if (better(e, best.evaluation)) {
    best.evaluation = e;
    best.genes = genes;
  }
}

struct Objective {
  const ManoeuvreProblem& problem;
  PolishResult& best;
  std::vector<double> repaired;

  double operator()(const double* x) {
    repaired.assign(x, x + problem.dimension());
    problem.repair(repaired);
    // Cut short once it cannot beat the best so far: its value is then a
    // bound that is still worse than the best, which is all NLopt needs of it.
    Evaluation e;
    problem.evaluate_against(repaired, 1, std::span<const Evaluation>(&best.evaluation, 1),
                             std::span<Evaluation>(&e, 1));
    record(best, e, repaired);
    return scalar(e);
  }
};

// The objective and the signed success constraints of one member, simulated
// once for both: NLopt asks for them one after the other at the same point.
struct Constrained {
  const ManoeuvreProblem& problem;
  PolishResult& best;
  std::vector<double> at, repaired;
  double objective = 0.0;
  std::array<double, success_constraint_count> constraints{};

  void simulate(const double* x) {
    const std::size_t n = problem.dimension();
    if (at.size() == n && std::equal(at.begin(), at.end(), x)) return;
    at.assign(x, x + n);
    repaired = at;
    problem.repair(repaired);
    const MemberResult r = problem.simulate_members(repaired, 1).front();
    record(best, r.assessment.evaluation, repaired);
    objective = std::isfinite(r.assessment.objective) ? r.assessment.objective : 2.0 * kInfeasibleFloor;
    constraints = success_constraints(r.metrics, problem.objective());
    for (double& c : constraints)
      if (!std::isfinite(c)) c = kInfeasibleFloor;
  }
};

double constrained_objective(unsigned, const double* x, double*, void* data) {
  auto& c = *static_cast<Constrained*>(data);
  c.simulate(x);
  return c.objective;
}

void constrained_constraints(unsigned m, double* result, unsigned, const double* x, double*, void* data) {
  auto& c = *static_cast<Constrained*>(data);
  c.simulate(x);
  std::copy_n(c.constraints.begin(), m, result);
}

double call(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free methods only
  return (*static_cast<Objective*>(data))(x);
}

}  // namespace

namespace {
constexpr Named<PolishMethod> polish_methods[] = {{PolishMethod::none, "none"},
                                                  {PolishMethod::bobyqa, "bobyqa"},
                                                  {PolishMethod::cobyla, "cobyla"},
                                                  {PolishMethod::sbplx, "sbplx"},
                                                  {PolishMethod::cobyla_constraints, "cobyla_constraints"}};
}  // namespace

std::string_view to_string(PolishMethod m) { return name_of(polish_methods, m); }
std::vector<std::string_view> polish_method_names() { return names_of(polish_methods); }
PolishMethod parse_polish_method(std::string_view name, std::string_view where) {
  return parse_named(polish_methods, name, where, "polish method");
}

void validate(const PolishSettings& s) {
  if (s.method != PolishMethod::none && !(s.max_evaluations >= 1 && s.max_evaluations <= 1000000))
    throw InputError(fmt::format("polish_evaluations: must be between 1 and 1000000 (got {})", s.max_evaluations));
  if (!(s.initial_step > 0.0 && s.initial_step <= 0.5))
    throw InputError(fmt::format("polish_initial_step: must be in (0, 0.5] (got {:g})", s.initial_step));
  if (!(s.step_s >= 1e-4 && s.step_s <= 0.01))
    throw InputError(fmt::format("polish_step_s: must be between 0.0001 and 0.01 s (got {:g})", s.step_s));
}

PolishResult polish(const ManoeuvreProblem& problem, std::span<const double> start, const Evaluation& start_evaluation,
                    const PolishSettings& s) {
  validate(s);
  PolishResult best{std::vector<double>(start.begin(), start.end()), start_evaluation, 0};
  if (s.method == PolishMethod::none) return best;
  const unsigned n = static_cast<unsigned>(problem.dimension());
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(algorithm(s.method), n), nlopt_destroy);
  if (!opt) throw std::runtime_error("nlopt_create failed");
  const auto [lower, upper] = problem.get_bounds();
  nlopt_set_lower_bounds(opt.get(), lower.data());
  nlopt_set_upper_bounds(opt.get(), upper.data());
  std::vector<double> x(start.begin(), start.end()), step(n, s.initial_step);
  for (unsigned j = 0; j < n; ++j) x[j] = std::clamp(x[j], lower[j], upper[j]);
  nlopt_set_initial_step(opt.get(), step.data());
  nlopt_set_maxeval(opt.get(), static_cast<int>(s.max_evaluations));
  nlopt_set_xtol_abs1(opt.get(), 1e-7);
  Objective objective{problem, best, {}};
  Constrained constrained{problem, best, {}, {}};
  if (s.method == PolishMethod::cobyla_constraints) {
    nlopt_set_min_objective(opt.get(), constrained_objective, &constrained);
    const std::vector<double> tolerances(success_constraint_count, 0.0);
    nlopt_add_inequality_mconstraint(opt.get(), success_constraint_count, constrained_constraints, &constrained,
                                     tolerances.data());
  } else {
    nlopt_set_min_objective(opt.get(), call, &objective);
  }
  double value = 0.0;
  // Any NLopt status is fine: the best member seen is kept by the objective.
  nlopt_optimize(opt.get(), x.data(), &value);
  return best;
}

}  // namespace swerve
