#pragma once
// A thin RAII layer over the HDF5 1.10 C API for swerve's output files.
//
//   File f = File::create("run.h5");              // truncates; File::open_read / open_rw
//   Group sim = f.root().require_group("cases/0007/sim");
//   write_column(sim, "t", t_s, "s", "simulation time");     // 1-D, `unit` attribute
//   write_matrix(sim, "x", states, rows, cols, "1", "state rows"); // 2-D row-major
//   sim.set_attr("dt_s", 0.001);  sim.set_attr("surface", "dry");
//   TableWriter summary(f.root(), "summary",
//       {{"speed_mps", Dtype::f64, "m/s"}, {"surface", Dtype::str, "", 8}}, "one row per case");
//   summary.append({speeds, surfaces});          // chunked + unlimited: append in batches
//   f.close();                                    // flush and close; report errors
//   ...
//   std::vector<double> t = read_column<double>(File::open_read("run.h5").root(), "cases/0007/sim/t");
//   Table s = read_table(...);                    // h5py: f['summary'][()] -> numpy structured array
//
// Conventions
// - Every dataset carries string attributes `unit` (never empty: "1" means
//   dimensionless) and `description`. A table carries `units` (a string array
//   parallel to its fields), `<field>_unit` per field, and `description`.
// - Determinism: object timestamps are switched off for the root group, every
//   group and every dataset, and nothing else in the file depends on the clock or
//   the file name, so the same calls on the same data give byte-identical files.
// - Format (libver bounds V18..V18): the HDF5 1.8 object format. It has
//   everything used here (compound types, chunking, deflate, variable-length
//   strings, dense attributes) and is read by every HDF5 >= 1.8 reader (h5py,
//   h5dump, HDFView, MATLAB, pandas/PyTables), whereas 1.10-only structures
//   (superblock v3, the new chunk indexes) are rejected by 1.8-based tools.
// - Errors: the library's own stderr error printing is switched off; failures
//   throw swerve::InputError whose one-line message names the file, the object
//   and the innermost HDF5 reason. Opening a missing, non-HDF5 or damaged file
//   throws InputError as well. Misuse of the API (empty unit, column lengths
//   that disagree) throws std::invalid_argument.
// - Handles are move-only and close in their destructors. A Group or Dataset
//   that outlives its File keeps the file open until it is destroyed, so close
//   or drop them before AtomicOutput::commit() on the file.
// - The Debian HDF5 build is thread-safe (one global lock): calls from several
//   threads are serialised, not parallel.
#include <hdf5.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace swerve::h5 {

