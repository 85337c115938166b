// Shards: the partition (disjoint, covering, deterministic, balanced), the
// --shard flag and Slurm's variables, sharded sweeps merged into the file an
// unsharded run writes, and the merge's refusals.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <set>
#include <string>

#include "generator/io/dataset.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/sweep/merge.hpp"
#include "generator/sweep/shard.hpp"
#include "generator/util/error.hpp"
#include "test_sweep_fixture.hpp"

using namespace swerve;
namespace fs = std::filesystem;
using swerve::test::ScratchDir;

namespace {

// Horizons estimated per case (no horizon_s): costs vary with speed, surface and gap.
Grid varied_grid() {
  return parse_grid(R"(
name = "varied"
[cases]
speed_kmh = {start = 30, stop = 130, step = 5}
surface = ["dry", "wet", "snow"]
gap_over_limit = [1.1, 1.5, 2.0, 3.0]
obstacle_speed_kmh = [0, 20]
)",
                    "varied.toml");
}

std::vector<std::size_t> all_cases(const Grid& g) {
  std::vector<std::size_t> v(g.cases.size());
  std::iota(v.begin(), v.end(), 0);
  return v;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

SweepReport sweep_shard(const Grid& g, const fs::path& out, std::optional<Shard> shard, bool resume = false) {
  SweepOptions o;
  o.threads = 2;
  o.shard = shard;
  o.resume = resume;
  o.created_utc = test::fixed_time;
  return run_sweep(g, out, o);
}

MergeOptions complete_merge() {
  MergeOptions mo;
  mo.complete = true;
  mo.created_utc = test::fixed_time;
  return mo;
}

}  // namespace

TEST_CASE("shard: the partition is disjoint, covers every case, and balances expected cost", "[shard]") {
  const Grid g = varied_grid();
  const std::vector<std::size_t> cases = all_cases(g);
  std::uint64_t lo = UINT64_MAX, hi = 0;
  for (const CaseSpec& c : g.cases) {
    lo = std::min(lo, case_cost(c, g.settings).steps);
    hi = std::max(hi, case_cost(c, g.settings).steps);
  }
  REQUIRE(hi > 2 * lo);  // costs vary widely, so balancing is not a matter of counting
  for (std::size_t n : {1, 2, 7, 16, 64}) {
    INFO(n << " shards");
    const auto shards = partition_cases(g, cases, n);
    REQUIRE(shards.size() == n);
    std::vector<std::size_t> joined;
    for (const auto& s : shards) {
      CHECK_FALSE(s.empty());
      CHECK(std::is_sorted(s.begin(), s.end()));
      joined.insert(joined.end(), s.begin(), s.end());
    }
    std::sort(joined.begin(), joined.end());
    CHECK(joined == cases);                         // covering, and disjoint (no index twice)
    CHECK(partition_cases(g, cases, n) == shards);  // deterministic
    // Greedy LPT: no shard exceeds the mean by more than one case's cost.
    const ShardBalance b = shard_balance(g, shards);
    const double mean = std::accumulate(b.cost.begin(), b.cost.end(), 0.0) / static_cast<double>(n);
    CHECK(b.max_over_mean <= 1.0 + static_cast<double>(hi) / mean + 1e-12);
    // And in practice within a few per cent up to 16 shards (1.022 at 16 here,
    // where the cases beyond the braking limit cost only their baselines).
    if (n <= 16) CHECK(b.max_over_mean < 1.03);
  }
  // Far better than cutting the case list into N equal slices.
  const auto shards = partition_cases(g, cases, 16);
  std::vector<std::vector<std::size_t>> slices(16);
  for (std::size_t i = 0; i < cases.size(); ++i) slices[i * 16 / cases.size()].push_back(cases[i]);
  CHECK(shard_balance(g, shards).max_over_mean < shard_balance(g, slices).max_over_mean);

  // The partition of a selection only uses the selected cases.
  const std::vector<std::size_t> every_third =
      selected_cases(parse_case_selection("::3", "--cases"), g.cases.size(), "--cases");
  std::set<std::size_t> seen;
  for (const auto& s : partition_cases(g, every_third, 5))
    for (std::size_t i : s) CHECK(seen.insert(i).second);
  CHECK(seen == std::set<std::size_t>(every_third.begin(), every_third.end()));

  CHECK(error_of([&] { partition_cases(g, {1, 2, 3}, 4); }) == "--shard: 4 shards of 3 cases: use at most 3 shards");
}

