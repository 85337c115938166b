#pragma once
// What `swerve generate` prints: the dry-run plan and the final summary, as
// a few lines for people or one JSON object (--json).
#include <nlohmann/json.hpp>
#include <string>

#include "generator/sweep/estimate.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/sweep/shard.hpp"
#include "generator/sweep/sweep.hpp"

namespace swerve {

nlohmann::ordered_json plan_json(const Grid& g, const std::string& selection, const SweepEstimate& e);
std::string plan_text(const Grid& g, const std::string& selection, const SweepEstimate& e);
// --dry-run --shard K/N: how evenly the partition splits the expected cost.
void add_shard_plan(nlohmann::ordered_json& plan, const Shard& shard, const ShardBalance& b);
std::string shard_plan_text(const Shard& shard, const ShardBalance& b);

// `digest`: the output's content digest ("" when there is no output yet).
nlohmann::ordered_json sweep_summary_json(const Grid& g, const SweepReport& r, const std::string& digest);
std::string sweep_summary_text(const Grid& g, const SweepReport& r, const std::string& digest);

}  // namespace swerve
