#include "generator/io/h5.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include "generator/io/h5_global_heap.hpp"
#include "generator/util/error.hpp"

namespace swerve::h5 {
namespace {

// HDF5 prints its error stack to stderr by default; we report through exceptions.
// Called at every entry point because the setting is per thread.
void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// No HDF5 clean-up at exit: every file swerve writes is closed explicitly
// before it is committed, and HDF5 1.10's atexit handler crashes (SIGSEGV in
// H5F__close_cb) on a file whose flush failed, e.g. on a full disk, turning a
// clear error into a segfault. Must run before any other HDF5 call: a static
// initialiser, so before main() (no other static initialiser calls HDF5).
[[maybe_unused]] const bool no_atexit = [] { return H5dont_atexit() >= 0; }();

// One line from an HDF5 error description: the library's own may span lines
// and, for a failed system call, lists buffers and offsets around the one
// thing a user needs, e.g. "file write failed: No space left on device".
std::string one_line_reason(std::string desc) {
  if (const auto at = desc.find("error message = '"); at != std::string::npos) {
    const auto start = at + 17, end = desc.find('\'', start);
    const std::string message = desc.substr(start, end == std::string::npos ? std::string::npos : end - start);
    desc = desc.substr(0, desc.find(':')) + ": " + message;
  }
  for (char& c : desc)
    if (c == '\n' || c == '\r') c = ' ';
  return desc;
}

// The outermost and innermost descriptions of the current error stack, e.g.
// "unable to open file: truncated file: eof = 1024, ...". Must run before any
// other HDF5 call, which would clear the stack.
std::string hdf5_reason() {
  std::vector<std::string> descs;
  auto walk = [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
    if (e->desc && *e->desc) static_cast<std::vector<std::string>*>(data)->emplace_back(e->desc);
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, walk, &descs);
  if (descs.empty()) return "unknown HDF5 error";
  if (descs.size() == 1 || descs.front() == descs.back()) return one_line_reason(descs.front());
  return one_line_reason(descs.front()) + ": " + one_line_reason(descs.back());
}

// "file.h5:/group/object" for messages.
std::string where(hid_t loc) {
  std::string file(1024, '\0');
  ssize_t n = H5Fget_name(loc, file.data(), file.size());
  file.resize(n > 0 ? std::min<std::size_t>(static_cast<std::size_t>(n), file.size() - 1) : 0);
  std::string obj(1024, '\0');
  n = H5Iget_name(loc, obj.data(), obj.size());
  obj.resize(n > 0 ? std::min<std::size_t>(static_cast<std::size_t>(n), obj.size() - 1) : 0);
  return (file.empty() ? std::string("<hdf5>") : file) + ":" + (obj.empty() ? "/" : obj);
}

[[noreturn]] void fail(hid_t loc, std::string_view what) {
  std::string reason = hdf5_reason();
  throw InputError(fmt::format("{}: {}: {}", where(loc), what, reason));
}

[[noreturn]] void fail_path(const std::filesystem::path& p, std::string_view what) {
  std::string reason = hdf5_reason();
  throw InputError(fmt::format("{}: {}: {}", p.string(), what, reason));
}

hid_t check(hid_t id, hid_t loc, std::string_view what) {
  if (id < 0) fail(loc, what);
  return id;
}
void check(herr_t rc, hid_t loc, std::string_view what) {
  if (rc < 0) fail(loc, what);
}

Handle plist(hid_t cls, hid_t loc) { return {check(H5Pcreate(cls), loc, "cannot create property list"), H5Pclose}; }
Handle type_handle(hid_t id, hid_t loc) { return {check(id, loc, "cannot create datatype"), H5Tclose}; }
Handle space_handle(hid_t id, hid_t loc) { return {check(id, loc, "cannot create dataspace"), H5Sclose}; }

// Object creation lists without timestamps: the only thing that makes two
// writes of the same content differ.
Handle group_cpl(hid_t loc) {
  Handle p = plist(H5P_GROUP_CREATE, loc);
  check(H5Pset_obj_track_times(p.get(), false), loc, "cannot set group properties");
  return p;
}

Handle file_apl(const std::filesystem::path& path) {
  hid_t id = H5Pcreate(H5P_FILE_ACCESS);
  if (id < 0) fail_path(path, "cannot create file access list");
  Handle p(id, H5Pclose);
  if (H5Pset_libver_bounds(id, H5F_LIBVER_V18, H5F_LIBVER_V18) < 0) fail_path(path, "cannot set format version bounds");
  return p;
}

// Chunk rows giving about 64 KiB per chunk; at least one row.
hsize_t auto_chunk_rows(std::size_t row_bytes) {
  return std::max<hsize_t>(1, (64 * 1024) / std::max<std::size_t>(1, row_bytes));
}

// The creation properties of a chunked dataset: dims[0] is the chunked
// dimension, the others are kept whole. Every chunk carries a Fletcher-32
// checksum, which HDF5 checks on every read (h5py and h5dump too), so a damaged
// value fails its read instead of being returned.
Handle chunked_cpl(hid_t loc, const std::vector<hsize_t>& dims, std::size_t row_bytes, bool deflate,
                   std::size_t chunk_rows) {
  Handle p = plist(H5P_DATASET_CREATE, loc);
  check(H5Pset_obj_track_times(p.get(), false), loc, "cannot set dataset properties");
  std::vector<hsize_t> cdims(dims);
  cdims[0] = chunk_rows ? static_cast<hsize_t>(chunk_rows) : auto_chunk_rows(row_bytes);
  check(H5Pset_chunk(p.get(), static_cast<int>(cdims.size()), cdims.data()), loc, "cannot set chunking");
  if (deflate) {
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0)
      throw InputError(where(loc) + ": this HDF5 library has no deflate filter");
    check(H5Pset_shuffle(p.get()), loc, "cannot set shuffle filter");
    check(H5Pset_deflate(p.get(), 4), loc, "cannot set deflate filter");
  }
  check(H5Pset_fletcher32(p.get()), loc, "cannot set Fletcher-32 filter");
  return p;
}

// ---- element types ---------------------------------------------------------

enum class Kind { floating, signed_int, unsigned_int };

template <class T>
struct Traits;
template <>
struct Traits<double> {
  static hid_t mem() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
  static constexpr Kind kind = Kind::floating;
  static constexpr const char* name = "float64";
};
template <>
struct Traits<std::int64_t> {
  static hid_t mem() { return H5T_NATIVE_INT64; }
  static hid_t file() { return H5T_STD_I64LE; }
  static constexpr Kind kind = Kind::signed_int;
  static constexpr const char* name = "int64";
};
template <>
struct Traits<std::uint64_t> {
  static hid_t mem() { return H5T_NATIVE_UINT64; }
  static hid_t file() { return H5T_STD_U64LE; }
  static constexpr Kind kind = Kind::unsigned_int;
  static constexpr const char* name = "uint64";
};
template <>
struct Traits<std::int32_t> {
  static hid_t mem() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
  static constexpr Kind kind = Kind::signed_int;
  static constexpr const char* name = "int32";
};
template <>
struct Traits<std::uint8_t> {
  static hid_t mem() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
  static constexpr Kind kind = Kind::unsigned_int;
  static constexpr const char* name = "uint8";
};

std::string type_name(hid_t t) {
  std::size_t size = H5Tget_size(t);
  switch (H5Tget_class(t)) {
    case H5T_FLOAT: return fmt::format("float{}", 8 * size);
    case H5T_INTEGER: return fmt::format("{}int{}", H5Tget_sign(t) == H5T_SGN_NONE ? "u" : "", 8 * size);
    case H5T_STRING: return "string";
    case H5T_COMPOUND: return "compound";
    default: return "unsupported type";
  }
}

// A stored type can be read as T when it is of the same kind and no wider, so
// reading never rounds or wraps.
template <class T>
void check_readable(hid_t stored, hid_t loc, std::string_view what) {
  H5T_class_t cls = H5Tget_class(stored);
  std::size_t size = H5Tget_size(stored);
  bool ok = size <= sizeof(T);
  if constexpr (Traits<T>::kind == Kind::floating) {
    ok = ok && cls == H5T_FLOAT;
  } else {
    bool want_signed = Traits<T>::kind == Kind::signed_int;
    ok = ok && cls == H5T_INTEGER && (H5Tget_sign(stored) != H5T_SGN_NONE) == want_signed;
  }
  if (!ok)
    throw InputError(
        fmt::format("{}: {} is {}, cannot be read as {}", where(loc), what, type_name(stored), Traits<T>::name));
}

Handle string_type(hid_t loc, std::size_t fixed_bytes) {
  Handle t = type_handle(H5Tcopy(H5T_C_S1), loc);
  if (fixed_bytes == 0) {
    check(H5Tset_size(t.get(), H5T_VARIABLE), loc, "cannot make string type");
  } else {
    check(H5Tset_size(t.get(), fixed_bytes), loc, "cannot make string type");
    check(H5Tset_strpad(t.get(), H5T_STR_NULLPAD), loc, "cannot make string type");
  }
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), loc, "cannot make string type");
  return t;
}

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i <= path.size()) {
    std::size_t j = path.find('/', i);
    if (j == std::string_view::npos) j = path.size();
    if (j > i) parts.emplace_back(path.substr(i, j - i));
    i = j + 1;
  }
  return parts;
}

