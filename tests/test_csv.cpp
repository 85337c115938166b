#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "generator/io/atomic_file.hpp"
#include "generator/io/csv.hpp"
#include "generator/util/error.hpp"
#include "test_sweep_fixture.hpp"

namespace fs = std::filesystem;
using namespace swerve;

TEST_CASE("csv: written doubles read back bit for bit", "[csv]") {
  swerve::test::ScratchDir tmp("csv");
  const double tiny = std::numeric_limits<double>::denorm_min();
  CsvTable t;
  t.names = {"t_s", "value"};
  t.columns = {{0.0, 1e-300, 0.1, 1.0 / 3.0, 2.5},
               {-0.0, std::numeric_limits<double>::max(), tiny, -123456789.125, 3.141592653589793}};
  write_numeric_csv(tmp.dir / "out.csv", t);
  CHECK(tmp.entries() == 1);  // no temp file left behind
  CsvTable back = read_numeric_csv(tmp.dir / "out.csv", {"t_s", "value"}, {.strictly_increasing = {"t_s"}});
  CHECK(back.names == t.names);
  REQUIRE(back.rows() == 5);
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t r = 0; r < 5; ++r) {
      CHECK(back.columns[k][r] == t.columns[k][r]);
      CHECK(std::signbit(back.columns[k][r]) == std::signbit(t.columns[k][r]));
    }
  REQUIRE_THROWS_AS(write_numeric_csv(tmp.dir / "bad.csv", CsvTable{{"a,b"}, {{1.0}}}), std::invalid_argument);
  REQUIRE_THROWS_AS(write_numeric_csv(tmp.dir / "bad.csv", CsvTable{{"a", "b"}, {{1.0}, {}}}), std::invalid_argument);
  CHECK_FALSE(fs::exists(tmp.dir / "bad.csv"));
}

TEST_CASE("csv: tolerated layout variations", "[csv]") {
  swerve::test::ScratchDir tmp("csv");
  fs::path p = tmp.put("crlf.csv", "\xEF\xBB\xBF speed_mps ,gap_m,extra\r\n\r\n+1.5, 2e1 ,0\r\n3,  40,  -1\r\n\r\n");
  CsvTable t = read_numeric_csv(p, {"gap_m", "speed_mps"});
  CHECK(t.names == std::vector<std::string>{"speed_mps", "gap_m", "extra"});
  CHECK(t.column("speed_mps") == std::vector<double>{1.5, 3});
  CHECK(t.column("gap_m") == std::vector<double>{20, 40});
  CHECK(t.has("extra"));
  REQUIRE_THROWS_AS(t.column("nope"), std::out_of_range);
}

