// The sweep: results independent of threads, order and grid composition;
// interruptions and resumes lose nothing and change nothing.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <string>

#include "generator/io/dataset.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/sweep/merge.hpp"
#include "generator/sweep/parts.hpp"
#include "generator/sweep/progress.hpp"
#include "generator/util/error.hpp"
#include "test_sweep_fixture.hpp"

using namespace swerve;
namespace fs = std::filesystem;
using swerve::test::ScratchDir;

namespace {

SweepReport sweep(const Grid& g, const fs::path& out, int threads, bool resume = false, std::function<bool()> stop = {},
                  std::size_t commit_cases = 16) {
  SweepOptions o;
  o.threads = threads;
  o.resume = resume;
  o.stop_requested = std::move(stop);
  o.commit_cases = commit_cases;
  o.created_utc = test::fixed_time;
  return run_sweep(g, out, o);
}

// One case's row of /summary and its genes, for comparisons across files.
struct CaseResult {
  std::uint64_t seed = 0;
  double objective = 0, violation = 0;
  std::string outcome;
  std::vector<double> genes;
};

CaseResult case_result(const fs::path& file, double speed_kmh, const std::string& surface, double gap_m) {
  const h5::File f = h5::File::open_read(file);
  const h5::Table t = h5::read_table(f.root(), "summary");
  const auto& v = t.get<double>("speed_kmh");
  const auto& s = t.get<std::string>("surface");
  const auto& g = t.get<double>("gap_m");
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (v[i] == speed_kmh && s[i] == surface && g[i] == gap_m) {
      const std::size_t index = t.get<std::uint64_t>("case_index")[i];
      return {t.get<std::uint64_t>("seed")[i], t.get<double>("objective")[i], t.get<double>("violation")[i],
              t.get<std::string>("outcome")[i],
              h5::read_column<double>(f.root(), "cases/" + case_group_name(index) + "/genes")};
    }
  FAIL("case not found");
  return {};
}

}  // namespace

TEST_CASE("sweep: 1 and 2 threads give byte-identical files but for /timing's values", "[sweep]") {
  ScratchDir tmp("sweep_threads");
  const Grid g = parse_grid(test::tiny_grid(3), "tiny.toml");
  const SweepReport one = sweep(g, tmp / "one.h5", 1);
  const SweepReport two = sweep(g, tmp / "two.h5", 2);
  REQUIRE(one.complete);
  REQUIRE(two.complete);
  CHECK(one.computed == 12);
  CHECK(two.threads == 2);
  CHECK(test::bytes_without_timing(tmp / "one.h5") == test::bytes_without_timing(tmp / "two.h5"));
  CHECK(content_digest(tmp / "one.h5") == content_digest(tmp / "two.h5"));
  CHECK_FALSE(fs::exists(tmp / "one.h5.parts"));  // the journal is gone once merged
}

TEST_CASE("sweep: a case's seed and result do not depend on the other cases of the grid", "[sweep]") {
  ScratchDir tmp("sweep_composition");
  const Grid big = parse_grid(test::tiny_grid(3), "a.toml");
  const double gap = big.cases[7].obstacle.gap_m;  // 50 km/h ... (any case of the big grid)
  const std::string surface(to_string(big.cases[7].surface));
  const double speed = big.cases[7].speed_mps * 3.6;
  // The same case written with gap_m, beside cases the big grid does not have.
  const std::string text = fmt::format("[cases]\nspeed_kmh = [{}, 33]\nsurface = \"{}\"\ngap_m = [{:.17g}, 61]\n{}",
                                       speed, surface, gap, test::tiny_settings());
  const Grid small = parse_grid(text, "b.toml");
  REQUIRE(small.cases[0].obstacle.gap_m == gap);
  sweep(big, tmp / "big.h5", 2);
  sweep(small, tmp / "small.h5", 2);
  const CaseResult a = case_result(tmp / "big.h5", speed, surface, gap);
  const CaseResult b = case_result(tmp / "small.h5", speed, surface, gap);
  CHECK(a.seed == case_seed(big.settings.seed, big.cases[7]));
  CHECK(a.seed == b.seed);
  CHECK(a.objective == b.objective);
  CHECK(a.violation == b.violation);
  CHECK(a.outcome == b.outcome);
  CHECK(a.genes == b.genes);
}

TEST_CASE("sweep: stopped part-way and resumed, the file equals an uninterrupted run's", "[sweep]") {
  ScratchDir tmp("sweep_resume");
  const Grid g = parse_grid(test::tiny_grid(3), "tiny.toml");
  const SweepReport ref = sweep(g, tmp / "ref.h5", 2);

  std::atomic<int> polls{0};
  const SweepReport first = sweep(
      g, tmp / "run.h5", 2, false, [&] { return ++polls > 5; }, 2);
  CHECK(first.interrupted);
  CHECK_FALSE(first.complete);
  CHECK(first.computed >= 4);  // what was in flight was finished and committed
  CHECK(first.computed < 12);
  CHECK_FALSE(fs::exists(tmp / "run.h5"));
  const auto parts = list_part_files(tmp / "run.h5.parts");
  CHECK(parts.size() == first.parts);

  // Without --resume the journal is not touched.
  CHECK_THROWS_WITH(sweep(g, tmp / "run.h5", 2),
                    Catch::Contains("holds the cases of an unfinished run: add --resume to continue it"));

  const SweepReport second = sweep(g, tmp / "run.h5", 1, true);
  CHECK(second.complete);
  CHECK(second.resumed == first.computed);
  CHECK(second.resumed + second.computed == 12);
  CHECK(second.success == ref.success);
  CHECK(second.outcomes == ref.outcomes);
  CHECK(test::bytes_without_timing(tmp / "run.h5") == test::bytes_without_timing(tmp / "ref.h5"));

  // A resume of a finished file has nothing to do.
  const SweepReport third = sweep(g, tmp / "run.h5", 1, true);
  CHECK(third.already_complete);
  CHECK(third.computed == 0);
}

