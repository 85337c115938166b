#include "generator/manoeuvre/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "generator/manoeuvre/seeds.hpp"

namespace swerve {

std::string_view to_string(LabelSource s) {
  switch (s) {
    case LabelSource::search: return "search";
    case LabelSource::full_brake: return "full-brake";
    case LabelSource::steer_only: return "steer-only";
    case LabelSource::brake_then_steer: return "brake-then-steer";
    case LabelSource::continuation: return "continuation";
  }
  return "?";
}

namespace {

// The families' scans. steer-only: windows (multiples of P) x amplitudes (of
// the friction-limited angle); brake-then-steer: the share of P braked first x
// windows x amplitudes.
constexpr double steer_only_windows[] = {1.4, 1.7, 2.0, 2.4, 2.8, 3.3, 3.9, 4.6};
constexpr double steer_only_amplitudes[] = {0.6, 0.8, 1.0, 1.25};
constexpr double brake_shares[] = {0.15, 0.3, 0.45, 0.6, 0.75};
constexpr double brake_then_steer_windows[] = {1.2, 1.7, 2.3, 3.0, 4.0};
constexpr double brake_then_steer_amplitudes[] = {0.8, 1.0};

struct Member {
  const EncodingSettings& e;
  GeneLayout g = gene_layout(e);
  std::vector<double> genes = std::vector<double>(g.count, 0.0);

  // The template over [start, end] (seconds), at `amplitude_rad` towards `side`.
  void steer(double start_s, double end_s, double amplitude_rad, double side) {
    genes[g.st1] = start_s / e.horizon_s;
    genes[g.st2] = end_s / e.horizon_s;
    for (std::size_t k = 0; k < g.sp_count; ++k) {
      const double u = static_cast<double>(k + 1) / static_cast<double>(g.sp_count + 1);
      const double rad = side * amplitude_rad * out_and_back(u);
      genes[g.sp_begin + k] = std::clamp(0.5 * (rad / e.steer_max_rad + 1.0), 0.0, 1.0);
    }
  }
  // No steer: every knot at zero, the window anywhere around P.
  void no_steer(double p) {
    genes[g.st1] = 0.0;
    genes[g.st2] = std::isfinite(p) ? std::min(0.98, 2.0 * p) : 0.5;
    for (std::size_t k = 0; k < g.sp_count; ++k) genes[g.sp_begin + k] = 0.5;
  }
  // Full braking from 0, held until `until_s`, then released.
  void brake_until(double until_s) {
    genes[g.bt1] = 0.0;
    genes[g.bt2] = 0.0;
    genes[g.bt3] = std::clamp(until_s / e.horizon_s, 0.0, 1.0);
    genes[g.bp1] = 1.0;
  }
  void append_to(std::vector<double>& out) {
    hold_start_genes(genes, e);
    repair(genes, e);
    out.insert(out.end(), genes.begin(), genes.end());
  }
};

}  // namespace

std::vector<double> baseline_family(LabelSource family, const EncodingSettings& e, double friction_steer_rad,
                                    double mu_g_mps2, double speed_mps, PassSide pass_side) {
  const double T = e.horizon_s;
  const double p = e.collision_time_s / T;  // P, a fraction of T; inf if none
  const double P = std::isfinite(p) ? std::clamp(p, 0.02, 0.5) * T : 0.25 * T;
  const double side = side_sign(pass_side);
  const double latest_end = 0.98 * T;
  std::vector<double> out;
  switch (family) {
    case LabelSource::search:
    case LabelSource::continuation: break;
    case LabelSource::full_brake: {
      Member m{e};
      m.no_steer(p);
      m.brake_until(T);
      m.append_to(out);
      break;
    }
    case LabelSource::steer_only: {
      // Peak lateral offset at half the window: from just before P (pass at
      // the peak) to well after it (hold the offset while passing).
      for (double window : steer_only_windows)
        for (double amplitude : steer_only_amplitudes) {
          Member m{e};
          m.steer(0.0, std::min(latest_end, window * P), amplitude * friction_steer_rad, side);
          m.append_to(out);
        }
      break;
    }
    case LabelSource::brake_then_steer: {
      for (double brake_share : brake_shares) {
        const double t_b = brake_share * P;
        const double v_left = std::max(1.0, speed_mps - mu_g_mps2 * t_b);
        const double steer_rad = friction_steer_rad * (speed_mps * speed_mps) / (v_left * v_left);
        for (double window : brake_then_steer_windows)
          for (double amplitude : brake_then_steer_amplitudes) {
            Member m{e};
            m.steer(t_b, std::min(latest_end, t_b + window * (P - t_b)), amplitude * steer_rad, side);
            m.brake_until(std::max(0.0, t_b - e.brake_release_s));
            m.append_to(out);
          }
      }
      break;
    }
  }
  return out;
}

std::size_t baseline_member_count() {
  return 1 + std::size(steer_only_windows) * std::size(steer_only_amplitudes) +
         std::size(brake_shares) * std::size(brake_then_steer_windows) * std::size(brake_then_steer_amplitudes);
}

std::vector<Baseline> best_baselines(const ManoeuvreProblem& problem, double friction_steer_rad, double mu_g_mps2,
                                     double speed_mps, PassSide side) {
  const std::size_t n = problem.dimension();
  std::vector<Baseline> out;
  for (LabelSource source : baseline_sources) {
    const std::vector<double> members =
        baseline_family(source, problem.encoding(), friction_steer_rad, mu_g_mps2, speed_mps, side);
    const std::size_t count = members.size() / n;
    std::vector<Evaluation> evals(count);
    problem.evaluate(members, count, evals);
    std::size_t best = 0;
    for (std::size_t i = 1; i < count; ++i)
      if (better(evals[i], evals[best])) best = i;
    out.push_back({source,
                   std::vector<double>(members.begin() + static_cast<std::ptrdiff_t>(best * n),
                                       members.begin() + static_cast<std::ptrdiff_t>((best + 1) * n)),
                   evals[best], count});
  }
  return out;
}

}  // namespace swerve
