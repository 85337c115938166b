#include "generator/sweep/report.hpp"

#include <fmt/format.h>

#include "generator/sweep/progress.hpp"

namespace swerve {

namespace {

std::string settings_line(const SolveSettings& s) {
  return fmt::format(
      "{} model, {} objective, horizon {}, {} steer points, population {}, up to {} generations{}{}, "
      "search step {:g} ms, seed {}",
      to_string(s.model), to_string(s.objective.kind),
      s.horizon_s ? fmt::format("{:g} s", *s.horizon_s) : std::string("estimated per case"), s.steer_points,
      s.de.population, s.de.generations,
      s.de.stall_generations ? fmt::format(" (stop after {} without improvement)", s.de.stall_generations)
                             : std::string(),
      s.de.feasible_generations ? fmt::format(", {} once a member is feasible", s.de.feasible_generations)
                                : std::string(),
      resolved_search_step_s(s) * 1000.0, s.seed);
}

double rate_per_s(const SweepReport& r) { return r.wall_s > 0 ? static_cast<double>(r.computed) / r.wall_s : 0.0; }

}  // namespace

nlohmann::ordered_json plan_json(const Grid& g, const std::string& selection, const SweepEstimate& e) {
  nlohmann::ordered_json j;
  j["grid"] = g.file;
  j["name"] = g.name;
  j["grid_cases"] = g.cases.size();
  j["blocks"] = g.blocks;
  j["skipped_below_limit"] = g.skipped_below_limit;
  j["selection"] = selection;
  j["cases"] = e.cases;
  j["threads"] = e.threads;
  j["evaluations_per_case_max"] = evaluation_budget(g.settings.de);
  j["search_steps_max"] = e.search_steps;
  j["search_steps_per_s_per_thread"] = e.search_steps_per_s;
  j["reference_steps_per_s_per_thread"] = e.reference_steps_per_s;
  j["estimated_duration_max_s"] = e.upper_bound_s;
  j["load_average"] = e.load_average;
  return j;
}

std::string plan_text(const Grid& g, const std::string& selection, const SweepEstimate& e) {
  std::string s = fmt::format("grid      {}{}: {} case{} in {} block{}", g.file,
                              g.name.empty() ? std::string() : fmt::format(" ({})", g.name), g.cases.size(),
                              g.cases.size() == 1 ? "" : "s", g.blocks, g.blocks == 1 ? "" : "s");
  if (g.skipped_below_limit) s += fmt::format(", {} skipped below the combined limit", g.skipped_below_limit);
  s += fmt::format("\nselection {}: {} cases\n", selection, e.cases);
  s += fmt::format("settings  {}\n", settings_line(g.settings));
  s += fmt::format(
      "estimate  at most {} on {} idle thread{}: {:.3g} search steps at {:.2f} M steps/s per thread "
      "(measured now in CPU time) if every case runs every search, restart and refinement to its budget of {} "
      "evaluations ({} restarts, {} searches at most); searches that stall, cases that need no restart and "
      "members cut once they cannot win take less",
      format_duration(e.upper_bound_s), e.threads, e.threads == 1 ? "" : "s", e.search_steps,
      e.search_steps_per_s / 1e6, evaluation_budget(g.settings.de), g.settings.restarts, g.settings.searches);
  if (e.load_average >= 0)
    s += fmt::format("; load average now {:.1f}{}", e.load_average,
                     e.load_average > 0.5 * e.threads ? ", so expect longer" : "");
  s += "\n";
  s += "grid file is valid\n";
  return s;
}

void add_shard_plan(nlohmann::ordered_json& plan, const Shard& shard, const ShardBalance& b) {
  plan["shard"] = shard_label(shard);
  plan["shards"] = shard.count;
  plan["shard_cost_steps"] = b.cost.at(shard.index);
  plan["shard_balance_max_over_mean"] = b.max_over_mean;
  plan["shard_balance_min_over_mean"] = b.min_over_mean;
}

std::string shard_plan_text(const Shard& shard, const ShardBalance& b) {
  return fmt::format(
      "shards    {} by expected cost (integration steps): max/mean {:.4f}, min/mean {:.4f}; shard {} "
      "costs {:.3g} steps\n",
      shard.count, b.max_over_mean, b.min_over_mean, shard_label(shard), static_cast<double>(b.cost.at(shard.index)));
}

nlohmann::ordered_json sweep_summary_json(const Grid& g, const SweepReport& r, const std::string& digest) {
  nlohmann::ordered_json j;
  j["grid"] = g.file;
  j["name"] = g.name;
  j["output"] = r.output.string();
  j["shard"] = r.shard;
  j["complete"] = r.complete;
  j["interrupted"] = r.interrupted;
  j["cases"] = r.total;
  j["computed"] = r.computed;
  j["resumed"] = r.resumed;
  j["success"] = r.success;
  const std::size_t finished = r.computed + r.resumed;
  j["success_rate"] = finished ? static_cast<double>(r.success) / static_cast<double>(finished) : 0.0;
  j["outcomes"] = r.outcomes;
  j["parts_written"] = r.parts;
  j["threads"] = r.threads;
  j["wall_time_s"] = r.wall_s;
  j["cpu_time_s"] = r.cpu_s;
  j["cases_per_s"] = rate_per_s(r);
  if (!digest.empty()) j["content_digest"] = digest;
  return j;
}

std::string sweep_summary_text(const Grid& g, const SweepReport& r, const std::string& digest) {
  const std::size_t finished = r.computed + r.resumed;
  std::string s = fmt::format("grid      {}: {} cases{} ({} computed now, {} from an earlier run)\n", g.file, r.total,
                              r.shard == "all" ? "" : fmt::format(" of shard {}", r.shard), r.computed, r.resumed);
  s += fmt::format("outcomes  {} of {} succeeded ({:.1f}%)", r.success, finished,
                   finished ? 100.0 * static_cast<double>(r.success) / static_cast<double>(finished) : 0.0);
  for (const auto& [o, n] : r.outcomes)
    if (o != "success") s += fmt::format(", {} {}", o, n);
  s += fmt::format("\ntime      {:.1f} s wall, {:.1f} s CPU, {} thread{}: {:.3g} cases/s\n", r.wall_s, r.cpu_s,
                   r.threads, r.threads == 1 ? "" : "s", rate_per_s(r));
  if (r.already_complete)
    s += fmt::format("nothing to do: {} is complete\n", r.output.string());
  else if (r.complete)
    s += fmt::format("wrote     {}\n", r.output.string());
  if (!digest.empty()) s += fmt::format("digest    {} (content without /timing)\n", digest);
  return s;
}

}  // namespace swerve
