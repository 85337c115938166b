#include "generator/optim/cmaes.hpp"

#include <fmt/core.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "generator/util/error.hpp"
#include "generator/util/random.hpp"

namespace swerve {

void validate(const CmaesSettings& s) {
  auto require = [](bool ok, const char* key, const std::string& what) {
    if (!ok) throw SettingError("solve", key, what);
  };
  require(s.lambda >= 4, "refine_lambda", fmt::format("must be at least 4 (got {})", s.lambda));
  require(std::isfinite(s.stall_tolerance) && s.stall_tolerance >= 0.0, "refine_stall_tolerance",
          fmt::format("must be finite and >= 0 (got {})", s.stall_tolerance));
  require(std::isfinite(s.spread) && s.spread > 0.0, "refine_spread", fmt::format("must be > 0 (got {})", s.spread));
  require(std::isfinite(s.min_spread) && s.min_spread >= 0.0, "refine_min_spread",
          fmt::format("must be >= 0 (got {})", s.min_spread));
  require(std::isfinite(s.min_step) && s.min_step >= 0.0, "refine_min_step",
          fmt::format("must be >= 0 (got {})", s.min_step));
}

namespace detail {

CmaesResult run_cmaes(const ProblemView& p, const CmaesSettings& s, std::uint64_t seed, std::span<const double> start,
                      const Evaluation& start_evaluation, std::span<const double> population) {
  validate(s);
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  const std::size_t n = p.dimension, lambda = s.lambda, mu = lambda / 2;
  if (start.size() != n) throw std::invalid_argument("cmaes_refine: the start does not match the dimension");
  if (population.size() % n != 0) throw std::invalid_argument("cmaes_refine: the population is not whole members");
  const double dn = static_cast<double>(n);

  // Hansen's defaults.
  VectorXd w(mu);
  for (std::size_t i = 0; i < mu; ++i) w[i] = std::log(static_cast<double>(mu) + 0.5) - std::log(i + 1.0);
  w /= w.sum();
  const double mu_eff = 1.0 / w.squaredNorm();
  const double c_sigma = (mu_eff + 2.0) / (dn + mu_eff + 5.0);
  const double d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff - 1.0) / (dn + 1.0)) - 1.0) + c_sigma;
  const double c_c = (4.0 + mu_eff / dn) / (dn + 4.0 + 2.0 * mu_eff / dn);
  const double c_1 = 2.0 / ((dn + 1.3) * (dn + 1.3) + mu_eff);
  const double c_mu = std::min(1.0 - c_1, 2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((dn + 2.0) * (dn + 2.0) + mu_eff));
  const double chi_n = std::sqrt(dn) * (1.0 - 1.0 / (4.0 * dn) + 1.0 / (21.0 * dn * dn));

  // The start's covariance: the population's, each gene's deviation at least min_spread.
  const std::size_t k = population.size() / n;
  MatrixXd C = MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  if (k >= 2) {
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> X(
        population.data(), static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(n));
    const MatrixXd centred = X.rowwise() - X.colwise().mean();
    C = centred.transpose() * centred / static_cast<double>(k - 1);
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double range = p.upper[j] - p.lower[j];
    const auto jj = static_cast<Eigen::Index>(j);
    C(jj, jj) += (s.min_spread * range) * (s.min_spread * range);
  }
  C *= s.spread * s.spread;
  double sigma = 1.0;

  VectorXd m = Eigen::Map<const VectorXd>(start.data(), static_cast<Eigen::Index>(n));
  VectorXd p_sigma = VectorXd::Zero(static_cast<Eigen::Index>(n)), p_c = p_sigma;
  MatrixXd B, invsqrtC;
  VectorXd D;
  auto decompose = [&] {
    C = 0.5 * (C + C.transpose());
    Eigen::SelfAdjointEigenSolver<MatrixXd> eig(C);
    D = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
    B = eig.eigenvectors();
    invsqrtC = B * D.cwiseInverse().asDiagonal() * B.transpose();
  };
  decompose();

  CmaesResult r;
  r.best_x.assign(start.begin(), start.end());
  r.best = start_evaluation;
  auto record = [&] {
    DeGeneration g;
    g.generation = r.generations;
    g.best_objective = r.best.objective;
    g.best_violation = r.best.violation;
    g.best_feasible = feasible(r.best);
    g.best_alive = !r.best.dead;
    g.evaluations = r.evaluations;
    r.history.push_back(g);
  };
  record();

  Gaussian normal(seed);
  std::vector<double> batch(lambda * n);
  std::vector<Evaluation> evals(lambda);
  std::vector<std::size_t> order(lambda);
  MatrixXd Y(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(lambda));
  Evaluation reference = r.best;
  std::size_t since_improvement = 0;
  while (r.generations < s.generations) {
    if (s.stall_generations > 0 && since_improvement >= s.stall_generations) break;
    if (sigma * D.maxCoeff() < s.min_step) break;
    for (std::size_t i = 0; i < lambda; ++i) {
      VectorXd z(static_cast<Eigen::Index>(n));
      for (std::size_t j = 0; j < n; ++j) z[static_cast<Eigen::Index>(j)] = normal();
      const VectorXd x = m + sigma * (B * D.asDiagonal() * z);
      std::span<double> row(batch.data() + i * n, n);
      for (std::size_t j = 0; j < n; ++j) row[j] = std::clamp(x[static_cast<Eigen::Index>(j)], p.lower[j], p.upper[j]);
      if (p.repair) p.repair(row);
      for (std::size_t j = 0; j < n; ++j)
        Y(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) =
            (row[j] - m[static_cast<Eigen::Index>(j)]) / sigma;
    }
    p.evaluate(batch, lambda, evals);
    r.evaluations += lambda;
    ++r.generations;
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return better(evals[a], evals[b]); });
    if (better(evals[order[0]], r.best)) {
      r.best = evals[order[0]];
      r.best_x.assign(batch.begin() + static_cast<std::ptrdiff_t>(order[0] * n),
                      batch.begin() + static_cast<std::ptrdiff_t>((order[0] + 1) * n));
    }
    if (improves(r.best, reference, s.stall_tolerance)) {
      reference = r.best;
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
    record();

    VectorXd y_w = VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < mu; ++i)
      y_w += w[static_cast<Eigen::Index>(i)] * Y.col(static_cast<Eigen::Index>(order[i]));
    m += sigma * y_w;
    p_sigma = (1.0 - c_sigma) * p_sigma + std::sqrt(c_sigma * (2.0 - c_sigma) * mu_eff) * (invsqrtC * y_w);
    const double gen = static_cast<double>(r.generations);
    const bool h_sigma =
        p_sigma.norm() / std::sqrt(1.0 - std::pow(1.0 - c_sigma, 2.0 * gen)) < (1.4 + 2.0 / (dn + 1.0)) * chi_n;
    p_c = (1.0 - c_c) * p_c + (h_sigma ? std::sqrt(c_c * (2.0 - c_c) * mu_eff) : 0.0) * y_w;
    MatrixXd rank_mu = MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < mu; ++i) {
      const auto col = Y.col(static_cast<Eigen::Index>(order[i]));
      rank_mu += w[static_cast<Eigen::Index>(i)] * col * col.transpose();
    }
    const double lost = h_sigma ? 0.0 : c_c * (2.0 - c_c);
    C = (1.0 - c_1 - c_mu) * C + c_1 * (p_c * p_c.transpose() + lost * C) + c_mu * rank_mu;
    sigma *= std::exp((c_sigma / d_sigma) * (p_sigma.norm() / chi_n - 1.0));
    decompose();
  }
  return r;
}

}  // namespace detail

}  // namespace swerve
