#include "generator/manoeuvre/problem.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "generator/sim/batch_runner.hpp"

namespace swerve {

namespace {
// Members per task where a generation is spread over the cores; a serial
// evaluation streams all its members through one runner (batch_runner.hpp),
// so that a member cut early hands its lane to the next.
constexpr std::size_t parallel_chunk_members = 16;

struct SearchClient {
  std::span<const Manoeuvre> manoeuvres;
  std::span<MetricsAccumulator> metrics;
  double step_s;
  const ObjectiveSettings* objective = nullptr;  // the feasibility objective, else null
  double gravity_mps2 = 0.0;
  // With incumbents (one per member, feasibility objective only), a member
  // is stopped as soon as running_lower_bound() proves it cannot beat its
  // own; decided[i] then holds that bound, which is its evaluation.
  std::span<const Evaluation> incumbents{};
  // With a shortfall floor (ManoeuvreProblem::deciding_shortfalls), a member
  // short of the clearance margin is decided once its shortfall ends (null:
  // a shortfall is judged as any other violation).
  const double* shortfall_floor = nullptr;
  std::vector<unsigned char> short_of_margin{};
  std::vector<std::optional<Evaluation>> decided{};

  Input command(std::size_t i, double t) { return {manoeuvres[i].steer_rad(t), manoeuvres[i].brake_n(t)}; }
  bool observe(std::size_t i, const LaneSample& s) {
    metrics[i].add(s.t_s, s.state, s.ay_mps2, step_s);
    if (shortfall_floor) {
      if (metrics[i].last_clearance_m() < objective->clearance_margin_m)
        short_of_margin[i] = 1;
      else if (short_of_margin[i]) {
        decided[i] = shortfall_evaluation(metrics[i].metrics(), *objective, gravity_mps2, *shortfall_floor);
        return false;
      }
    }
    if (!incumbents.empty()) {
      const Evaluation bound =
          short_of_margin[i] ? shortfall_evaluation(metrics[i].metrics(), *objective, gravity_mps2, *shortfall_floor)
                             : running_lower_bound(metrics[i].metrics(), *objective, gravity_mps2);
      if (cannot_beat(bound, incumbents[i])) {
        decided[i] = bound;
        return false;
      }
    }
    // A car at rest before a still obstacle: nothing can change any more.
    return !(s.stopped && metrics[i].rest_is_static(s.t_s, s.state));
  }
  void finish(std::size_t i, const LaneSample& s) { metrics[i].finish(s.t_s, s.state, s.stopped); }
};
}  // namespace

ManoeuvreProblem::ManoeuvreProblem(Model model, const VehicleConfig& cfg, const CaseSpec& spec,
                                   const EncodingSettings& encoding, const ObjectiveSettings& objective, double step_s,
                                   bool parallel)
    : model_(model),
      cfg_(cfg),
      scenario_(spec.scenario()),
      accrued_(spec.accrued()),
      encoding_(encoding),
      objective_(objective),
      step_s_(step_s),
      steps_(static_cast<std::size_t>(std::ceil(encoding.horizon_s / step_s - 1e-9))),
      parallel_(parallel) {}

std::pair<std::vector<double>, std::vector<double>> ManoeuvreProblem::get_bounds() const {
  return {std::vector<double>(dimension(), 0.0), std::vector<double>(dimension(), 1.0)};
}

void ManoeuvreProblem::simulate_chunk(std::span<const double> members, std::size_t first, std::size_t count,
                                      std::span<const Evaluation> incumbents, std::span<MemberResult> out) const {
  const std::size_t n = dimension();
  std::vector<Manoeuvre> manoeuvres;
  std::vector<MetricsAccumulator> metrics;
  manoeuvres.reserve(count);
  metrics.reserve(count);
  const double duration = static_cast<double>(steps_) * step_s_;
  for (std::size_t i = 0; i < count; ++i) {
    manoeuvres.push_back(decode(members.subspan((first + i) * n, n), encoding_));
    metrics.emplace_back(scenario_, cfg_.vehicle, duration, accrued_, decisive_range(objective_));
  }
  BatchRunner runner(model_, cfg_, scenario_.surface, scenario_.speed_mps, step_s_, scenario_.start);
  const bool feasibility = objective_.kind == ObjectiveKind::feasibility;
  SearchClient client{.manoeuvres = manoeuvres,
                      .metrics = metrics,
                      .step_s = step_s_,
                      .objective = feasibility ? &objective_ : nullptr,
                      .gravity_mps2 = cfg_.vehicle.gravity_mps2,
                      .incumbents = feasibility && !incumbents.empty() ? incumbents.subspan(first, count)
                                                                       : std::span<const Evaluation>{},
                      .shortfall_floor = feasibility && shortfall_floor_ ? &*shortfall_floor_ : nullptr};
  client.short_of_margin.assign(count, 0);
  client.decided.resize(count);
  runner.run(count, steps_, client);
  for (std::size_t i = 0; i < count; ++i) {
    out[first + i].metrics = metrics[i].metrics();
    out[first + i].assessment =
        assess(out[first + i].metrics, objective_, cfg_.vehicle.gravity_mps2, scenario_.road.lane_width_m);
    if (client.decided[i])
      out[first + i].assessment.evaluation = *client.decided[i];
    else if (client.short_of_margin[i])  // short of the margin until the end
      out[first + i].assessment.evaluation =
          shortfall_evaluation(out[first + i].metrics, objective_, cfg_.vehicle.gravity_mps2, *shortfall_floor_);
  }
}

std::vector<MemberResult> ManoeuvreProblem::simulate_members(std::span<const double> members, std::size_t count) const {
  return simulate_members(members, count, {});
}

std::vector<MemberResult> ManoeuvreProblem::simulate_members(std::span<const double> members, std::size_t count,
                                                             std::span<const Evaluation> incumbents) const {
  std::vector<MemberResult> out(count);
  if (count == 0) return out;
  const std::size_t chunk_members = parallel_ ? parallel_chunk_members : count;
  const std::size_t chunks = (count + chunk_members - 1) / chunk_members;
  auto run_chunk = [&](std::size_t c) {
    const std::size_t first = c * chunk_members;
    simulate_chunk(members, first, std::min(chunk_members, count - first), incumbents, out);
  };
  if (parallel_) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t c = r.begin(); c != r.end(); ++c) run_chunk(c);
    });
  } else {
    for (std::size_t c = 0; c < chunks; ++c) run_chunk(c);
  }
  return out;
}

void ManoeuvreProblem::evaluate(std::span<const double> members, std::size_t count, std::span<Evaluation> out) const {
  const std::vector<MemberResult> results = simulate_members(members, count);
  for (std::size_t i = 0; i < count; ++i) out[i] = results[i].assessment.evaluation;
}

void ManoeuvreProblem::evaluate_against(std::span<const double> members, std::size_t count,
                                        std::span<const Evaluation> incumbents, std::span<Evaluation> out) const {
  const std::vector<MemberResult> results = simulate_members(members, count, incumbents.first(count));
  for (std::size_t i = 0; i < count; ++i) out[i] = results[i].assessment.evaluation;
}

}  // namespace swerve