// "a", "a/b", "a/b/c" (keeping a leading '/').
std::vector<std::string> prefixes(std::string_view path) {
  std::vector<std::string> out;
  std::string acc = (!path.empty() && path.front() == '/') ? "/" : "";
  for (const std::string& part : split_path(path)) {
    if (!acc.empty() && acc.back() != '/') acc += '/';
    acc += part;
    out.push_back(acc);
  }
  return out;
}

// ---- attributes ------------------------------------------------------------

void write_attr(hid_t loc, std::string_view name, hid_t type, hid_t space, const void* data) {
  quiet();
  std::string n(name);
  std::string what = fmt::format("cannot write attribute '{}'", n);
  htri_t exists = H5Aexists(loc, n.c_str());
  if (exists < 0) fail(loc, what);
  if (exists > 0) check(H5Adelete(loc, n.c_str()), loc, what);
  Handle a(check(H5Acreate2(loc, n.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), loc, what), H5Aclose);
  check(H5Awrite(a.get(), type, data), loc, what);
}

struct OpenAttr {
  Handle attr, type, space;
  std::size_t count = 0;
};

OpenAttr open_attr(hid_t loc, std::string_view name) {
  quiet();
  std::string n(name);
  std::string what = fmt::format("cannot read attribute '{}'", n);
  OpenAttr a;
  a.attr = Handle(check(H5Aopen(loc, n.c_str(), H5P_DEFAULT), loc, what), H5Aclose);
  a.type = Handle(check(H5Aget_type(a.attr.get()), loc, what), H5Tclose);
  a.space = Handle(check(H5Aget_space(a.attr.get()), loc, what), H5Sclose);
  hssize_t n_points = H5Sget_simple_extent_npoints(a.space.get());
  if (n_points < 0) fail(loc, what);
  a.count = static_cast<std::size_t>(n_points);
  return a;
}

