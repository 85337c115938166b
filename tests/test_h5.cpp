#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "generator/io/atomic_file.hpp"
#include "generator/io/h5.hpp"
#include "generator/util/error.hpp"
#include "test_sweep_fixture.hpp"

namespace fs = std::filesystem;
using namespace swerve;
using namespace swerve::h5;

namespace {

using swerve::test::slurp;

template <class T>
std::vector<T> ramp(std::size_t n, T step) {
  std::vector<T> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<T>(static_cast<T>(i) * step);
  return v;
}

// A file with one of everything; used for round trips and the byte-identity check.
void write_sample(const fs::path& path) {
  File f = File::create(path);
  f.root().set_attr("swerve_version", "0.1.0");
  f.root().set_attr("seed", std::int64_t{42});
  Group sim = f.root().create_group("cases/0007/sim");
  write_column(sim, "t", ramp<double>(101, 0.01), "s", "simulation time");
  std::vector<double> big(20000);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = std::sin(0.001 * static_cast<double>(i));
  write_column(sim, "steer", big, "rad", "road-wheel angle", Storage{.deflate = true});
  write_matrix(sim, "state", ramp<double>(6 * 50, 0.5), 50, 6, "1", "X Y psi vx vy r per row");
  TableWriter t(f.root(), "summary",
                {{"speed_mps", Dtype::f64, "m/s"}, {"flag", Dtype::i32, "1"}, {"surface", Dtype::str, "", 8}},
                "one row per case");
  t.append({std::vector<double>{10, 20}, std::vector<std::int32_t>{0, 1}, std::vector<std::string>{"dry", "ice"}});
  f.close();
}

}  // namespace

TEST_CASE("h5: 1-D and 2-D arrays of every type round-trip with unit and description", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  const fs::path p = tmp / "arrays.h5";
  const auto d = ramp<double>(1000, 0.125);
  const std::vector<std::int64_t> i64{std::numeric_limits<std::int64_t>::min(), -1, 0,
                                      std::numeric_limits<std::int64_t>::max()};
  const std::vector<std::uint64_t> u64{0, 1, std::numeric_limits<std::uint64_t>::max()};
  const std::vector<std::int32_t> i32{std::numeric_limits<std::int32_t>::min(), 7,
                                      std::numeric_limits<std::int32_t>::max()};
  const std::vector<std::uint8_t> u8{0, 128, 255};
  const auto m = ramp<double>(3 * 4, 1.5);
  const std::vector<std::uint8_t> mu8{1, 2, 3, 4, 5, 6};
  {
    File f = File::create(p);
    const Group& g = f.root();
    write_column(g, "d", d, "m", "distance");
    write_column(g, "d_z", d, "m", "distance, compressed", Storage{.deflate = true, .chunk_rows = 100});
    write_column(g, "i64", i64, "1", "");
    write_column(g, "u64", u64, "1", "");
    write_column(g, "i32", i32, "1", "");
    write_column(g, "u8", u8, "1", "");
    write_column(g, "empty", std::vector<double>{}, "s", "no samples");
    write_matrix(g, "m", m, 3, 4, "N", "forces");
    write_matrix(g, "m_z", m, 3, 4, "N", "forces", Storage{.deflate = true});
    write_matrix(g, "mu8", mu8, 2, 3, "1", "flags");
    f.close();
  }
  File f = File::open_read(p);
  const Group& g = f.root();
  CHECK(read_column<double>(g, "d") == d);
  CHECK(read_column<double>(g, "d_z") == d);
  CHECK(read_column<std::int64_t>(g, "i64") == i64);
  CHECK(read_column<std::uint64_t>(g, "u64") == u64);
  CHECK(read_column<std::int32_t>(g, "i32") == i32);
  CHECK(read_column<std::uint8_t>(g, "u8") == u8);
  CHECK(read_column<double>(g, "empty").empty());
  // Widening within a kind is allowed.
  CHECK(read_column<std::int64_t>(g, "i32") == std::vector<std::int64_t>(i32.begin(), i32.end()));
  for (const char* name : {"m", "m_z"}) {
    Matrix<double> mm = read_matrix<double>(g, name);
    CHECK(mm.rows == 3);
    CHECK(mm.cols == 4);
    CHECK(mm.values == m);
    CHECK(mm.at(2, 1) == m[2 * 4 + 1]);
  }
  CHECK(read_matrix<std::uint8_t>(g, "mu8").values == mu8);
  Dataset ds = g.open_dataset("d");
  CHECK(ds.attr<std::string>("unit") == "m");
  CHECK(ds.attr<std::string>("description") == "distance");
  CHECK(ds.shape() == std::vector<std::size_t>{1000});
  CHECK(g.open_dataset("m").shape() == std::vector<std::size_t>{3, 4});
}

