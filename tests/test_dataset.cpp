// The dataset layout: the schema file is the code's, real files follow it
// (checked by C++ and, independently, by h5py), and files that are not
// swerve datasets get clear errors.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "generator/io/dataset.hpp"
#include "generator/sweep/dataset_schema.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/sweep/inspect.hpp"
#include "generator/util/error.hpp"
#include "test_sweep_fixture.hpp"
#include "tests/case_fixture.hpp"

using namespace swerve;
namespace fs = std::filesystem;
using swerve::test::ScratchDir;

namespace {

const std::string schema_file = std::string(SWERVE_SOURCE_DIR) + "/schema/dataset.schema.json";

fs::path tiny_dataset(const ScratchDir& tmp) {
  const Grid g = parse_grid(test::tiny_grid(1), "tiny.toml");
  SweepOptions o;
  o.created_utc = test::fixed_time;
  run_sweep(g, tmp / "data.h5", o);
  return tmp / "data.h5";
}

struct Run {
  int status = -1;
  std::string out;
};

Run run(const std::string& cmd, const fs::path& out) {
  Run r;
  const int s = std::system((cmd + " >'" + out.string() + "' 2>&1").c_str());
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  r.out = test::slurp(out);
  return r;
}

Run python_check(const fs::path& file, const fs::path& out) {
  return run("/usr/bin/python3 '" + std::string(SWERVE_SOURCE_DIR) + "/tests/python/check_dataset.py' '" +
                 file.string() + "' '" + schema_file + "'",
             out);
}

// Removes one attribute of one object, as a damaged or hand-edited file would.
void delete_attribute(const fs::path& file, const std::string& object, const std::string& attr) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  REQUIRE(H5Adelete_by_name(f, object.c_str(), attr.c_str(), H5P_DEFAULT) >= 0);
  H5Fclose(f);
}

}  // namespace

TEST_CASE("dataset: schema/dataset.schema.json is exactly the layout the code writes", "[dataset]") {
  // Regenerate with: swerve inspect --print-schema > schema/dataset.schema.json
  CHECK(test::slurp(schema_file) == dataset_schema_json().dump(2) + "\n");
}

TEST_CASE("dataset: a generated file follows the schema, by the C++ check and by h5py", "[dataset]") {
  ScratchDir tmp("dataset_schema");
  const fs::path file = tiny_dataset(tmp);
  const SchemaReport r = check_dataset(h5::File::open_read(file));
  CHECK(r.ok());
  CHECK(r.problems.empty());
  CHECK(r.cases_checked == 4);

  const Run py = python_check(file, tmp / "py.out");
  INFO(py.out);
  REQUIRE(py.status == 0);
  const auto j = nlohmann::json::parse(py.out);
  const DatasetOverview ov = inspect_dataset(file);
  CHECK(j["case_count"] == 4);
  CHECK(j["cases_checked"] == 4);
  const std::size_t successes = ov.outcomes.count("success") ? ov.outcomes.at("success") : 0;
  CHECK(j["success"] == successes);
  CHECK(j["surfaces"] == nlohmann::json::array({"dry", "wet"}));
  CHECK(j["problems"].empty());
}

TEST_CASE("dataset: a file that breaks the layout is caught by both checkers", "[dataset]") {
  ScratchDir tmp("dataset_broken");
  const fs::path file = tiny_dataset(tmp);
  delete_attribute(file, "/cases/000002/trajectory/y_m", "unit");
  const SchemaReport r = check_dataset(h5::File::open_read(file));
  CHECK_FALSE(r.ok());
  REQUIRE(r.problems.size() == 1);
  CHECK(r.problems[0] == "/cases/000002/trajectory/y_m has no 'unit' attribute");
  const Run py = python_check(file, tmp / "py.out");
  CHECK(py.status == 1);
  CHECK_THAT(py.out, Catch::Contains("/cases/000002/trajectory/y_m: no unit attribute"));

  const Run cli = run("'" + std::string(SWERVE_BINARY) + "' inspect '" + file.string() + "'", tmp / "cli.out");
  CHECK(cli.status == 2);
  CHECK_THAT(cli.out, Catch::Contains("does not follow the dataset schema (1 problem, listed above)"));
}

