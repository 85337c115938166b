// `swerve fit` end to end on a real (small) `swerve generate` dataset: the
// exported FLL/FIS/FCL mean in fuzzylite what our engine computes, the
// training set is split by case and refits to the same bytes, and bad input
// exits 2 leaving nothing behind.
#include <fmt/core.h>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/demand_label.hpp"
#include "fuzzy/learn/fit.hpp"
#include "fuzzy/learn/training_set.hpp"
#include "fuzzylite_check.hpp"
#include "generator/io/h5.hpp"
#include "grid_fixture.hpp"
#include "test_sweep_fixture.hpp"

namespace fz = swerve::fuzzy;
namespace fs = std::filesystem;
using namespace swerve::test;

namespace {

using Run = CliRun;

// 8 cases at a small optimiser budget (about 1 s of CPU); 5 succeed.
const std::string small_grid = slurp(fixture_grid_path("fit_test"));

// Unavoidable: below the combined limit nothing can succeed.
const std::string hopeless_grid = slurp(fixture_grid_path("hopeless"));

// Files in `dir` other than the test's own stdout/stderr and inputs.
std::vector<std::string> outputs_in(const fs::path& dir, const std::vector<std::string>& inputs) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n == "out.txt" || n == "err.txt" || std::find(inputs.begin(), inputs.end(), n) != inputs.end()) continue;
    found.push_back(n);
  }
  return found;
}

}  // namespace

TEST_CASE("swerve fit: a real fit, its exports checked by fuzzylite, refit from the training set",
          "[fuzzy][fit][cli]") {
  ScratchDir dir("fit_cli");
  write_text(dir / "grid.toml", small_grid);
  REQUIRE(swerve_cli(dir.dir, "generate grid.toml -o data.h5 --threads 1 --quiet").exit_code == 0);

  const Run fit =
      swerve_cli(dir.dir, "fit data.h5 -o rules.fll --formats fll,fis,fcl --tune-generations 8 --seed 3 --json");
  INFO(fit.err);
  REQUIRE(fit.exit_code == 0);
  const auto report = nlohmann::json::parse(fit.out);
  CHECK(report["successful_cases"].get<int>() >= 3);
  CHECK(report["heldout_cases"].get<int>() >= 1);
  CHECK(report["rule_count"].get<int>() > 0);
  CHECK(report["tuned"]["fitness"].get<double>() <= report["untuned"]["fitness"].get<double>());
  for (const char* f : {"rules.fll", "rules.fis", "rules.fcl", "rules.train.h5"}) CHECK(fs::exists(dir / f));

  // The default structure learns from the labels: its five inputs, in
  // order, every rule counted as set by the labels or by the prior; outputs the fractions.
  CHECK(report["structure"] == "labels");
  CHECK(report["rules_set_by"]["labels"].get<int>() > 0);
  CHECK(report["rules_set_by"]["labels"].get<int>() + report["rules_set_by"]["prior"].get<int>() ==
        report["rule_count"].get<int>());
  fz::Engine engine = fz::read_fll_file((dir / "rules.fll").string());
  const auto inputs = fz::grid_fit_inputs(fz::FitStructure::labels);
  REQUIRE(engine.inputs().size() == inputs.size());
  for (std::size_t j = 0; j < inputs.size(); ++j) CHECK(engine.inputs()[j].name == fz::feature_names[inputs[j]]);
  CHECK(engine.outputs().at(0).name == "steer_fraction");
  CHECK(engine.outputs().at(1).name == "brake_fraction");
  CHECK(engine.rule_count() == report["rule_count"].get<std::size_t>());

  // fuzzylite evaluates each written file as our engine does.
  using swerve::test::fuzzylite::compare;
  CHECK(compare(engine, slurp(dir / "rules.fll"), "fll", 1000) <= 1e-6);
  CHECK(compare(engine, slurp(dir / "rules.fis"), "fis", 1000) <= 1e-6);
  CHECK(compare(engine, slurp(dir / "rules.fcl"), "fcl", 1000) <= 1e-6);

  // The training set: split by case, and the report's numbers are reproducible from it.
  const fz::TrainingSet set = fz::read_training_set(dir / "rules.train.h5");
  REQUIRE(set.count() == report["training_samples"].get<std::size_t>() + report["heldout_samples"].get<std::size_t>());
  std::map<std::uint64_t, std::uint8_t> held;
  for (std::size_t c = 0; c < set.cases.size(); ++c) held[set.cases[c]] = set.case_heldout[c];
  for (std::size_t i = 0; i < set.count(); ++i) {
    REQUIRE(held.count(set.case_index[i]) == 1);
    CHECK(set.heldout[i] == held[set.case_index[i]]);
  }
  // Each sample's labels are its plan's next push: a demand within the
  // friction limit and, where the car already turns beyond the push
  // threshold, at least that turn, the same way; a brake a mean of the
  // plan's own brakes.
  double brake_max = 0.0;
  for (std::size_t i = 0; i < set.count(); ++i) brake_max = std::max(brake_max, set.outputs[i * 2 + 1]);
  for (std::size_t i = 0; i < set.count(); ++i) {
    const double d = set.demand[i], r = set.features[i * fz::feature_count + fz::feature_index("turn_ratio")];
    CHECK(std::fabs(d) <= 1.0);
    if (std::fabs(r) > fz::push_threshold) CHECK(d * r >= std::min(1.0, r * r) - 1e-12);
    CHECK(set.push_brake_n[i] >= 0.0);
    CHECK(set.push_brake_n[i] <= brake_max * (1.0 + 1e-12));
  }
  const fz::ErrorFigures e = fz::evaluate_engine(engine, set, set.heldout, 1);
  CHECK(e.rmse_steer_rad == Approx(report["tuned"]["heldout"]["rmse_steer_rad"].get<double>()).epsilon(1e-12));
  CHECK(e.rmse_brake_n == Approx(report["tuned"]["heldout"]["rmse_brake_n"].get<double>()).epsilon(1e-12));

  // Same inputs and seed, another thread count, or the training set as input: same bytes.
  REQUIRE(swerve_cli(dir.dir, "fit data.h5 -o again.fll --formats fll,fcl --tune-generations 8 --seed 3 --threads 1")
              .exit_code == 0);
  CHECK(slurp(dir / "again.fll") == slurp(dir / "rules.fll"));
  CHECK(slurp(dir / "again.fcl") == slurp(dir / "rules.fcl"));
  CHECK(slurp(dir / "again.train.h5") == slurp(dir / "rules.train.h5"));
  REQUIRE(swerve_cli(dir.dir, "fit rules.train.h5 -o refit.fll --tune-generations 8 --seed 3").exit_code == 0);
  CHECK(slurp(dir / "refit.fll") == slurp(dir / "rules.fll"));
  // Another split seed holds back other cases (8 cases: some seed among a few differs).
  bool differs = false;
  for (int seed = 4; seed < 10 && !differs; ++seed) {
    REQUIRE(swerve_cli(dir.dir, fmt::format("fit data.h5 -o s.fll --tune-generations 0 --seed {}", seed)).exit_code ==
            0);
    differs = fz::read_training_set(dir / "s.train.h5").case_heldout != set.case_heldout;
  }
  CHECK(differs);
}