// Owns one hid_t and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  void reset() noexcept;
  // Closes now and reports failure (the destructor cannot).
  void close(std::string_view context);

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Scalar and string-array attributes, shared by groups (and the file's root) and datasets.
// Writing an existing attribute replaces it.
enum class StrKind { variable, fixed };

class Object {
 public:
  hid_t id() const { return handle_.get(); }
  std::string path() const;  // HDF5 path inside the file, e.g. "/cases/0007"

  void set_attr(std::string_view name, double value) const;
  void set_attr(std::string_view name, std::int64_t value) const;
  template <class I>
  requires std::is_integral_v<I> &&
      (!std::is_same_v<I, std::int64_t>)void set_attr(std::string_view name, I value) const {
    set_attr(name, checked_i64(value));
  }
  void set_attr(std::string_view name, std::string_view value, StrKind kind = StrKind::variable) const;
  void set_attr(std::string_view name, const char* value, StrKind kind = StrKind::variable) const {
    set_attr(name, std::string_view(value), kind);
  }
  void set_attr(std::string_view name, std::span<const double> values) const;
  void set_attr(std::string_view name, std::span<const std::string> values, StrKind kind = StrKind::variable) const;

  bool has_attr(std::string_view name) const;
  // T is one of double, std::int64_t, std::string, std::vector<double>,
  // std::vector<std::string>; reads fixed and variable-length strings alike.
  template <class T>
  T attr(std::string_view name) const;

 protected:
  Object() = default;
  explicit Object(Handle h) : handle_(std::move(h)) {}
  Handle handle_;

 private:
  template <class I>
  static std::int64_t checked_i64(I value) {
    if constexpr (std::is_unsigned_v<I> && sizeof(I) >= sizeof(std::int64_t)) {
      if (value > static_cast<I>(std::numeric_limits<std::int64_t>::max()))
        throw std::invalid_argument("h5: integer attribute value does not fit in int64");
    }
    return static_cast<std::int64_t>(value);
  }
};

class Dataset;

class Group : public Object {
 public:
  Group() = default;
  // Creates `path` ("a/b/c", relative to this group); missing intermediate
  // groups are created too. Throws if `path` already exists.
  Group create_group(std::string_view path) const;
  Group open_group(std::string_view path) const;
  Group require_group(std::string_view path) const;  // open, or create if missing
  Dataset open_dataset(std::string_view path) const;
  bool exists(std::string_view path) const;   // any link; false if an intermediate is missing
  std::vector<std::string> children() const;  // link names, in name order

  explicit Group(Handle h) : Object(std::move(h)) {}  // adopts an open group id
};

// The link names of an open group, in name order (what Group::children() returns), for
// code that walks raw ids. Walks the links in storage order and sorts the names itself:
// in libhdf5 1.10 any listing in name order (H5Lget_name_by_idx, H5Literate with
// H5_ITER_INC) first builds a table of the links, and when a damaged link heap makes that
// build fail part-way, freeing the table frees unset pointers (crashes found by fuzz_h5).
// The storage-order walk decodes one link at a time and stops with an error instead.
std::vector<std::string> link_names(hid_t group);
// The attribute names of an open object, in name order, the same way and for the same reason
// (more than 8 attributes live in a fractal heap too).
std::vector<std::string> attribute_names(hid_t object);
// The reason of the HDF5 call that just failed, in one line (its error stack's
// outermost and innermost descriptions); call it before any other HDF5 call.
std::string failure_reason();

class Dataset : public Object {
 public:
  Dataset() = default;
  std::vector<std::size_t> shape() const;

  explicit Dataset(Handle h) : Object(std::move(h)) {}  // adopts an open dataset id
};

class File {
 public:
  static File create(const std::filesystem::path& path);     // truncates an existing file
  static File open_read(const std::filesystem::path& path);  // read-only
  static File open_rw(const std::filesystem::path& path);    // read-write, must exist
  const Group& root() const { return root_; }                // file attributes live here
  const std::filesystem::path& path() const { return path_; }
  void flush() const;
  void close();  // flush, close, throw on failure; the destructor closes silently

 private:
  File(std::filesystem::path path, Handle file);
  std::filesystem::path path_;
  Handle file_;
  Group root_;
};

// Where a dataset's values are stored; every layout is checked by a checksum
// that every HDF5 reader verifies as it reads. Up to compact_max_bytes they
// live in the dataset's object header (compact layout), covered by the
// header's own checksum; larger arrays, or any with deflate or chunk_rows set,
// are chunked, each chunk with a Fletcher-32 checksum, in chunks of chunk_rows
// rows (0: about 64 KiB per chunk). deflate adds shuffle + gzip level 4: worth
// it above ~10^4 values. (Small arrays are not chunked because each chunked
// dataset has a chunk index node of about 2 KiB: a sweep's file much larger.)
struct Storage {
  bool deflate = false;
  std::size_t chunk_rows = 0;
};
inline constexpr std::size_t compact_max_bytes = 32 * 1024;
// One chunk of `rows` rows, never compact: values whose bytes must lie apart
// from every header (a table that differs between runs, e.g. /timing).
inline Storage one_chunk(std::size_t rows) { return {false, std::max<std::size_t>(1, rows)}; }

// The creation properties of a dataset of `dims` (first dimension chunked) and
// elements of elem_bytes, with the Storage rules above and no timestamps: for a
// dataset made with the C API directly (a fixed compound table).
Handle dataset_creation_properties(hid_t loc, const std::vector<hsize_t>& dims, std::size_t elem_bytes,
                                   Storage storage = {});

// 1-D arrays. `unit` must not be empty ("1" for dimensionless).
Dataset write_column(const Group& g, std::string_view name, std::span<const double> values, std::string_view unit,
                     std::string_view description, Storage storage = {});
Dataset write_column(const Group& g, std::string_view name, std::span<const std::int64_t> values, std::string_view unit,
                     std::string_view description, Storage storage = {});
Dataset write_column(const Group& g, std::string_view name, std::span<const std::uint64_t> values,
                     std::string_view unit, std::string_view description, Storage storage = {});
Dataset write_column(const Group& g, std::string_view name, std::span<const std::int32_t> values, std::string_view unit,
                     std::string_view description, Storage storage = {});
Dataset write_column(const Group& g, std::string_view name, std::span<const std::uint8_t> values, std::string_view unit,
                     std::string_view description, Storage storage = {});

// 2-D arrays, row-major: values.size() == rows * cols.
Dataset write_matrix(const Group& g, std::string_view name, std::span<const double> values, std::size_t rows,
                     std::size_t cols, std::string_view unit, std::string_view description, Storage storage = {});
Dataset write_matrix(const Group& g, std::string_view name, std::span<const std::int64_t> values, std::size_t rows,
                     std::size_t cols, std::string_view unit, std::string_view description, Storage storage = {});
Dataset write_matrix(const Group& g, std::string_view name, std::span<const std::uint64_t> values, std::size_t rows,
                     std::size_t cols, std::string_view unit, std::string_view description, Storage storage = {});
Dataset write_matrix(const Group& g, std::string_view name, std::span<const std::int32_t> values, std::size_t rows,
                     std::size_t cols, std::string_view unit, std::string_view description, Storage storage = {});
Dataset write_matrix(const Group& g, std::string_view name, std::span<const std::uint8_t> values, std::size_t rows,
                     std::size_t cols, std::string_view unit, std::string_view description, Storage storage = {});

template <class T>
struct Matrix {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<T> values;  // row-major
  const T& at(std::size_t r, std::size_t c) const { return values[r * cols + c]; }
};

// T is double, std::int64_t, std::uint64_t, std::int32_t or std::uint8_t. The
// stored type must be of the same kind (float / signed / unsigned) and no wider.
template <class T>
std::vector<T> read_column(const Group& g, std::string_view path);
template <class T>
Matrix<T> read_matrix(const Group& g, std::string_view path);

// ---- Compound tables -------------------------------------------------------

// The order matches the alternatives of Column and ColumnView.
enum class Dtype { f64, i64, u64, i32, u8, str };

struct Field {
  std::string name;
  Dtype type = Dtype::f64;
  std::string unit;           // required for numeric fields; may be empty for str
  std::size_t str_bytes = 0;  // fixed length of a str field (UTF-8 bytes, null-padded)
};

using Column = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint64_t>,
                            std::vector<std::int32_t>, std::vector<std::uint8_t>, std::vector<std::string>>;
using ColumnView =
    std::variant<std::span<const double>, std::span<const std::int64_t>, std::span<const std::uint64_t>,
                 std::span<const std::int32_t>, std::span<const std::uint8_t>, std::span<const std::string>>;
ColumnView view(const Column& column);

struct Table {
  std::vector<Field> fields;
  std::vector<Column> columns;  // parallel to fields
  std::size_t rows() const;
  const Column& column(std::string_view name) const;  // std::out_of_range if absent
  template <class T>
  const std::vector<T>& get(std::string_view name) const {
    return std::get<std::vector<T>>(column(name));
  }
};

// A 1-D compound dataset, chunked with unlimited length, shuffle + gzip 4.
class TableWriter {
 public:
  TableWriter(const Group& g, std::string_view name, std::vector<Field> fields, std::string_view description,
              std::size_t chunk_rows = 1024);
  static TableWriter open(const Group& g, std::string_view name);  // append to an existing table
  // One view per field, in field order, all of the same length.
  void append(const std::vector<ColumnView>& columns);
  std::size_t rows() const { return rows_; }
  const std::vector<Field>& fields() const { return fields_; }

 private:
  TableWriter(Dataset ds, std::vector<Field> fields, std::size_t rows);
  Dataset ds_;
  std::vector<Field> fields_;
  std::size_t rows_ = 0;
};

void write_table(const Group& g, std::string_view name, const Table& table, std::string_view description);
Table read_table(const Group& g, std::string_view path);

}  // namespace swerve::h5
