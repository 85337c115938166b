// `swerve fit --dagger` end to end on a small real dataset: the labels of the
// visited states are appended with their iteration and source, the result
// does not depend on the thread count, a second run resumes from the
// labels already made, and bad settings exit 2 leaving nothing behind.
#include <fmt/core.h>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "fuzzy/learn/training_set.hpp"
#include "generator/sweep/digest.hpp"
#include "grid_fixture.hpp"
#include "test_sweep_fixture.hpp"

namespace fz = swerve::fuzzy;
namespace fs = std::filesystem;
using namespace swerve::test;

namespace {

using Run = CliRun;

// Three swerves on dry and wet at a small optimiser budget.
const std::string grid = slurp(fixture_grid_path("dagger_test"));

}  // namespace

TEST_CASE("swerve fit --dagger: labels the visited states, deterministic, resumable", "[fuzzy][fit][cli][dagger]") {
  ScratchDir dir("dagger_cli");
  write_text(dir / "grid.toml", grid);
  REQUIRE(swerve_cli(dir.dir, "generate grid.toml -o data.h5 --quiet").exit_code == 0);

  const std::string dagger = "fit data.h5 --dagger grid.toml --iterations 1 --dagger-states 2 --json --quiet";
  const Run a = swerve_cli(dir.dir, dagger + " -o a.fll --threads 2");
  INFO(a.err);
  REQUIRE(a.exit_code == 0);
  const auto report = nlohmann::json::parse(a.out);
  const auto& its = report["dagger"]["iterations"];
  REQUIRE(its.size() == 2);
  CHECK(its[0]["states"].get<int>() == 6);        // 2 states of each of the 3 scenarios
  CHECK(its[0]["labels_added"].get<int>() == 6);  // every state labelled, success or not
  CHECK(its[0]["label_successes"].get<int>() <= 6);
  CHECK(its[1]["samples"].get<int>() == its[0]["samples"].get<int>() + its[0]["labels_added"].get<int>());
  CHECK(its[1]["states"].get<int>() == 0);  // the last fit is scored, not labelled
  for (const auto& it : its) CHECK(it["training_scenarios"].get<int>() == 3);

  // Every label is in the DAgger directory's training set, with its iteration and source.
  const fz::TrainingSet all = fz::read_training_set((dir / "a.dagger" / "labels.train.h5").string());
  std::size_t labels = 0;
  for (std::size_t i = 0; i < all.count(); ++i) {
    CHECK(all.iteration[i] <= 1);
    CHECK(all.source[i] == (all.iteration[i] == 0 ? 0 : 1));
    CHECK(all.weight[i] == (all.iteration[i] == 0 ? 1.0 : 20.0));
    labels += all.iteration[i] == 1 ? 1 : 0;
  }
  CHECK(labels == its[0]["labels_added"].get<std::size_t>());
  // The shipped training set refits to the same rulebase.
  REQUIRE(swerve_cli(dir.dir, "fit a.train.h5 -o refit.fll --quiet").exit_code == 0);
  CHECK(slurp(dir / "refit.fll") == slurp(dir / "a.fll"));

  // One thread, another directory: the same labels and the same rulebase.
  const Run b = swerve_cli(dir.dir, dagger + " -o b.fll --threads 1");
  REQUIRE(b.exit_code == 0);
  CHECK(swerve::content_digest(dir / "b.dagger" / "iteration-0" / "labels.h5") ==
        swerve::content_digest(dir / "a.dagger" / "iteration-0" / "labels.h5"));
  CHECK(slurp(dir / "b.fll") == slurp(dir / "a.fll"));

  // Again into a's directory: the labels are taken from there, not solved again.
  const Run c = swerve_cli(dir.dir, dagger + " -o a.fll --threads 2");
  REQUIRE(c.exit_code == 0);
  CHECK(nlohmann::json::parse(c.out)["dagger"]["iterations"][0]["labels_resumed"].get<bool>());
  CHECK(slurp(dir / "a.fll") == slurp(dir / "b.fll"));

  // With the trajectory samples at weight 0 the first rulebase is the prior alone.
  const Run p = swerve_cli(dir.dir, dagger + " -o p.fll --dagger-trajectory-weight 0");
  REQUIRE(p.exit_code == 0);
  const auto pj = nlohmann::json::parse(p.out)["dagger"]["iterations"];
  CHECK(pj[0]["rules_from_labels"].get<int>() == 0);
  CHECK(pj[0]["rules_from_prior"].get<int>() == 1500);

  // Bad settings: one line, exit 2, nothing written.
  for (const char* bad : {"--dagger grid.toml --iterations 0", "--dagger grid.toml --dagger-states 0",
                          "--dagger missing.toml", "--dagger grid.toml --closed-loop-tune grid.toml"}) {
    INFO(bad);
    const Run r = swerve_cli(dir.dir, fmt::format("fit data.h5 {} -o bad.fll --quiet", bad));
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir / "bad.fll"));
    CHECK_FALSE(fs::exists(dir / "bad.dagger"));
  }
}