void require_scalar(const OpenAttr& a, hid_t loc, std::string_view name) {
  if (a.count != 1)
    throw InputError(fmt::format("{}: attribute '{}' holds {} values, expected one", where(loc), name, a.count));
}

std::vector<std::string> read_strings(const OpenAttr& a, hid_t loc, std::string_view name) {
  if (H5Tget_class(a.type.get()) != H5T_STRING)
    throw InputError(fmt::format("{}: attribute '{}' is {}, not a string", where(loc), name, type_name(a.type.get())));
  std::string what = fmt::format("cannot read attribute '{}'", name);
  std::vector<std::string> out;
  out.reserve(a.count);
  if (H5Tis_variable_str(a.type.get()) > 0) {
    Handle mem = string_type(loc, 0);
    std::vector<char*> ptrs(a.count, nullptr);
    check(H5Aread(a.attr.get(), mem.get(), ptrs.data()), loc, what);
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    H5Dvlen_reclaim(mem.get(), a.space.get(), H5P_DEFAULT, ptrs.data());
  } else {
    std::size_t size = H5Tget_size(a.type.get());
    std::vector<char> buf(size * a.count, '\0');
    check(H5Aread(a.attr.get(), a.type.get(), buf.data()), loc, what);
    for (std::size_t i = 0; i < a.count; ++i) {
      const char* p = buf.data() + i * size;
      out.emplace_back(p, strnlen(p, size));
    }
  }
  return out;
}

}  // namespace

// ---- Handle ----------------------------------------------------------------

Handle::Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    close_ = other.close_;
  }
  return *this;
}

void Handle::reset() noexcept {
  if (id_ >= 0 && close_) close_(id_);
  id_ = H5I_INVALID_HID;
}

void Handle::close(std::string_view context) {
  if (id_ < 0 || !close_) return;
  herr_t rc = close_(std::exchange(id_, H5I_INVALID_HID));
  if (rc < 0) {
    std::string reason = hdf5_reason();
    throw InputError(fmt::format("{}: cannot close: {}", context, reason));
  }
}

// ---- Object ----------------------------------------------------------------

std::string Object::path() const {
  std::string obj(1024, '\0');
  ssize_t n = H5Iget_name(id(), obj.data(), obj.size());
  obj.resize(n > 0 ? std::min<std::size_t>(static_cast<std::size_t>(n), obj.size() - 1) : 0);
  return obj;
}

void Object::set_attr(std::string_view name, double value) const {
  Handle s = space_handle(H5Screate(H5S_SCALAR), id());
  write_attr(id(), name, H5T_NATIVE_DOUBLE, s.get(), &value);
}

void Object::set_attr(std::string_view name, std::int64_t value) const {
  Handle s = space_handle(H5Screate(H5S_SCALAR), id());
  write_attr(id(), name, H5T_NATIVE_INT64, s.get(), &value);
}

void Object::set_attr(std::string_view name, std::string_view value, StrKind kind) const {
  Handle s = space_handle(H5Screate(H5S_SCALAR), id());
  std::string v(value);
  if (kind == StrKind::variable) {
    Handle t = string_type(id(), 0);
    const char* p = v.c_str();
    write_attr(id(), name, t.get(), s.get(), &p);
  } else {
    Handle t = string_type(id(), std::max<std::size_t>(1, v.size()));
    v.resize(std::max<std::size_t>(1, v.size()), '\0');
    write_attr(id(), name, t.get(), s.get(), v.data());
  }
}

void Object::set_attr(std::string_view name, std::span<const double> values) const {
  hsize_t n = values.size();
  Handle s = space_handle(H5Screate_simple(1, &n, nullptr), id());
  write_attr(id(), name, H5T_NATIVE_DOUBLE, s.get(), values.data());
}