TEST_CASE("sweep: --resume refuses a journal made from another grid file or other settings", "[sweep]") {
  ScratchDir tmp("sweep_refuse");
  const Grid g = parse_grid(test::tiny_grid(2), "tiny.toml");
  std::atomic<int> polls{0};
  sweep(
      g, tmp / "run.h5", 1, false, [&] { return ++polls > 2; }, 1);
  REQUIRE(fs::exists(tmp / "run.h5.parts"));

  const Grid edited = parse_grid(test::tiny_grid(2) + "# a comment\n", "tiny.toml");
  CHECK_THROWS_WITH(sweep(edited, tmp / "run.h5", 1, true),
                    Catch::Contains("was started with a different grid file (its grid_toml differs); delete"));
  Grid reseeded = g;
  reseeded.settings.seed = 99;
  CHECK_THROWS_WITH(sweep(reseeded, tmp / "run.h5", 1, true),
                    Catch::Contains("was started with different settings (its settings_json differs)"));
  SweepOptions o;
  o.resume = true;
  o.selection = parse_case_selection("0:4", "--cases");
  CHECK_THROWS_WITH(run_sweep(g, tmp / "run.h5", o), Catch::Contains("was started with another case selection"));
  // Refusing changed nothing: the right command still finishes the run.
  CHECK(sweep(g, tmp / "run.h5", 1, true).complete);
}

TEST_CASE("merge: the result does not depend on how the cases were split into files", "[sweep][merge]") {
  ScratchDir tmp("sweep_merge");
  const Grid g = parse_grid(test::tiny_grid(2), "tiny.toml");
  SolveSettings s = g.settings;
  s.parallel = false;
  std::vector<SolveResult> results;
  for (const CaseSpec& c : g.cases) results.push_back(solve(c, s));
  DatasetHeader h;
  h.grid_toml = g.text;
  h.grid_case_count = g.cases.size();
  h.created_utc = test::fixed_time;
  const DatasetRoot root = dataset_root(s, h);
  auto cases = [&](std::initializer_list<std::size_t> idx) {
    std::vector<std::pair<std::size_t, const SolveResult*>> v;
    for (std::size_t i : idx) v.emplace_back(i, &results[i]);
    return v;
  };
  fs::create_directories(tmp / "a");
  fs::create_directories(tmp / "b");
  const std::vector<fs::path> a{write_part(tmp / "a", root, cases({0, 1, 2, 3, 4, 5, 6, 7}))};
  const std::vector<fs::path> b{write_part(tmp / "b", root, cases({6, 1})),
                                write_part(tmp / "b", root, cases({0, 7, 3})),
                                write_part(tmp / "b", root, cases({2, 5, 4}))};
  MergeOptions mo;
  mo.created_utc = test::fixed_time;
  CHECK(merge_datasets(a, tmp / "a.h5", mo).cases == 8);
  CHECK(merge_datasets(b, tmp / "b.h5", mo).cases == 8);
  CHECK(test::bytes_without_timing(tmp / "a.h5") == test::bytes_without_timing(tmp / "b.h5"));
  const auto idx = h5::read_table(h5::File::open_read(tmp / "b.h5").root(), "summary").get<std::uint64_t>("case_index");
  CHECK(idx == std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5, 6, 7});

  fs::create_directories(tmp / "c");
  const std::vector<fs::path> dup{write_part(tmp / "c", root, cases({0, 1})),
                                  write_part(tmp / "c", root, cases({3, 1}))};
  CHECK_THROWS_WITH(merge_datasets(dup, tmp / "c.h5", mo), Catch::Contains("cannot merge: case 1 is in both"));
  CHECK_FALSE(fs::exists(tmp / "c.h5"));
}

TEST_CASE("progress: the ETA goes by the expected seconds left when they are known", "[sweep]") {
  // Half the cases done in 100 s, but the half left is expected to take 20 s.
  ProgressCounts c{10, 5, 0, 5, 100.0, 20.0};
  CHECK_THAT(progress_line(c), Catch::Contains("ETA 20s"));
  c.eta_s = -1.0;  // nothing known: by count
  CHECK_THAT(progress_line(c), Catch::Contains("ETA 1m40s"));
  // Resumed cases count as done but not towards this run's rate.
  const ProgressCounts resumed{10, 6, 2, 6, 100.0};
  CHECK_THAT(progress_line(resumed), Catch::Contains("ETA 1m40s"));
}