TEST_CASE("csv: errors name the file, the line and the column", "[csv]") {
  swerve::test::ScratchDir tmp("csv");
  auto err = [&](const std::string& text, const std::vector<std::string>& required = {"a", "b"},
                 const CsvOptions& opt = {}) -> std::string {
    fs::path p = tmp.put("in.csv", text);
    try {
      read_numeric_csv(p, required, opt);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string f = (tmp.dir / "in.csv").string();
  CHECK(err("") == f + ": empty file (no header line)");
  CHECK(err("\n\n") == f + ": empty file (no header line)");
  CHECK(err("a,b\n") == f + ": header but no data rows");
  CHECK(err("a,c\n1,2\n") == f + ":1: missing required column 'b'");
  CHECK(err("a,b,c\n1,2,3\n", {"a", "b"}, {.reject_unknown_columns = true, .strictly_increasing = {}}) ==
        f + ":1: column 3 'c': unknown column (expected: a, b)");
  CHECK(err("a,b,a\n1,2,3\n") == f + ":1: column 3 'a': duplicate column name");
  CHECK(err("a,,b\n1,2,3\n") == f + ":1: column 2: empty column name");
  CHECK(err("a,b\n1,2\n3,x2\n") == f + ":3: column 2 'b': 'x2' is not a number");
  CHECK(err("a,b\n1,2\n3,2.5.1\n") == f + ":3: column 2 'b': '2.5.1' is not a number");
  CHECK(err("a,b\n1,2\n\n3,2,7\n") == f + ":4: expected 2 fields, found 3");
  CHECK(err("a,b\n1\n") == f + ":2: expected 2 fields, found 1");
  CHECK(err("a,b\n1, \n") == f + ":2: column 2 'b': empty field");
  CHECK(err("a,b\nnan,1\n") == f + ":2: column 1 'a': 'nan' is not a finite number");
  CHECK(err("a,b\n1,inf\n") == f + ":2: column 2 'b': 'inf' is not a finite number");
  CHECK(err("a,b\n1,0\n2,0\n2,0\n", {"a"}, {.strictly_increasing = {"a"}}) ==
        f + ":4: column 1 'a': 2 does not exceed the previous value 2 (values must increase strictly)");
  // A strictly increasing column is required even when not listed.
  CHECK(err("a,b\n1,0\n", {"a"}, {.strictly_increasing = {"t"}}) == f + ":1: missing required column 't'");
  CHECK(err("a,b\n1,2\n", {"a"}, {.strictly_increasing = {"b"}}) == "no error");
  REQUIRE_THROWS_WITH(read_numeric_csv(tmp.dir / "none.csv", {}), Catch::Contains("none.csv"));
}

TEST_CASE("atomic output: nothing at the final path unless committed, no temp left", "[csv][atomic]") {
  swerve::test::ScratchDir tmp("csv");
  const fs::path final_path = tmp.dir / "result.csv";
  {
    AtomicOutput out(final_path);
    CHECK(out.temp().parent_path() == tmp.dir);
    std::ofstream(out.temp()) << "partial";
    CHECK(fs::exists(out.temp()));
  }  // not committed
  CHECK_FALSE(fs::exists(final_path));
  CHECK(tmp.entries() == 0);

  try {
    AtomicOutput out(final_path);
    std::ofstream(out.temp()) << "partial";
    throw std::runtime_error("simulated failure mid-write");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(fs::exists(final_path));
  CHECK(tmp.entries() == 0);

  // Commit replaces an existing file.
  std::ofstream(final_path) << "old";
  {
    AtomicOutput out(final_path);
    std::ofstream(out.temp()) << "new";
    out.commit();
    CHECK(out.committed());
    REQUIRE_THROWS_AS(out.commit(), std::logic_error);
  }
  std::ifstream in(final_path);
  std::string content;
  in >> content;
  CHECK(content == "new");
  CHECK(tmp.entries() == 1);

  // Commit with nothing written is an error and leaves the old file alone.
  {
    AtomicOutput out(final_path);
    REQUIRE_THROWS_AS(out.commit(), InputError);
  }
  CHECK(fs::exists(final_path));
  CHECK(tmp.entries() == 1);
  REQUIRE_THROWS_AS(AtomicOutput(tmp.dir), InputError);  // a directory is no output file
}

TEST_CASE("atomic output: unusable directories are refused up front", "[csv][atomic]") {
  swerve::test::ScratchDir tmp("csv");
  REQUIRE_THROWS_WITH(check_writable_directory(tmp.dir / "missing"),
                      Catch::Contains("missing") && Catch::Contains("does not exist"));
  REQUIRE_THROWS_WITH(AtomicOutput(tmp.dir / "missing" / "x.h5"), Catch::Contains("missing"));
  fs::path file = tmp.put("plain", "x");
  REQUIRE_THROWS_WITH(check_writable_directory(file), Catch::Contains("not a directory"));
  check_writable_directory(tmp.dir);
  CHECK(tmp.entries() == 1);     // the probe is gone
  check_writable_directory("");  // the working directory

  // chmod does not stop root, so only check it for ordinary users; /sys
  // refuses new files even to root.
  fs::path ro = tmp.dir / "ro";
  fs::create_directory(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) REQUIRE_THROWS_WITH(check_writable_directory(ro), Catch::Contains("not writable"));
  fs::permissions(ro, fs::perms::owner_all);
  if (fs::is_directory("/sys/kernel"))  // sysfs is mounted
    REQUIRE_THROWS_WITH(check_writable_directory("/sys"), Catch::Contains("/sys") && Catch::Contains("not writable"));
}