TEST_CASE("h5: reading with the wrong type, rank or name is an InputError", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  const fs::path p = tmp / "types.h5";
  {
    File f = File::create(p);
    write_column(f.root(), "i64", std::vector<std::int64_t>{1, 2}, "1", "");
    write_column(f.root(), "d", std::vector<double>{1, 2}, "1", "");
    f.close();
  }
  File f = File::open_read(p);
  REQUIRE_THROWS_AS(read_column<double>(f.root(), "i64"), InputError);         // int as float
  REQUIRE_THROWS_AS(read_column<std::int32_t>(f.root(), "i64"), InputError);   // narrowing
  REQUIRE_THROWS_AS(read_column<std::uint64_t>(f.root(), "i64"), InputError);  // sign
  REQUIRE_THROWS_AS(read_matrix<double>(f.root(), "d"), InputError);           // rank
  REQUIRE_THROWS_WITH(read_column<double>(f.root(), "nope"), Catch::Contains("types.h5") && Catch::Contains("nope"));
  REQUIRE_THROWS_AS(write_column(f.root(), "x", std::vector<double>{1}, "", ""), std::invalid_argument);
  REQUIRE_THROWS_AS(write_matrix(f.root(), "x", std::vector<double>{1, 2, 3}, 2, 2, "1", ""), std::invalid_argument);
}

TEST_CASE("h5: attributes on file, group and dataset round-trip", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  const fs::path p = tmp / "attrs.h5";
  const std::vector<double> arr{1.5, -2.25, 1e300};
  const std::vector<std::string> names{"speed_mps", "", "gap_m"};
  {
    File f = File::create(p);
    f.root().set_attr("pi", 3.141592653589793);
    f.root().set_attr("n", 7);  // int literal goes to int64
    f.root().set_attr("big", std::uint64_t{1} << 40);
    f.root().set_attr("commit", "abc123");
    f.root().set_attr("fixed", "dry tarmac", StrKind::fixed);
    f.root().set_attr("empty_fixed", "", StrKind::fixed);
    Group g = f.root().create_group("g");
    g.set_attr("arr", std::span<const double>(arr));
    g.set_attr("names", std::span<const std::string>(names));
    g.set_attr("names_fixed", std::span<const std::string>(names), StrKind::fixed);
    g.set_attr("replaced", 1.0);
    g.set_attr("replaced", "now a string");  // replacing may change the type
    Dataset ds = write_column(g, "x", std::vector<double>{1}, "m", "");
    ds.set_attr("count", std::int64_t{-5});
    REQUIRE_THROWS_AS(f.root().set_attr("too_big", std::numeric_limits<std::uint64_t>::max()), std::invalid_argument);
    f.close();
  }
  File f = File::open_read(p);
  CHECK(f.root().attr<double>("pi") == 3.141592653589793);
  CHECK(f.root().attr<std::int64_t>("n") == 7);
  CHECK(f.root().attr<std::int64_t>("big") == (std::int64_t{1} << 40));
  CHECK(f.root().attr<std::string>("commit") == "abc123");
  CHECK(f.root().attr<std::string>("fixed") == "dry tarmac");
  CHECK(f.root().attr<std::string>("empty_fixed").empty());
  CHECK_FALSE(f.root().has_attr("too_big"));
  Group g = f.root().open_group("g");
  CHECK(g.attr<std::vector<double>>("arr") == arr);
  CHECK(g.attr<std::vector<std::string>>("names") == names);
  CHECK(g.attr<std::vector<std::string>>("names_fixed") == names);
  CHECK(g.attr<std::string>("replaced") == "now a string");
  CHECK(g.open_dataset("x").attr<std::int64_t>("count") == -5);
  REQUIRE_THROWS_AS(g.attr<double>("replaced"), InputError);
  REQUIRE_THROWS_AS(g.attr<double>("arr"), InputError);  // three values, not one
  REQUIRE_THROWS_WITH(g.attr<double>("missing"), Catch::Contains("attrs.h5") && Catch::Contains("missing"));
}

