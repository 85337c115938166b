#include "generator/optim/de.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "generator/util/error.hpp"
#include "generator/util/random.hpp"

namespace swerve {

namespace {

// The message is built only on failure.
template <class Message>
void require(bool ok, std::string_view key, Message&& problem) {
  if (!ok) throw SettingError("optimiser", std::string(key), problem());
}

bool probability(double p) { return std::isfinite(p) && p >= 0.0 && p <= 1.0; }

void check_problem(const detail::ProblemView& p) {
  // The problem is code, not user input: a bad one is a programming error.
  if (p.dimension == 0) throw std::invalid_argument("differential_evolution: problem dimension is 0");
  if (p.lower.size() != p.dimension || p.upper.size() != p.dimension)
    throw std::invalid_argument("differential_evolution: bounds do not match the dimension");
  for (std::size_t j = 0; j < p.dimension; ++j) {
    if (!std::isfinite(p.lower[j]) || !std::isfinite(p.upper[j]) || p.lower[j] > p.upper[j])
      throw std::invalid_argument(fmt::format("differential_evolution: bad bounds for gene {}", j));
  }
  if (!p.evaluate) throw std::invalid_argument("differential_evolution: no evaluate function");
}

std::size_t best_index(std::span<const Evaluation> evals) {
  std::size_t b = 0;
  for (std::size_t i = 1; i < evals.size(); ++i)
    if (better(evals[i], evals[b])) b = i;
  return b;
}

class Run {
 public:
  Run(const detail::ProblemView& problem, const DeSettings& s, std::uint64_t seed)
      : p_(problem),
        s_(s),
        rng_(seed),
        n_(s.population),
        d_(problem.dimension),
        pop_(n_ * d_),
        batch_(n_ * d_),
        evals_(n_),
        batch_evals_(n_),
        incumbents_(n_),
        fresh_(n_, 0) {}

  DeResult operator()(std::span<const double> initial) {
    const std::size_t seeded = initial.size() / d_;
    for (std::size_t i = 0; i < n_; ++i) {
      auto x = row(pop_, i);
      if (i < seeded) {
        std::copy_n(initial.begin() + static_cast<std::ptrdiff_t>(i * d_), d_, x.begin());
        finish(x);
      } else {
        random_member(x);
      }
    }
    p_.evaluate(pop_, n_, evals_);
    result_.evaluations = n_;
    record(0, 0);
    pick_dead_for_replacement();

    Evaluation reference = evals_[best_index(evals_)];
    std::size_t since_improvement = 0;
    for (;;) {
      const bool found = feasible(reference);
      const std::size_t budget = found && s_.feasible_generations > 0 ? s_.feasible_generations : s_.generations;
      const std::size_t stall =
          found && s_.feasible_stall_generations > 0 ? s_.feasible_stall_generations : s_.stall_generations;
      if (result_.generations >= budget) {
        result_.stop = StopReason::generation_budget;
        break;
      }
      if (stall > 0 && since_improvement >= stall) {
        result_.stop = StopReason::stalled;
        break;
      }
      if (s_.max_evaluations > 0 && result_.evaluations + n_ > s_.max_evaluations) {
        result_.stop = StopReason::evaluation_budget;
        break;
      }
      const std::size_t replaced = generation();
      ++result_.generations;
      result_.evaluations += n_;
      result_.death_replacements += replaced;
      record(result_.generations, replaced);
      pick_dead_for_replacement();

      const Evaluation& now = evals_[best_index(evals_)];
      if (improves(now, reference, s_.stall_tolerance, s_.stall_violation_fraction)) {
        reference = now;
        since_improvement = 0;
      } else {
        ++since_improvement;
      }
    }

    const std::size_t b = best_index(evals_);
    auto bx = row(pop_, b);
    result_.best_x.assign(bx.begin(), bx.end());
    result_.best = evals_[b];
    result_.population = pop_;
    result_.population_evaluations = evals_;
    return std::move(result_);
  }