void Object::set_attr(std::string_view name, std::span<const std::string> values, StrKind kind) const {
  hsize_t n = values.size();
  Handle s = space_handle(H5Screate_simple(1, &n, nullptr), id());
  if (kind == StrKind::variable) {
    Handle t = string_type(id(), 0);
    std::vector<const char*> ptrs;
    for (const std::string& v : values) ptrs.push_back(v.c_str());
    write_attr(id(), name, t.get(), s.get(), ptrs.data());
  } else {
    std::size_t width = 1;
    for (const std::string& v : values) width = std::max(width, v.size());
    Handle t = string_type(id(), width);
    std::vector<char> buf(width * values.size(), '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
      std::memcpy(buf.data() + i * width, values[i].data(), values[i].size());
    write_attr(id(), name, t.get(), s.get(), buf.data());
  }
}

bool Object::has_attr(std::string_view name) const {
  quiet();
  htri_t r = H5Aexists(id(), std::string(name).c_str());
  if (r < 0) fail(id(), fmt::format("cannot look up attribute '{}'", name));
  return r > 0;
}

template <>
double Object::attr<double>(std::string_view name) const {
  OpenAttr a = open_attr(id(), name);
  require_scalar(a, id(), name);
  check_readable<double>(a.type.get(), id(), fmt::format("attribute '{}'", name));
  double v = 0;
  check(H5Aread(a.attr.get(), H5T_NATIVE_DOUBLE, &v), id(), "cannot read attribute");
  return v;
}

template <>
std::int64_t Object::attr<std::int64_t>(std::string_view name) const {
  OpenAttr a = open_attr(id(), name);
  require_scalar(a, id(), name);
  hid_t t = a.type.get();
  // An unsigned integer narrower than 64 bits always fits.
  bool ok =
      H5Tget_class(t) == H5T_INTEGER && (H5Tget_sign(t) != H5T_SGN_NONE ? H5Tget_size(t) <= 8 : H5Tget_size(t) < 8);
  if (!ok)
    throw InputError(fmt::format("{}: attribute '{}' is {}, cannot be read as int64", where(id()), name, type_name(t)));
  std::int64_t v = 0;
  check(H5Aread(a.attr.get(), H5T_NATIVE_INT64, &v), id(), "cannot read attribute");
  return v;
}

template <>
std::string Object::attr<std::string>(std::string_view name) const {
  OpenAttr a = open_attr(id(), name);
  require_scalar(a, id(), name);
  return read_strings(a, id(), name).front();
}

template <>
std::vector<double> Object::attr<std::vector<double>>(std::string_view name) const {
  OpenAttr a = open_attr(id(), name);
  check_readable<double>(a.type.get(), id(), fmt::format("attribute '{}'", name));
  std::vector<double> v(a.count);
  if (!v.empty()) check(H5Aread(a.attr.get(), H5T_NATIVE_DOUBLE, v.data()), id(), "cannot read attribute");
  return v;
}

template <>
std::vector<std::string> Object::attr<std::vector<std::string>>(std::string_view name) const {
  OpenAttr a = open_attr(id(), name);
  return read_strings(a, id(), name);
}

// ---- Group -----------------------------------------------------------------

bool Group::exists(std::string_view path) const {
  quiet();
  for (const std::string& p : prefixes(path)) {
    htri_t r = H5Lexists(id(), p.c_str(), H5P_DEFAULT);
    if (r < 0) fail(id(), fmt::format("cannot look up '{}'", p));
    if (r == 0) return false;
  }
  return true;
}

Group Group::create_group(std::string_view path) const {
  quiet();
  std::vector<std::string> parts = prefixes(path);
  if (parts.empty()) throw std::invalid_argument("h5: create_group needs a non-empty path");
  if (exists(path)) throw InputError(fmt::format("{}: group '{}' already exists", where(id()), path));
  return require_group(path);
}

Group Group::require_group(std::string_view path) const {
  quiet();
  std::vector<std::string> parts = prefixes(path);
  if (parts.empty()) return open_group(".");
  // One level at a time, so that intermediate groups also get the
  // timestamp-free creation list (H5Pset_create_intermediate_group would not).
  Handle gcpl = group_cpl(id());
  for (const std::string& p : parts) {
    htri_t r = H5Lexists(id(), p.c_str(), H5P_DEFAULT);
    if (r < 0) fail(id(), fmt::format("cannot look up '{}'", p));
    if (r == 0) {
      Handle g(check(H5Gcreate2(id(), p.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), id(),
                     fmt::format("cannot create group '{}'", p)),
               H5Gclose);
    }
  }
  return open_group(path);
}

Group Group::open_group(std::string_view path) const {
  quiet();
  std::string p(path);
  if (p != "." && !exists(p)) throw InputError(fmt::format("{}: no group '{}'", where(id()), p));
  return Group(
      Handle(check(H5Gopen2(id(), p.c_str(), H5P_DEFAULT), id(), fmt::format("cannot open group '{}'", p)), H5Gclose));
}

Dataset Group::open_dataset(std::string_view path) const {
  quiet();
  std::string p(path);
  if (!exists(p)) throw InputError(fmt::format("{}: no dataset '{}'", where(id()), p));
  return Dataset(Handle(check(H5Dopen2(id(), p.c_str(), H5P_DEFAULT), id(), fmt::format("cannot open dataset '{}'", p)),
                        H5Dclose));
}

namespace {
// Names through a storage-order walk (H5Literate or H5Aiterate2, same signature but the
// info type), sorted by byte: HDF5's name order is strcmp's.
template <class Info>
std::vector<std::string> sorted_names(hid_t loc,
                                      herr_t (*iterate)(hid_t, H5_index_t, H5_iter_order_t, hsize_t*,
                                                        herr_t (*)(hid_t, const char*, const Info*, void*), void*),
                                      std::string_view what) {
  quiet();
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const Info*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  check(iterate(loc, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect, &names), loc, what);
  std::sort(names.begin(), names.end());
  return names;
}
}  // namespace

std::vector<std::string> link_names(hid_t group) {
  return sorted_names<H5L_info_t>(group, H5Literate, "cannot list group");
}

std::vector<std::string> attribute_names(hid_t object) {
  return sorted_names<H5A_info_t>(object, H5Aiterate2, "cannot list attributes");
}

std::vector<std::string> Group::children() const { return link_names(id()); }

std::string failure_reason() { return hdf5_reason(); }

// ---- Dataset ---------------------------------------------------------------

std::vector<std::size_t> Dataset::shape() const {
  quiet();
  Handle s(check(H5Dget_space(id()), id(), "cannot get dataspace"), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(s.get());
  if (rank < 0) fail(id(), "cannot get rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) check(H5Sget_simple_extent_dims(s.get(), dims.data(), nullptr), id(), "cannot get shape");
  return {dims.begin(), dims.end()};
}

Handle dataset_creation_properties(hid_t loc, const std::vector<hsize_t>& dims, std::size_t elem_bytes,
                                   Storage storage) {
  std::size_t row_bytes = elem_bytes;
  for (std::size_t i = 1; i < dims.size(); ++i) row_bytes *= static_cast<std::size_t>(dims[i]);
  const std::size_t rows = dims.empty() ? 1 : static_cast<std::size_t>(dims[0]);
  const std::size_t bytes = rows * row_bytes;
  if (bytes > 0 && (bytes > compact_max_bytes || storage.deflate || storage.chunk_rows > 0))
    return chunked_cpl(
        loc, dims, row_bytes, storage.deflate,
        std::min(rows, storage.chunk_rows ? storage.chunk_rows : static_cast<std::size_t>(auto_chunk_rows(row_bytes))));
  Handle p = plist(H5P_DATASET_CREATE, loc);
  check(H5Pset_obj_track_times(p.get(), false), loc, "cannot set dataset properties");
  if (bytes > 0) check(H5Pset_layout(p.get(), H5D_COMPACT), loc, "cannot set compact layout");
  return p;
}

// ---- File ------------------------------------------------------------------

File::File(std::filesystem::path path, Handle file) : path_(std::move(path)), file_(std::move(file)) {
  hid_t root = H5Gopen2(file_.get(), "/", H5P_DEFAULT);
  if (root < 0) fail_path(path_, "cannot open root group");
  root_ = Group(Handle(root, H5Gclose));
}

File File::create(const std::filesystem::path& path) {
  quiet();
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  if (fcpl < 0) fail_path(path, "cannot create file creation list");
  Handle fcpl_h(fcpl, H5Pclose);
  // The file creation list is also the root group's creation list.
  if (H5Pset_obj_track_times(fcpl, false) < 0) fail_path(path, "cannot set file properties");
  Handle fapl = file_apl(path);
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl.get());
  if (f < 0) fail_path(path, "cannot create HDF5 file");
  return File(path, Handle(f, H5Fclose));
}

namespace {
hid_t open_existing(const std::filesystem::path& path, unsigned flags) {
  quiet();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": is a directory, not an HDF5 file");
  htri_t is_h5 = H5Fis_hdf5(path.c_str());
  if (is_h5 < 0) fail_path(path, "cannot read file");
  if (is_h5 == 0) throw InputError(path.string() + ": not an HDF5 file (no HDF5 signature)");
  Handle fapl = file_apl(path);
  hid_t f = H5Fopen(path.c_str(), flags, fapl.get());
  if (f < 0) fail_path(path, "cannot open HDF5 file (damaged or truncated?)");
  // After the open, which names a truncated file as such; before any read:
  // libhdf5 1.10.8 crashes or hangs on a damaged global heap.
  try {
    check_global_heaps(path);
  } catch (...) {
    H5Fclose(f);
    throw;
  }
  return f;
}
}  // namespace

File File::open_read(const std::filesystem::path& path) {
  return File(path, Handle(open_existing(path, H5F_ACC_RDONLY), H5Fclose));
}

File File::open_rw(const std::filesystem::path& path) {
  return File(path, Handle(open_existing(path, H5F_ACC_RDWR), H5Fclose));
}

void File::flush() const {
  quiet();
  if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0) fail_path(path_, "cannot flush");
}