TEST_CASE("dataset: inspect reports counts, rates, settings and the digest", "[dataset]") {
  ScratchDir tmp("dataset_inspect");
  const fs::path file = tiny_dataset(tmp);
  const DatasetOverview ov = inspect_dataset(file);
  CHECK(ov.cases == 4);
  std::size_t n = 0;
  for (const auto& [o, k] : ov.outcomes) n += k;
  CHECK(n == 4);
  CHECK(ov.by_surface.at("dry").cases == 2);
  CHECK(ov.by_surface.at("wet").cases == 2);
  REQUIRE(ov.by_speed.size() == 1);
  CHECK(ov.by_speed[0].first == "40-50 km/h");
  CHECK(ov.root.header.grid_name == "tiny");
  CHECK(ov.root.header.created_utc == test::fixed_time);
  CHECK(ov.digest == content_digest(file));
  const auto j = overview_json(ov);
  CHECK(j["settings"]["optimiser"]["population"] == 6);
  CHECK(j["schema_check"]["ok"] == true);
}

TEST_CASE("dataset: files that are not swerve datasets get one clear error and exit 2", "[dataset]") {
  ScratchDir tmp("dataset_foreign");
  const fs::path garbage = test::write_text(tmp / "garbage.h5", "this is not HDF5\n");
  CHECK_THROWS_WITH(inspect_dataset(garbage), Catch::Contains("garbage.h5"));
  const fs::path other = tmp / "other.h5";
  {
    h5::File f = h5::File::create(other);
    f.root().set_attr("hello", "world");
    f.close();
  }
  CHECK_THROWS_WITH(inspect_dataset(other), Catch::Contains("other.h5: not a swerve dataset (no 'schema' attribute"));
  const Run cli = run("'" + std::string(SWERVE_BINARY) + "' inspect '" + garbage.string() + "'", tmp / "out");
  CHECK(cli.status == 2);
  CHECK_THAT(cli.out, Catch::StartsWith("swerve: error: ") && Catch::Contains("garbage.h5"));
  CHECK_THROWS_WITH(inspect_dataset(tmp / "missing.h5"), Catch::Contains("missing.h5: no such file"));
}

TEST_CASE("dataset: a one-case file of swerve solve follows the same schema", "[dataset]") {
  ScratchDir tmp("dataset_solve");
  const Grid g = parse_grid(test::tiny_grid(1), "tiny.toml");
  const SolveResult r = solve(g.cases[0], g.settings);
  {
    h5::File f = h5::File::create(tmp / "case.h5");
    begin_dataset(f, g.settings, "");
    append_cases(f, {{0, &r}});
    f.close();
  }
  const SchemaReport rep = check_dataset(h5::File::open_read(tmp / "case.h5"));
  INFO((rep.problems.empty() ? std::string() : rep.problems.front()));
  CHECK(rep.ok());
  CHECK(rep.cases_checked == 1);
}

TEST_CASE("dataset: a refined case names its refinement's search in the history group", "[dataset]") {
  ScratchDir tmp("dataset_refined");
  const CaseSpec c = test::at_multiple(test::static_case(90, 1), 1.6);  // a swerve: the refinement runs
  SolveSettings refined;
  refined.de.generations = 40;
  refined.refine.generations = 10;
  const SolveResult plain = solve(c, SolveSettings{}), r = solve(c, refined);
  REQUIRE(r.refinement_search);
  {
    h5::File f = h5::File::create(tmp / "case.h5");
    begin_dataset(f, refined, "");
    append_cases(f, {{0, &plain}, {1, &r}});
    f.close();
  }
  const h5::File f = h5::File::open_read(tmp / "case.h5");
  CHECK(check_dataset(f).ok());
  CHECK(!f.root().open_group("cases/" + case_group_name(0) + "/history").has_attr("refinement_search"));
  const h5::Group h = f.root().open_group("cases/" + case_group_name(1) + "/history");
  CHECK(h.attr<std::int64_t>("refinement_search") == static_cast<std::int64_t>(*r.refinement_search));
}

TEST_CASE("dataset: schema/dataset.md describes every attribute, field and dataset of the layout", "[dataset]") {
  const std::string doc = test::slurp(std::string(SWERVE_SOURCE_DIR) + "/schema/dataset.md");
  std::vector<LayoutItem> all;
  for (const auto& items : {root_attribute_layout(), summary_layout(), timing_layout(), case_attribute_layout()})
    all.insert(all.end(), items.begin(), items.end());
  for (const LayoutItem& d : case_dataset_layout()) {
    LayoutItem i = d;
    if (i.name.starts_with("trajectory/")) i.name = i.name.substr(11);  // listed as column names
    all.push_back(i);
  }
  for (const LayoutItem& i : all) {
    INFO(i.name);
    CHECK(doc.find(i.name) != std::string::npos);
  }
}