TEST_CASE("shard: --shard K/N, auto from Slurm's array variables, and clear errors", "[shard]") {
  const SlurmArrayEnv none{};
  auto resolve = [](std::string_view t, SlurmArrayEnv env = {}) { return resolve_shard(t, env, "--shard"); };
  CHECK(resolve("3/16") == Shard{3, 16});
  CHECK(resolve("0/1") == Shard{0, 1});
  CHECK_FALSE(resolve("none").has_value());
  CHECK_FALSE(resolve("").has_value());
  const SlurmArrayEnv task2{"2", "4", "0"};
  CHECK(resolve("", task2) == Shard{2, 4});  // the default inside an array
  CHECK(resolve("auto", task2) == Shard{2, 4});
  CHECK(resolve("1/3", task2) == Shard{1, 3});  // an explicit K/N wins
  CHECK_FALSE(resolve("none", task2).has_value());
  CHECK(resolve("auto", {"5", "4", "2"}) == Shard{3, 4});  // --array=2-5
  CHECK(resolve("auto", {"1", "2", nullptr}) == Shard{1, 2});
  CHECK(shard_label(Shard{3, 16}) == "3/16");
  CHECK(shard_label(std::nullopt) == "all");

  CHECK(error_of([&] { resolve("4/4"); }) == "--shard: '4/4': shard K must be 0 to N-1 = 3 (K is 0-based)");
  CHECK(error_of([&] { resolve("1/0"); }) == "--shard: '1/0': the number of shards N must be at least 1");
  for (const char* bad : {"a/b", "3", "3/", "/4", "-1/4", "1/4/2", "1 /4", "auto2"})
    CHECK(error_of([&] { resolve(bad); }) ==
          fmt::format("--shard: '{}' is not K/N (shard K of N, 0-based, e.g. 3/16), auto or none", bad));
  CHECK(error_of([&] { resolve("auto", none); }) ==
        "--shard auto: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set (not a Slurm job array task); "
        "give K/N");
  CHECK(error_of([&] {
          resolve("", {"6", "4", "0"});
        }) ==
        "--shard auto: task 6 of an array of 4 starting at 0 is not shard 0 to 3: submit a contiguous array "
        "(--array=0-3, no step)");
  CHECK(error_of([&] { resolve("", {"x", "4", "0"}); }).starts_with("--shard auto: SLURM_ARRAY_TASK_ID 'x'"));
}