 private:
  std::span<double> row(std::vector<double>& m, std::size_t i) { return {m.data() + i * d_, d_}; }

  void finish(std::span<double> x) {
    for (std::size_t j = 0; j < d_; ++j) x[j] = std::clamp(x[j], p_.lower[j], p_.upper[j]);
    if (p_.repair) p_.repair(x);
  }

  void random_member(std::span<double> x) {
    for (std::size_t j = 0; j < d_; ++j) x[j] = rng_.uniform(p_.lower[j], p_.upper[j]);
    finish(x);
  }

  // Each dead member gets a fresh random member in the next batch with
  // probability death_replacement (u < p has the same law as the thesis's u > 1 − p).
  void pick_dead_for_replacement() {
    for (std::size_t i = 0; i < n_; ++i) fresh_[i] = evals_[i].dead && rng_.uniform() < s_.death_replacement;
  }

  // Two distinct indices, both different from i, uniformly.
  std::pair<std::size_t, std::size_t> pick_pair(std::size_t i) {
    std::size_t r1 = rng_.index(n_ - 1);
    if (r1 >= i) ++r1;
    std::size_t r2 = rng_.index(n_ - 2);
    const std::size_t a = std::min(i, r1), b = std::max(i, r1);
    if (r2 >= a) ++r2;
    if (r2 >= b) ++r2;
    return {r1, r2};
  }

  void build_trial(std::size_t i, std::size_t base, std::span<double> u) {
    const double f = s_.dither ? rng_.uniform(s_.weight_f_lo, s_.weight_f_hi) : s_.weight_f;
    const auto [r1, r2] = pick_pair(i);
    const std::size_t j_rand = rng_.index(d_);
    const double* xb = pop_.data() + base * d_;
    const double* x1 = pop_.data() + r1 * d_;
    const double* x2 = pop_.data() + r2 * d_;
    const double* xi = pop_.data() + i * d_;
    for (std::size_t j = 0; j < d_; ++j) {
      const bool from_donor = rng_.uniform() < s_.crossover_rate || j == j_rand;
      u[j] = from_donor ? xb[j] + f * (x1[j] - x2[j]) : xi[j];
      if (rng_.uniform() < s_.mutation_rate) u[j] = rng_.uniform(p_.lower[j], p_.upper[j]);
    }
    finish(u);
  }

  std::size_t generation() {
    const std::size_t best = best_index(evals_);
    const bool has_best = !evals_[best].dead;
    for (std::size_t i = 0; i < n_; ++i) {
      auto u = row(batch_, i);
      if (fresh_[i]) {
        random_member(u);
      } else {
        build_trial(i, has_best ? best : rng_.index(n_), u);
      }
    }
    if (p_.evaluate_against) {
      for (std::size_t i = 0; i < n_; ++i) incumbents_[i] = fresh_[i] ? Evaluation{0.0, 0.0, true} : evals_[i];
      p_.evaluate_against(batch_, n_, incumbents_, batch_evals_);
    } else {
      p_.evaluate(batch_, n_, batch_evals_);
    }
    std::size_t replaced = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      if (fresh_[i] || better(batch_evals_[i], evals_[i])) {
        auto u = row(batch_, i);
        std::copy(u.begin(), u.end(), row(pop_, i).begin());
        evals_[i] = batch_evals_[i];
        replaced += fresh_[i];
      }
    }
    return replaced;
  }

  void record(std::size_t generation, std::size_t replaced) {
    const Evaluation& b = evals_[best_index(evals_)];
    DeGeneration g;
    g.generation = generation;
    g.best_objective = b.objective;
    g.best_violation = b.violation;
    g.best_feasible = feasible(b);
    g.best_alive = !b.dead;
    g.dead = static_cast<std::size_t>(
        std::count_if(evals_.begin(), evals_.end(), [](const Evaluation& e) { return e.dead; }));
    g.replaced = replaced;
    g.evaluations = result_.evaluations;
    result_.history.push_back(g);
  }