void File::close() {
  if (!file_) return;
  flush();
  root_ = Group();
  file_.close(path_.string());
}

// ---- plain arrays ----------------------------------------------------------

namespace {

template <class T>
Dataset write_array(const Group& g, std::string_view name, std::span<const T> values, const std::vector<hsize_t>& dims,
                    std::string_view unit, std::string_view description, Storage storage) {
  quiet();
  if (unit.empty())
    throw std::invalid_argument(fmt::format("h5: dataset '{}' needs a unit (\"1\" if dimensionless)", name));
  std::size_t n = std::accumulate(dims.begin(), dims.end(), std::size_t{1},
                                  [](std::size_t a, hsize_t b) { return a * static_cast<std::size_t>(b); });
  if (n != values.size())
    throw std::invalid_argument(fmt::format("h5: dataset '{}': {} values for shape of {}", name, values.size(), n));
  hid_t loc = g.id();
  Handle space = space_handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), loc);
  // Chunks cannot be empty, so an empty array stays contiguous.
  Handle dcpl = dataset_creation_properties(loc, dims, sizeof(T), storage);
  std::string nm(name);
  Dataset ds(
      Handle(check(H5Dcreate2(loc, nm.c_str(), Traits<T>::file(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                   loc, fmt::format("cannot create dataset '{}'", nm)),
             H5Dclose));
  if (n > 0)
    check(H5Dwrite(ds.id(), Traits<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), loc,
          fmt::format("cannot write dataset '{}'", nm));
  ds.set_attr("unit", unit);
  ds.set_attr("description", description);
  return ds;
}

template <class T>
std::vector<T> read_array(const Group& g, std::string_view path, std::size_t want_rank,
                          std::vector<std::size_t>& shape) {
  Dataset ds = g.open_dataset(path);
  std::string what = fmt::format("dataset '{}'", path);
  Handle type(check(H5Dget_type(ds.id()), ds.id(), "cannot get type"), H5Tclose);
  check_readable<T>(type.get(), ds.id(), what);
  shape = ds.shape();
  if (shape.size() != want_rank)
    throw InputError(
        fmt::format("{}: {} has {} dimensions, expected {}", where(ds.id()), what, shape.size(), want_rank));
  std::size_t n = std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
  std::vector<T> out(n);
  if (n > 0)
    check(H5Dread(ds.id(), Traits<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), ds.id(),
          fmt::format("cannot read {}", what));
  return out;
}

}  // namespace