TEST_CASE("h5: nested groups are created, found and listed", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  const fs::path p = tmp / "groups.h5";
  {
    File f = File::create(p);
    Group c = f.root().create_group("grid/cases/0001");
    CHECK(c.path() == "/grid/cases/0001");
    f.root().require_group("grid/cases/0002");
    f.root().require_group("grid/cases/0002");  // second time opens
    f.root().open_group("grid").create_group("meta");
    REQUIRE_THROWS_AS(f.root().create_group("grid/cases"), InputError);
    write_column(f.root().open_group("grid"), "speeds", std::vector<double>{1}, "m/s", "");
    f.close();
  }
  File f = File::open_rw(p);
  CHECK(f.root().exists("grid/cases/0001"));
  CHECK(f.root().exists("/grid/cases/0002"));
  CHECK_FALSE(f.root().exists("grid/cases/0003"));
  CHECK_FALSE(f.root().exists("nothing/below/here"));
  CHECK(f.root().children() == std::vector<std::string>{"grid"});
  CHECK(f.root().open_group("grid").children() == std::vector<std::string>{"cases", "meta", "speeds"});
  CHECK(f.root().open_group("grid/cases").children() == std::vector<std::string>{"0001", "0002"});
  REQUIRE_THROWS_AS(f.root().open_group("grid/none"), InputError);
  f.root().create_group("added_later");  // read-write open
  f.close();
  CHECK(File::open_read(p).root().exists("added_later"));
}

