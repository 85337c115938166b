#include "fuzzy/learn/partition.hpp"

#include <fmt/core.h>

#include <cmath>

#include "generator/util/error.hpp"

namespace swerve::fuzzy {

std::vector<std::string> partition_term_names(std::size_t n) {
  switch (n) {
    case 2: return {"low", "high"};
    case 3: return {"low", "medium", "high"};
    case 5: return {"very_low", "low", "medium", "high", "very_high"};
    case 7: return {"lowest", "very_low", "low", "medium", "high", "very_high", "highest"};
    default: break;
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back(fmt::format("mf{}", i + 1));
  return names;
}

std::vector<Term> uniform_partition(double minimum, double maximum, std::size_t n) {
  if (n < 2) throw InputError(fmt::format("a partition needs at least 2 terms, got {}", n));
  if (!(std::isfinite(minimum) && std::isfinite(maximum) && minimum < maximum)) {
    throw InputError(fmt::format("partition range [{}, {}] must be finite with minimum < maximum", minimum, maximum));
  }
  // Centres computed from the ends, so the last is exactly `maximum`.
  std::vector<double> c(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(n - 1);
    c[k] = k + 1 == n ? maximum : minimum + f * (maximum - minimum);
  }
  return partition_from_centres(c);
}

std::vector<Term> partition_from_centres(const std::vector<double>& c) {
  const std::size_t n = c.size();
  if (n < 2) throw InputError(fmt::format("a partition needs at least 2 terms, got {}", n));
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (!(std::isfinite(c[k]) && std::isfinite(c[k + 1]) && c[k] < c[k + 1])) {
      throw InputError(fmt::format("partition centres must be finite and increasing, got {} then {}", c[k], c[k + 1]));
    }
  }
  const auto names = partition_term_names(n);
  std::vector<Term> terms;
  terms.push_back({names[0], Trapezoid{-infinity, -infinity, c[0], c[1]}});
  for (std::size_t k = 1; k + 1 < n; ++k) terms.push_back({names[k], Triangle{c[k - 1], c[k], c[k + 1]}});
  terms.push_back({names[n - 1], Trapezoid{c[n - 2], c[n - 1], infinity, infinity}});
  return terms;
}

std::size_t best_term(const std::vector<Term>& terms, double x, double& membership_out) {
  std::size_t best = 0;
  double best_mu = -1.0;
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const double mu = membership(terms[t].shape, x);
    if (mu > best_mu) {
      best_mu = mu;
      best = t;
    }
  }
  membership_out = best_mu;
  return best;
}

}  // namespace swerve::fuzzy