#define SWERVE_H5_ARRAYS(T)                                                                                      \
  Dataset write_column(const Group& g, std::string_view name, std::span<const T> values, std::string_view unit,  \
                       std::string_view description, Storage storage) {                                          \
    return write_array<T>(g, name, values, {static_cast<hsize_t>(values.size())}, unit, description, storage);   \
  }                                                                                                              \
  Dataset write_matrix(const Group& g, std::string_view name, std::span<const T> values, std::size_t rows,       \
                       std::size_t cols, std::string_view unit, std::string_view description, Storage storage) { \
    return write_array<T>(g, name, values, {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)}, unit,       \
                          description, storage);                                                                 \
  }                                                                                                              \
  template <>                                                                                                    \
  std::vector<T> read_column<T>(const Group& g, std::string_view path) {                                         \
    std::vector<std::size_t> shape;                                                                              \
    return read_array<T>(g, path, 1, shape);                                                                     \
  }                                                                                                              \
  template <>                                                                                                    \
  Matrix<T> read_matrix<T>(const Group& g, std::string_view path) {                                              \
    std::vector<std::size_t> shape;                                                                              \
    std::vector<T> v = read_array<T>(g, path, 2, shape);                                                         \
    return Matrix<T>{shape[0], shape[1], std::move(v)};                                                          \
  }

SWERVE_H5_ARRAYS(double)
SWERVE_H5_ARRAYS(std::int64_t)
SWERVE_H5_ARRAYS(std::uint64_t)
SWERVE_H5_ARRAYS(std::int32_t)
SWERVE_H5_ARRAYS(std::uint8_t)
#undef SWERVE_H5_ARRAYS

// ---- tables ----------------------------------------------------------------

namespace {

std::size_t field_bytes(const Field& f) {
  switch (f.type) {
    case Dtype::f64: return 8;
    case Dtype::i64: return 8;
    case Dtype::u64: return 8;
    case Dtype::i32: return 4;
    case Dtype::u8: return 1;
    case Dtype::str: return f.str_bytes;
  }
  return 0;
}

void validate_fields(const std::vector<Field>& fields, std::string_view table) {
  if (fields.empty()) throw std::invalid_argument(fmt::format("h5: table '{}' has no fields", table));
  std::set<std::string> seen;
  for (const Field& f : fields) {
    if (f.name.empty()) throw std::invalid_argument(fmt::format("h5: table '{}' has a field without a name", table));
    if (!seen.insert(f.name).second)
      throw std::invalid_argument(fmt::format("h5: table '{}' has field '{}' twice", table, f.name));
    if (f.type == Dtype::str && f.str_bytes == 0)
      throw std::invalid_argument(fmt::format("h5: table '{}' string field '{}' needs str_bytes > 0", table, f.name));
    if (f.type != Dtype::str && f.unit.empty())
      throw std::invalid_argument(
          fmt::format("h5: table '{}' field '{}' needs a unit (\"1\" if dimensionless)", table, f.name));
  }
}

// Packed compound type: file (little-endian) or memory (native) layout. On
// x86-64 the two coincide; HDF5 matches members by name when they do not.
Handle compound_type(const std::vector<Field>& fields, bool file, hid_t loc, std::vector<std::size_t>& offsets) {
  std::size_t total = 0;
  offsets.clear();
  for (const Field& f : fields) {
    offsets.push_back(total);
    total += field_bytes(f);
  }
  Handle t = type_handle(H5Tcreate(H5T_COMPOUND, total), loc);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    Handle str;
    hid_t member = -1;
    switch (f.type) {
      case Dtype::f64: member = file ? H5T_IEEE_F64LE : H5T_NATIVE_DOUBLE; break;
      case Dtype::i64: member = file ? H5T_STD_I64LE : H5T_NATIVE_INT64; break;
      case Dtype::u64: member = file ? H5T_STD_U64LE : H5T_NATIVE_UINT64; break;
      case Dtype::i32: member = file ? H5T_STD_I32LE : H5T_NATIVE_INT32; break;
      case Dtype::u8: member = file ? H5T_STD_U8LE : H5T_NATIVE_UINT8; break;
      case Dtype::str:
        str = string_type(loc, f.str_bytes);
        member = str.get();
        break;
    }
    check(H5Tinsert(t.get(), f.name.c_str(), offsets[i], member), loc,
          fmt::format("cannot add field '{}' to table type", f.name));
  }
  return t;
}

