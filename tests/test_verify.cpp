// swerve inspect --verify: every dataset carries a checksum, and a flipped
// byte in a case's data or headers is caught and named by case; merge and
// --resume refuse a damaged input.
#include <hdf5.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "generator/io/dataset.hpp"
#include "generator/io/h5.hpp"
#include "generator/sweep/merge.hpp"
#include "generator/sweep/parts.hpp"
#include "generator/sweep/verify.hpp"
#include "generator/util/error.hpp"
#include "test_sweep_fixture.hpp"

using namespace swerve;
namespace fs = std::filesystem;
using swerve::test::ScratchDir;

namespace {

SweepReport sweep(const fs::path& out, std::function<bool()> stop = {}, bool resume = false) {
  SweepOptions o;
  o.threads = 2;
  o.resume = resume;
  o.stop_requested = std::move(stop);
  o.commit_cases = 2;
  o.created_utc = test::fixed_time;
  return run_sweep(parse_grid(test::tiny_grid(2), "tiny.toml"), out, o);
}

std::size_t header_address(const fs::path& file, const std::string& object) {
  const h5::File f = h5::File::open_read(file);
  H5O_info_t info;
  REQUIRE(H5Oget_info_by_name2(f.root().id(), object.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) >= 0);
  return info.addr;
}

// Where the stored bytes of elements 10 and 11 of the float64 `dataset` lie in
// the file: the first place after its object header's start holding their bit
// pattern (compact values sit inside the header, a chunk after it).
std::size_t value_address(const fs::path& file, const std::string& dataset) {
  const std::vector<double> v = h5::read_column<double>(h5::File::open_read(file).root(), dataset);
  REQUIRE(v.size() > 12);
  const std::string pattern(reinterpret_cast<const char*>(&v[10]), 2 * sizeof(double));
  const std::size_t at = test::slurp(file).find(pattern, header_address(file, dataset));
  REQUIRE(at != std::string::npos);
  return at;
}

void flip(const fs::path& file, std::size_t at) {
  std::fstream s(file, std::ios::in | std::ios::out | std::ios::binary);
  s.seekg(static_cast<std::streamoff>(at));
  char c = 0;
  s.get(c);
  s.seekp(static_cast<std::streamoff>(at));
  s.put(static_cast<char>(c ^ 0x04));
  REQUIRE(s.good());
}

}  // namespace

TEST_CASE("verify: a clean dataset verifies, and every dataset in it has a checksum", "[verify]") {
  ScratchDir tmp("verify_clean");
  REQUIRE(sweep(tmp / "run.h5").complete);
  const VerifyReport r = verify_dataset(tmp / "run.h5");
  CHECK(r.ok());
  CHECK(r.unprotected == 0);
  CHECK(r.objects > 8 * 4);
  CHECK(r.bytes > 8 * 1000);
  CHECK_THAT(verify_text(r), Catch::EndsWith(": OK\n"));
}

TEST_CASE("verify: a flipped byte in one case's trajectory or object header is caught and named by case", "[verify]") {
  ScratchDir tmp("verify_flip");
  REQUIRE(sweep(tmp / "run.h5").complete);
  fs::copy_file(tmp / "run.h5", tmp / "data.h5");
  flip(tmp / "data.h5", value_address(tmp / "data.h5", "cases/000002/trajectory/vx_mps") + 9);
  const VerifyReport data = verify_dataset(tmp / "data.h5");
  REQUIRE_FALSE(data.ok());
  CHECK(data.damaged_cases() == std::vector<std::size_t>{2});
  CHECK(data.other.empty());
  CHECK(data.cases.at(2).front().path == "/cases/000002/trajectory/vx_mps");
  CHECK_THAT(data.cases.at(2).front().reason, Catch::Contains("checksum"));
  CHECK_THAT(verify_text(data), Catch::Contains("damaged case 2: /cases/000002/trajectory/vx_mps"));

  fs::copy_file(tmp / "run.h5", tmp / "header.h5");
  flip(tmp / "header.h5", header_address(tmp / "header.h5", "cases/000001/trajectory") + 30);
  const VerifyReport header = verify_dataset(tmp / "header.h5");
  CHECK(header.damaged_cases() == std::vector<std::size_t>{1});
  CHECK_THAT(header.cases.at(1).front().reason, Catch::Contains("checksum"));
}

TEST_CASE("verify: merge refuses a damaged input and writes nothing", "[verify][merge]") {
  ScratchDir tmp("verify_merge");
  REQUIRE(sweep(tmp / "run.h5").complete);
  flip(tmp / "run.h5", value_address(tmp / "run.h5", "cases/000003/trajectory/x_m") + 3);
  CHECK_THROWS_WITH(merge_datasets({tmp / "run.h5"}, tmp / "out.h5", {}), Catch::Contains("cannot merge") &&
                                                                              Catch::Contains("case 3 is damaged") &&
                                                                              Catch::Contains("/cases/000003"));
  CHECK_FALSE(fs::exists(tmp / "out.h5"));
}

TEST_CASE("verify: --resume refuses a damaged part and names it", "[verify][sweep]") {
  ScratchDir tmp("verify_resume");
  std::atomic<int> polls{0};
  const SweepReport first = sweep(tmp / "run.h5", [&] { return ++polls > 3; });
  REQUIRE(first.interrupted);
  const auto parts = list_part_files(tmp / "run.h5.parts");
  REQUIRE_FALSE(parts.empty());
  const PartInfo info = read_part(parts.front());
  const std::string vx = "cases/" + case_group_name(info.cases.front()) + "/trajectory/vx_mps";
  flip(parts.front(), value_address(parts.front(), vx) + 12);
  CHECK_THROWS_WITH(sweep(tmp / "run.h5", {}, true), Catch::Contains(parts.front().string()) &&
                                                         Catch::Contains("is damaged") &&
                                                         Catch::Contains("delete it and its cases are computed again"));
  CHECK_FALSE(fs::exists(tmp / "run.h5"));
}