  const detail::ProblemView& p_;
  const DeSettings& s_;
  Rng rng_;
  std::size_t n_, d_;
  std::vector<double> pop_, batch_;
  std::vector<Evaluation> evals_, batch_evals_, incumbents_;
  std::vector<char> fresh_;
  DeResult result_;
};

}  // namespace

void validate(const DeSettings& s) {
  require(s.population >= 3, "population", [&] { return fmt::format("must be at least 3 (got {})", s.population); });
  require(std::isfinite(s.weight_f) && s.weight_f > 0.0 && s.weight_f <= 2.0, "weight_f",
          [&] { return fmt::format("must be in (0, 2] (got {})", s.weight_f); });
  require(std::isfinite(s.weight_f_lo) && s.weight_f_lo > 0.0 && s.weight_f_lo <= 2.0, "weight_f_lo",
          [&] { return fmt::format("must be in (0, 2] (got {})", s.weight_f_lo); });
  require(std::isfinite(s.weight_f_hi) && s.weight_f_hi > 0.0 && s.weight_f_hi <= 2.0, "weight_f_hi",
          [&] { return fmt::format("must be in (0, 2] (got {})", s.weight_f_hi); });
  require(s.weight_f_lo <= s.weight_f_hi, "weight_f_lo",
          [&] { return fmt::format("must not exceed weight_f_hi (got {:g} > {:g})", s.weight_f_lo, s.weight_f_hi); });
  require(probability(s.crossover_rate), "crossover_rate",
          [&] { return fmt::format("must be in [0, 1] (got {})", s.crossover_rate); });
  require(probability(s.mutation_rate), "mutation_rate",
          [&] { return fmt::format("must be in [0, 1] (got {})", s.mutation_rate); });
  require(probability(s.death_replacement), "death_replacement",
          [&] { return fmt::format("must be in [0, 1] (got {})", s.death_replacement); });
  require(s.stall_violation_fraction >= 0.0 && s.stall_violation_fraction < 1.0, "stall_violation_fraction",
          [&] { return fmt::format("must be in [0, 1) (got {})", s.stall_violation_fraction); });
  require(std::isfinite(s.stall_tolerance) && s.stall_tolerance >= 0.0, "stall_tolerance",
          [&] { return fmt::format("must be finite and >= 0 (got {})", s.stall_tolerance); });
  require(s.max_evaluations == 0 || s.max_evaluations >= s.population, "max_evaluations", [&] {
    return fmt::format("must be 0 (no budget) or at least the population {} (got {})", s.population, s.max_evaluations);
  });
}

std::string_view to_string(StopReason reason) noexcept {
  switch (reason) {
    case StopReason::generation_budget: return "generation_budget";
    case StopReason::stalled: return "stalled";
    case StopReason::evaluation_budget: return "evaluation_budget";
  }
  return "unknown";
}

namespace detail {

DeResult run_differential_evolution(const ProblemView& problem, const DeSettings& settings, std::uint64_t seed,
                                    std::span<const double> initial_members) {
  validate(settings);
  check_problem(problem);
  if (initial_members.size() % problem.dimension != 0)
    throw InputError(fmt::format("optimiser initial members: {} values are not a whole number of {}-gene members",
                                 initial_members.size(), problem.dimension));
  if (initial_members.size() / problem.dimension > settings.population)
    throw InputError(fmt::format("optimiser initial members: {} members exceed the population {}",
                                 initial_members.size() / problem.dimension, settings.population));
  for (double v : initial_members)
    if (!std::isfinite(v)) throw InputError("optimiser initial members: a gene is not a finite number");
  return Run(problem, settings, seed)(initial_members);
}

}  // namespace detail

}  // namespace swerve