std::vector<Field> fields_from_type(hid_t type, const Dataset& ds, std::string_view path) {
  if (H5Tget_class(type) != H5T_COMPOUND)
    throw InputError(fmt::format("{}: '{}' is {}, not a table", where(ds.id()), path, type_name(type)));
  int n = H5Tget_nmembers(type);
  if (n < 0) fail(ds.id(), "cannot read table type");
  std::vector<std::string> units;
  if (ds.has_attr("units")) units = ds.attr<std::vector<std::string>>("units");
  std::vector<Field> fields;
  for (int i = 0; i < n; ++i) {
    Field f;
    char* name = H5Tget_member_name(type, static_cast<unsigned>(i));
    if (!name) fail(ds.id(), "cannot read table field name");
    f.name = name;
    H5free_memory(name);
    Handle m(check(H5Tget_member_type(type, static_cast<unsigned>(i)), ds.id(), "cannot read field type"), H5Tclose);
    H5T_class_t cls = H5Tget_class(m.get());
    std::size_t size = H5Tget_size(m.get());
    bool is_signed = cls == H5T_INTEGER && H5Tget_sign(m.get()) != H5T_SGN_NONE;
    if (cls == H5T_FLOAT && size == 8)
      f.type = Dtype::f64;
    else if (cls == H5T_INTEGER && size == 8)
      f.type = is_signed ? Dtype::i64 : Dtype::u64;
    else if (cls == H5T_INTEGER && size == 4 && is_signed)
      f.type = Dtype::i32;
    else if (cls == H5T_INTEGER && size == 1 && !is_signed)
      f.type = Dtype::u8;
    else if (cls == H5T_STRING && H5Tis_variable_str(m.get()) == 0) {
      f.type = Dtype::str;
      f.str_bytes = size;
    } else {
      throw InputError(
          fmt::format("{}: table field '{}' has unsupported type {}", where(ds.id()), f.name, type_name(m.get())));
    }
    std::string unit_attr = f.name + "_unit";
    if (ds.has_attr(unit_attr))
      f.unit = ds.attr<std::string>(unit_attr);
    else if (static_cast<std::size_t>(i) < units.size())
      f.unit = units[static_cast<std::size_t>(i)];
    fields.push_back(std::move(f));
  }
  return fields;
}

std::size_t view_size(const ColumnView& v) {
  return std::visit([](const auto& s) { return s.size(); }, v);
}

}  // namespace

ColumnView view(const Column& column) {
  return std::visit([](const auto& v) -> ColumnView { return std::span(v.data(), v.size()); }, column);
}

std::size_t Table::rows() const {
  if (columns.empty()) return 0;
  return std::visit([](const auto& v) { return v.size(); }, columns.front());
}

const Column& Table::column(std::string_view name) const {
  for (std::size_t i = 0; i < fields.size() && i < columns.size(); ++i)
    if (fields[i].name == name) return columns[i];
  throw std::out_of_range(fmt::format("h5: table has no column '{}'", name));
}

TableWriter::TableWriter(Dataset ds, std::vector<Field> fields, std::size_t rows)
    : ds_(std::move(ds)), fields_(std::move(fields)), rows_(rows) {}