TEST_CASE("h5: compound table round-trips, appends in batches and stores units", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  const fs::path p = tmp / "table.h5";
  const std::vector<Field> fields{{"case_id", Dtype::u64, "1"},  {"speed_mps", Dtype::f64, "m/s"},
                                  {"gap_m", Dtype::f64, "m"},    {"seed", Dtype::i64, "1"},
                                  {"flag", Dtype::i32, "1"},     {"success", Dtype::u8, "1"},
                                  {"surface", Dtype::str, "", 4}};
  {
    File f = File::create(p);
    TableWriter t(f.root(), "summary", fields, "one row per case", 4);
    CHECK(t.rows() == 0);
    t.append({std::vector<std::uint64_t>{0, 1, 2}, std::vector<double>{8.3, 13.9, 22.2},
              std::vector<double>{20, 30, 40}, std::vector<std::int64_t>{-1, 0, 1}, std::vector<std::int32_t>{0, 1, 4},
              std::vector<std::uint8_t>{1, 0, 0}, std::vector<std::string>{"dry", "wet", "snow"}});
    CHECK(t.rows() == 3);
    // Misuse is caught before anything is written.
    REQUIRE_THROWS_AS(t.append({std::vector<double>{1}}), std::invalid_argument);
    REQUIRE_THROWS_AS(t.append({std::vector<std::uint64_t>{3}, std::vector<double>{1}, std::vector<double>{1, 2},
                                std::vector<std::int64_t>{1}, std::vector<std::int32_t>{1},
                                std::vector<std::uint8_t>{1}, std::vector<std::string>{"ice"}}),
                      std::invalid_argument);
    REQUIRE_THROWS_AS(t.append({std::vector<std::uint64_t>{3}, std::vector<double>{1}, std::vector<double>{1},
                                std::vector<std::int64_t>{1}, std::vector<std::int32_t>{1},
                                std::vector<std::uint8_t>{1}, std::vector<std::string>{"toolong"}}),
                      InputError);
    CHECK(t.rows() == 3);
    f.close();
  }
  {
    File f = File::open_rw(p);
    TableWriter t = TableWriter::open(f.root(), "summary");
    CHECK(t.rows() == 3);
    CHECK(t.fields().size() == fields.size());
    // 6 more rows: crosses the 4-row chunk boundary.
    t.append({std::vector<std::uint64_t>{3, 4, 5, 6, 7, 8}, std::vector<double>(6, 30.5), std::vector<double>(6, 50.0),
              std::vector<std::int64_t>(6, 9), std::vector<std::int32_t>(6, 2), std::vector<std::uint8_t>(6, 1),
              std::vector<std::string>(6, "ice")});
    CHECK(t.rows() == 9);
    f.close();
  }
  File f = File::open_read(p);
  Table t = read_table(f.root(), "summary");
  REQUIRE(t.rows() == 9);
  REQUIRE(t.fields.size() == fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    CHECK(t.fields[i].name == fields[i].name);
    CHECK(t.fields[i].type == fields[i].type);
    CHECK(t.fields[i].unit == fields[i].unit);
    CHECK(t.fields[i].str_bytes == fields[i].str_bytes);
  }
  CHECK(t.get<std::uint64_t>("case_id") == std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(t.get<double>("speed_mps")[1] == 13.9);
  CHECK(t.get<double>("speed_mps")[8] == 30.5);
  CHECK(t.get<std::int64_t>("seed")[0] == -1);
  CHECK(t.get<std::int32_t>("flag")[2] == 4);
  CHECK(t.get<std::uint8_t>("success")[0] == 1);
  CHECK(t.get<std::string>("surface") ==
        std::vector<std::string>{"dry", "wet", "snow", "ice", "ice", "ice", "ice", "ice", "ice"});
  Dataset ds = f.root().open_dataset("summary");
  CHECK(ds.attr<std::vector<std::string>>("units") == std::vector<std::string>{"1", "m/s", "m", "1", "1", "1", ""});
  CHECK(ds.attr<std::string>("gap_m_unit") == "m");
  CHECK(ds.attr<std::string>("description") == "one row per case");
  REQUIRE_THROWS_AS(read_table(f.root(), "summary_missing"), InputError);
}

TEST_CASE("h5: write_table writes a Table in one call", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  const fs::path p = tmp / "wt.h5";
  Table in;
  in.fields = {{"x_m", Dtype::f64, "m"}, {"name", Dtype::str, "", 3}};
  in.columns = {std::vector<double>{1, 2}, std::vector<std::string>{"abc", ""}};
  {
    File f = File::create(p);
    write_table(f.root(), "t", in, "two rows");
    write_table(f.root(), "empty", Table{in.fields, {std::vector<double>{}, std::vector<std::string>{}}}, "");
    f.close();
  }
  File f = File::open_read(p);
  Table out = read_table(f.root(), "t");
  CHECK(out.columns == in.columns);
  CHECK(read_table(f.root(), "empty").rows() == 0);
  REQUIRE_THROWS_AS(read_table(f.root(), "t/x"), InputError);
}

TEST_CASE("h5: the same content written twice gives byte-identical files", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  write_sample(tmp / "a.h5");
  write_sample(tmp / "b.h5");
  const std::string a = slurp(tmp / "a.h5"), b = slurp(tmp / "b.h5");
  CHECK(a.size() > 1000);
  CHECK(a == b);
}

TEST_CASE("h5: deflate shrinks a smooth array", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  std::vector<double> v(100000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.001 * static_cast<double>(i / 10);
  for (bool deflate : {false, true}) {
    File f = File::create(tmp / (deflate ? "z.h5" : "raw.h5"));
    write_column(f.root(), "v", v, "1", "", Storage{.deflate = deflate});
    f.close();
  }
  const auto raw = fs::file_size(tmp / "raw.h5"), z = fs::file_size(tmp / "z.h5");
  CHECK(raw > 800000);
  CHECK(z * 4 < raw);
  CHECK(read_column<double>(File::open_read(tmp / "z.h5").root(), "v") == v);
}

TEST_CASE("h5: missing, non-HDF5 and truncated files are InputErrors naming the file", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  REQUIRE_THROWS_WITH(File::open_read(tmp / "missing.h5"), Catch::Contains("missing.h5"));
  { std::ofstream(tmp / "text.h5") << "time,speed\n0,1\n"; }
  REQUIRE_THROWS_WITH(File::open_read(tmp / "text.h5"), Catch::Contains("text.h5") && Catch::Contains("not an HDF5"));
  REQUIRE_THROWS_AS(File::open_rw(tmp / "text.h5"), InputError);
  { std::ofstream(tmp / "empty.h5"); }
  REQUIRE_THROWS_AS(File::open_read(tmp / "empty.h5"), InputError);
  REQUIRE_THROWS_AS(File::open_read(tmp.dir), InputError);

  write_sample(tmp / "half.h5");
  fs::resize_file(tmp / "half.h5", fs::file_size(tmp / "half.h5") / 2);
  REQUIRE_THROWS_WITH(File::open_read(tmp / "half.h5"), Catch::Contains("half.h5"));
  REQUIRE_THROWS_AS(File::open_rw(tmp / "half.h5"), InputError);

  // Only the superblock survives: still an error, not a crash.
  write_sample(tmp / "head.h5");
  fs::resize_file(tmp / "head.h5", 100);
  REQUIRE_THROWS_AS(File::open_read(tmp / "head.h5"), InputError);

  REQUIRE_THROWS_WITH(File::create(tmp / "no_dir" / "x.h5"), Catch::Contains("x.h5"));
}

TEST_CASE("h5: a file written through AtomicOutput appears only on commit", "[h5]") {
  swerve::test::ScratchDir tmp("h5");
  const fs::path final_path = tmp / "case.h5";
  {
    AtomicOutput out(final_path);
    File f = File::create(out.temp());
    write_column(f.root(), "t", std::vector<double>{0, 1}, "s", "");
    f.close();
    CHECK_FALSE(fs::exists(final_path));
    out.commit();
  }
  CHECK(read_column<double>(File::open_read(final_path).root(), "t") == std::vector<double>{0, 1});
  CHECK(std::distance(fs::directory_iterator(tmp.dir), fs::directory_iterator()) == 1);
}