TEST_CASE("swerve fit: bad input exits 2 with one clear line and writes nothing", "[fuzzy][fit][cli]") {
  ScratchDir dir("fit_bad");
  write_text(dir / "hopeless.toml", hopeless_grid);
  REQUIRE(swerve_cli(dir.dir, "generate hopeless.toml -o hopeless.h5 --threads 1 --quiet").exit_code == 0);
  write_text(dir / "text.h5", "not an HDF5 file\n");
  {
    swerve::h5::File f = swerve::h5::File::create(dir / "other.h5");
    f.root().set_attr("schema", "something-else");
    f.close();
  }
  const std::vector<std::string> inputs{"hopeless.toml", "hopeless.h5", "text.h5", "other.h5"};
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"fit hopeless.h5 -o rules.fll --formats fll,fis", "no successful case"},
           {"fit text.h5 -o rules.fll", "text.h5"},
           {"fit other.h5 -o rules.fll", "not a swerve dataset"},
           {"fit missing.h5 -o rules.fll", "missing.h5"},
           {"fit hopeless.h5 -o rules.txt", "must end in .fll"},
           {"fit hopeless.h5 -o rules.fll --formats fll,xml", "unknown format 'xml'"},
           {"fit hopeless.h5 -o rules.fll --heldout-fraction 1", "--heldout-fraction"},
       }) {
    INFO(c.args);
    const Run r = swerve_cli(dir.dir, c.args);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.out.empty());
    CHECK(outputs_in(dir.dir, inputs).empty());
  }
}