TableWriter::TableWriter(const Group& g, std::string_view name, std::vector<Field> fields, std::string_view description,
                         std::size_t chunk_rows)
    : fields_(std::move(fields)) {
  quiet();
  validate_fields(fields_, name);
  hid_t loc = g.id();
  std::vector<std::size_t> offsets;
  Handle ftype = compound_type(fields_, true, loc, offsets);
  hsize_t dims = 0, maxdims = H5S_UNLIMITED;
  Handle space = space_handle(H5Screate_simple(1, &dims, &maxdims), loc);
  Handle dcpl = chunked_cpl(loc, {0}, H5Tget_size(ftype.get()), true, chunk_rows);
  std::string nm(name);
  ds_ =
      Dataset(Handle(check(H5Dcreate2(loc, nm.c_str(), ftype.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                           loc, fmt::format("cannot create table '{}'", nm)),
                     H5Dclose));
  ds_.set_attr("description", description);
  std::vector<std::string> units;
  for (const Field& f : fields_) {
    units.push_back(f.unit);
    ds_.set_attr(f.name + "_unit", f.unit);
  }
  ds_.set_attr("units", std::span<const std::string>(units));
}

TableWriter TableWriter::open(const Group& g, std::string_view name) {
  Dataset ds = g.open_dataset(name);
  Handle type(check(H5Dget_type(ds.id()), ds.id(), "cannot get type"), H5Tclose);
  std::vector<Field> fields = fields_from_type(type.get(), ds, name);
  Handle space(check(H5Dget_space(ds.id()), ds.id(), "cannot get dataspace"), H5Sclose);
  hsize_t dims = 0, maxdims = 0;
  if (H5Sget_simple_extent_ndims(space.get()) != 1)
    throw InputError(fmt::format("{}: table '{}' is not one-dimensional", where(ds.id()), name));
  check(H5Sget_simple_extent_dims(space.get(), &dims, &maxdims), ds.id(), "cannot get shape");
  if (maxdims != H5S_UNLIMITED)
    throw InputError(fmt::format("{}: table '{}' has a fixed length and cannot be appended to", where(ds.id()), name));
  return TableWriter(std::move(ds), std::move(fields), static_cast<std::size_t>(dims));
}

void TableWriter::append(const std::vector<ColumnView>& columns) {
  quiet();
  hid_t loc = ds_.id();
  if (columns.size() != fields_.size())
    throw std::invalid_argument(
        fmt::format("h5: table {}: {} columns given for {} fields", ds_.path(), columns.size(), fields_.size()));
  std::size_t n = columns.empty() ? 0 : view_size(columns.front());
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].index() != static_cast<std::size_t>(fields_[i].type))
      throw std::invalid_argument(
          fmt::format("h5: table {}: column '{}' has the wrong element type", ds_.path(), fields_[i].name));
    if (view_size(columns[i]) != n)
      throw std::invalid_argument(fmt::format("h5: table {}: column '{}' has {} rows, column '{}' has {}", ds_.path(),
                                              fields_[i].name, view_size(columns[i]), fields_[0].name, n));
  }
  if (n == 0) return;
  std::vector<std::size_t> offsets;
  Handle mtype = compound_type(fields_, false, loc, offsets);
  std::size_t row_bytes = H5Tget_size(mtype.get());
  std::vector<unsigned char> buf(row_bytes * n, 0);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::visit(
        [&](const auto& col) {
          using E = typename std::decay_t<decltype(col)>::element_type;
          for (std::size_t r = 0; r < n; ++r) {
            unsigned char* dst = buf.data() + r * row_bytes + offsets[c];
            if constexpr (std::is_same_v<E, const std::string>) {
              if (col[r].size() > fields_[c].str_bytes)
                throw InputError(fmt::format("{}: table field '{}' row {}: '{}' is longer than {} bytes", where(loc),
                                             fields_[c].name, rows_ + r, col[r], fields_[c].str_bytes));
              std::memcpy(dst, col[r].data(), col[r].size());
            } else {
              std::memcpy(dst, &col[r], sizeof(E));
            }
          }
        },
        columns[c]);
  }
  hsize_t new_rows = rows_ + n;
  check(H5Dset_extent(loc, &new_rows), loc, "cannot extend table");
  Handle fspace(check(H5Dget_space(loc), loc, "cannot get dataspace"), H5Sclose);
  hsize_t start = rows_, count = n;
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr), loc, "cannot select rows");
  Handle mspace = space_handle(H5Screate_simple(1, &count, nullptr), loc);
  check(H5Dwrite(loc, mtype.get(), mspace.get(), fspace.get(), H5P_DEFAULT, buf.data()), loc, "cannot append rows");
  rows_ += n;
}

void write_table(const Group& g, std::string_view name, const Table& table, std::string_view description) {
  TableWriter w(g, name, table.fields, description);
  std::vector<ColumnView> views;
  for (const Column& c : table.columns) views.push_back(view(c));
  w.append(views);
}

Table read_table(const Group& g, std::string_view path) {
  Dataset ds = g.open_dataset(path);
  hid_t loc = ds.id();
  Handle ftype(check(H5Dget_type(loc), loc, "cannot get type"), H5Tclose);
  Table t;
  t.fields = fields_from_type(ftype.get(), ds, path);
  std::vector<std::size_t> shape = ds.shape();
  if (shape.size() != 1) throw InputError(fmt::format("{}: table '{}' is not one-dimensional", where(loc), path));
  std::size_t n = shape[0];
  std::vector<std::size_t> offsets;
  Handle mtype = compound_type(t.fields, false, loc, offsets);
  std::size_t row_bytes = H5Tget_size(mtype.get());
  std::vector<unsigned char> buf(row_bytes * n, 0);
  if (n > 0)
    check(H5Dread(loc, mtype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), loc,
          fmt::format("cannot read table '{}'", path));
  for (std::size_t c = 0; c < t.fields.size(); ++c) {
    const Field& f = t.fields[c];
    auto unpack = [&]<class E>(std::vector<E> col) -> Column {
      col.resize(n);
      for (std::size_t r = 0; r < n; ++r) std::memcpy(&col[r], buf.data() + r * row_bytes + offsets[c], sizeof(E));
      return col;
    };
    switch (f.type) {
      case Dtype::f64: t.columns.push_back(unpack(std::vector<double>{})); break;
      case Dtype::i64: t.columns.push_back(unpack(std::vector<std::int64_t>{})); break;
      case Dtype::u64: t.columns.push_back(unpack(std::vector<std::uint64_t>{})); break;
      case Dtype::i32: t.columns.push_back(unpack(std::vector<std::int32_t>{})); break;
      case Dtype::u8: t.columns.push_back(unpack(std::vector<std::uint8_t>{})); break;
      case Dtype::str: {
        std::vector<std::string> col;
        col.reserve(n);
        for (std::size_t r = 0; r < n; ++r) {
          const char* p = reinterpret_cast<const char*>(buf.data() + r * row_bytes + offsets[c]);
          col.emplace_back(p, strnlen(p, f.str_bytes));
        }
        t.columns.push_back(std::move(col));
        break;
      }
    }
  }
  return t;
}

}  // namespace swerve::h5
