#include "generator/sweep/shard.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <numeric>
#include <queue>
#include <tuple>

#include "generator/manoeuvre/baselines.hpp"
#include "generator/manoeuvre/case.hpp"
#include "generator/sweep/estimate.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

std::optional<std::size_t> number(std::string_view text) {
  std::size_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

Shard check(Shard s, std::string_view flag, std::string_view text) {
  if (s.count < 1) throw InputError(fmt::format("{}: '{}': the number of shards N must be at least 1", flag, text));
  if (s.index >= s.count)
    throw InputError(fmt::format("{}: '{}': shard K must be 0 to N-1 = {} (K is 0-based)", flag, text, s.count - 1));
  return s;
}

std::optional<Shard> from_slurm(const SlurmArrayEnv& env, std::string_view flag) {
  if (!env.task_id || !env.task_count) return std::nullopt;
  const auto id = number(env.task_id), count = number(env.task_count);
  const auto min = env.task_min ? number(env.task_min) : std::optional<std::size_t>(0);
  if (!id || !count || !min)
    throw InputError(
        fmt::format("{} auto: SLURM_ARRAY_TASK_ID '{}', SLURM_ARRAY_TASK_COUNT '{}' or "
                    "SLURM_ARRAY_TASK_MIN '{}' is not a non-negative integer",
                    flag, env.task_id, env.task_count, env.task_min ? env.task_min : ""));
  if (*id < *min || *id - *min >= *count)
    throw InputError(
        fmt::format("{} auto: task {} of an array of {} starting at {} is not shard 0 to {}: submit "
                    "a contiguous array (--array=0-{}, no step)",
                    flag, *id, *count, *min, *count == 0 ? 0 : *count - 1, *count == 0 ? 0 : *count - 1));
  return Shard{*id - *min, *count};
}

}  // namespace

std::string shard_label(const std::optional<Shard>& shard) {
  return shard ? fmt::format("{}/{}", shard->index, shard->count) : std::string("all");
}

Shard parse_shard(std::string_view text, std::string_view flag) {
  const std::size_t slash = text.find('/');
  const auto k = number(text.substr(0, slash));
  const auto n = slash == std::string_view::npos ? std::nullopt : number(text.substr(slash + 1));
  if (!k || !n)
    throw InputError(fmt::format("{}: '{}' is not K/N (shard K of N, 0-based, e.g. 3/16), auto or none", flag, text));
  return check({*k, *n}, flag, text);
}

SlurmArrayEnv SlurmArrayEnv::from_environment() {
  return {std::getenv("SLURM_ARRAY_TASK_ID"), std::getenv("SLURM_ARRAY_TASK_COUNT"),
          std::getenv("SLURM_ARRAY_TASK_MIN")};
}

std::optional<Shard> resolve_shard(std::string_view text, const SlurmArrayEnv& env, std::string_view flag) {
  if (text == "none") return std::nullopt;
  if (text.empty()) return from_slurm(env, flag);
  if (text == "auto") {
    if (auto s = from_slurm(env, flag)) return s;
    throw InputError(
        fmt::format("{} auto: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set (not a Slurm "
                    "job array task); give K/N",
                    flag));
  }
  return parse_shard(text, flag);
}

CaseCost case_cost(const CaseSpec& c, const SolveSettings& s) {
  const CaseSteps steps = case_steps(c, s);
  // Beyond the braking limit full braking's baseline usually stops in time,
  // with objective 0, and no search runs (solve.cpp): then the case costs its
  // baselines and reference runs. A step's price in seconds differs between
  // surfaces, which the ETA learns (eta.hpp).
  const Limits limits = case_limits(c, s.vehicle, s.objective.clearance_margin_m);
  if (limits_beaten(c.obstacle.gap_m, limits).braking)
    return {baseline_member_count() * steps.member + steps.reference, false};
  return {steps.search + steps.reference, true};
}

std::vector<std::vector<std::size_t>> partition_cases(const Grid& grid, const std::vector<std::size_t>& cases,
                                                      std::size_t count) {
  if (count < 1 || cases.size() < count)
    throw InputError(
        fmt::format("--shard: {} shards of {} cases: use at most {} shards", count, cases.size(), cases.size()));
  std::vector<std::pair<std::uint64_t, std::size_t>> by_cost;  // (cost, case index)
  by_cost.reserve(cases.size());
  for (std::size_t i : cases) by_cost.emplace_back(case_cost(grid.cases.at(i), grid.settings).steps, i);
  std::sort(by_cost.begin(), by_cost.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  // Min-heap of (load, shard): the least loaded shard, the lower one on ties.
  using Load = std::pair<std::uint64_t, std::size_t>;
  std::priority_queue<Load, std::vector<Load>, std::greater<>> loads;
  for (std::size_t k = 0; k < count; ++k) loads.emplace(0, k);
  std::vector<std::vector<std::size_t>> shards(count);
  for (const auto& [cost, index] : by_cost) {
    auto [load, k] = loads.top();
    loads.pop();
    shards[k].push_back(index);
    loads.emplace(load + cost, k);
  }
  for (auto& s : shards) std::sort(s.begin(), s.end());
  return shards;
}

ShardBalance shard_balance(const Grid& grid, const std::vector<std::vector<std::size_t>>& shards) {
  ShardBalance b;
  for (const auto& s : shards) {
    std::uint64_t c = 0;
    for (std::size_t i : s) c += case_cost(grid.cases.at(i), grid.settings).steps;
    b.cost.push_back(c);
  }
  if (b.cost.empty()) return b;
  const double mean = static_cast<double>(std::accumulate(b.cost.begin(), b.cost.end(), std::uint64_t{0})) /
                      static_cast<double>(b.cost.size());
  if (mean > 0) {
    b.max_over_mean = static_cast<double>(*std::max_element(b.cost.begin(), b.cost.end())) / mean;
    b.min_over_mean = static_cast<double>(*std::min_element(b.cost.begin(), b.cost.end())) / mean;
  }
  return b;
}

}  // namespace swerve