TEST_CASE("shard: the merged shards are the unsharded run's file; merge names missing and duplicated shards",
          "[shard][merge]") {
  ScratchDir tmp("shard_merge");
  const Grid g = parse_grid(test::tiny_grid(3), "tiny.toml");  // 12 cases
  REQUIRE(sweep_shard(g, tmp / "single.h5", std::nullopt).complete);
  std::vector<fs::path> shards;
  std::size_t total = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    shards.push_back(tmp / fmt::format("part-{}.h5", k));
    const SweepReport r = sweep_shard(g, shards.back(), Shard{k, 3});
    REQUIRE(r.complete);
    total += r.total;
    const DatasetRoot root = read_dataset_root(h5::File::open_read(shards.back()));
    CHECK(root.header.shard == fmt::format("{}/3", k));
    CHECK(root.header.case_selection == "all");
    CHECK(static_cast<std::size_t>(root.case_count) == r.total);
  }
  CHECK(total == g.cases.size());

  // Joined in any order: the content of the single run.
  const MergeResult m = merge_datasets({shards[2], shards[0], shards[1]}, tmp / "merged.h5", complete_merge());
  CHECK(m.cases == 12);
  CHECK(read_dataset_root(h5::File::open_read(tmp / "merged.h5")).header.shard == "all");
  CHECK(content_digest(tmp / "merged.h5") == content_digest(tmp / "single.h5"));
  CHECK(test::bytes_without_timing(tmp / "merged.h5") == test::bytes_without_timing(tmp / "single.h5"));

  // A missing shard: named, with its cases.
  const auto part1 = partition_cases(g, all_cases(g), 3)[1];
  std::string cases1;
  for (std::size_t i : part1) cases1 += fmt::format("{}{}", cases1.empty() ? "" : ", ", i);
  const fs::path bad = tmp / "bad.h5";
  CHECK(error_of([&] {
          merge_datasets({shards[0], shards[2]}, bad, complete_merge());
        }) ==
        fmt::format("cannot merge into '{}': missing shard 1/3: cases {} ({} of the 12 cases of selection 'all') are "
                    "in no input",
                    bad.string(), cases1, part1.size()));
  // A duplicated shard (the same file twice, or a copy).
  fs::copy_file(shards[1], tmp / "copy.h5");
  CHECK(error_of([&] {
          merge_datasets({shards[0], shards[1], shards[2], tmp / "copy.h5"}, bad, complete_merge());
        }) == fmt::format("cannot merge: shard 1/3 is given twice, as '{}' and '{}'", shards[1].string(),
                          (tmp / "copy.h5").string()));
  // A shard of another partition, and a whole run among shards.
  REQUIRE(sweep_shard(g, tmp / "other-1.h5", Shard{1, 4}).complete);
  CHECK(error_of([&] {
          merge_datasets({shards[0], tmp / "other-1.h5"}, bad, complete_merge());
        }) == fmt::format("cannot merge: '{}' is shard 0/3 but '{}' is shard 1/4: shards of different partitions (N)",
                          shards[0].string(), (tmp / "other-1.h5").string()));
  CHECK(error_of([&] {
          merge_datasets({shards[0], tmp / "single.h5"}, bad, complete_merge());
        }).starts_with("cannot merge: case "));
  // A shard of another grid (its text differs, here only by the name).
  std::string other_text = test::tiny_grid(3);
  other_text.replace(other_text.find("\"tiny\""), 6, "\"other\"");
  const Grid other = parse_grid(other_text, "other.toml");
  REQUIRE(sweep_shard(other, tmp / "othergrid-1.h5", Shard{1, 3}).complete);
  CHECK(error_of([&] {
          merge_datasets({shards[0], tmp / "othergrid-1.h5", shards[2]}, bad, complete_merge());
        }) == fmt::format("cannot merge '{}' and '{}': they differ in the grid file (grid_toml)", shards[0].string(),
                          (tmp / "othergrid-1.h5").string()));
  CHECK_FALSE(fs::exists(bad));

  // --resume of a shard checks it is the same shard.
  CHECK(sweep_shard(g, shards[0], Shard{0, 3}, true).already_complete);
  CHECK(error_of([&] {
          sweep_shard(g, shards[0], Shard{1, 3}, true);
        }) == fmt::format("--resume: '{}' was made with another shard (0/3, this run: 1/3)", shards[0].string()));
}

TEST_CASE("shard: swerve generate --shard and swerve merge exit 2 with one line for bad input", "[shard][cli]") {
  ScratchDir tmp("shard_cli");
  const auto grid = test::write_text(tmp / "tiny.toml", test::tiny_grid(1));  // 4 cases
  auto run = [&](const std::string& args) {
    const std::string cmd =
        fmt::format("env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT '{}' {} >/dev/null 2>'{}'", SWERVE_BINARY,
                    args, (tmp / "err").string());
    const int status = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(status));
    return std::make_pair(WEXITSTATUS(status), test::slurp(tmp / "err"));
  };
  const std::string gen = fmt::format("generate '{}' -o '{}' --quiet", grid.string(), (tmp / "out.h5").string());
  CHECK(run(gen + " --shard 4/4") ==
        std::make_pair(2, std::string("swerve: error: --shard: '4/4': shard K must be 0 to N-1 = 3 (K is 0-based)\n")));
  CHECK(run(gen + " --shard 1/5") ==
        std::make_pair(2, std::string("swerve: error: --shard: 5 shards of 4 cases: use at most 4 shards\n")));
  CHECK(run(gen + " --shard auto").first == 2);
  CHECK(run(gen + " --shard x").first == 2);
  CHECK_FALSE(fs::exists(tmp / "out.h5"));
  CHECK_FALSE(fs::exists(tmp / "out.h5.parts"));
  const auto [rc, err] = run(fmt::format("merge -o '{}' '{}'", (tmp / "m.h5").string(), (tmp / "nope.h5").string()));
  CHECK(rc == 2);
  CHECK(err.starts_with("swerve: error: "));
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(tmp / "m.h5"));
}
