#include "generator/sweep/digest.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <cstring>
#include <set>
#include <string_view>
#include <vector>

#include "generator/io/dataset.hpp"
#include "generator/io/h5.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"

namespace swerve {

namespace {

class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; i += 8) {
      std::uint64_t w = 0;
      std::memcpy(&w, p + i, std::min<std::size_t>(8, n - i));
      word(w);
    }
    word(n);  // length-delimited: "ab"+"c" differs from "a"+"bc"
  }
  void text(std::string_view s) { bytes(s.data(), s.size()); }
  std::string hex() const { return fmt::format("{:016x}{:016x}", mix64(a_ ^ count_), mix64(b_ + count_)); }

 private:
  void word(std::uint64_t w) {
    ++count_;
    a_ = mix64(a_ ^ (w + count_ * kGoldenGamma));
    b_ = mix64(b_ + std::rotl(w, 29) + 0x632BE59BD9B4E019ULL) ^ a_;
  }
  std::uint64_t a_ = 0x243F6A8885A308D3ULL, b_ = 0x13198A2E03707344ULL, count_ = 0;
};

struct Ids {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Ids() {
    if (id >= 0) close(id);
  }
};

[[noreturn]] void fail(const std::filesystem::path& file, std::string_view what) {
  throw InputError(fmt::format("{}: cannot read {} for the content digest", file.string(), what));
}

void hash_type(Hasher& h, hid_t type) {
  std::size_t n = 0;
  H5Tencode(type, nullptr, &n);
  std::vector<unsigned char> buf(n);
  if (n > 0 && H5Tencode(type, buf.data(), &n) >= 0) h.bytes(buf.data(), n);
}

void hash_shape(Hasher& h, hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  h.bytes(dims.data(), dims.size() * sizeof(hsize_t));
}

// Variable-length strings are read as strings; everything else as the stored
// bytes (the file type itself as the memory type: no conversion).
template <class Read, class Reclaim>
void hash_values(Hasher& h, hid_t type, hid_t space, Read read, Reclaim reclaim, const std::filesystem::path& file,
                 std::string_view what) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) fail(file, what);
  if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0) {
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    Ids mem{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(mem.id, H5T_VARIABLE);
    H5Tset_cset(mem.id, H5Tget_cset(type));
    if (n > 0 && read(mem.id, ptrs.data()) < 0) fail(file, what);
    for (char* p : ptrs) h.text(p ? std::string_view(p) : std::string_view());
    if (n > 0) reclaim(mem.id, ptrs.data());
    return;
  }
  std::vector<unsigned char> buf(static_cast<std::size_t>(n) * H5Tget_size(type), 0);
  if (n > 0 && read(type, buf.data()) < 0) fail(file, what);
  h.bytes(buf.data(), buf.size());
}

void hash_attributes(Hasher& h, hid_t obj, const std::string& path, const std::set<std::string>& skip,
                     const std::filesystem::path& file) {
  for (const std::string& name : h5::attribute_names(obj)) {
    if (skip.contains((path == "/" ? "/@" : path + "/@") + name)) continue;
    Ids a{H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose};
    if (a.id < 0) fail(file, path + "@" + name);
    Ids type{H5Aget_type(a.id), H5Tclose};
    Ids space{H5Aget_space(a.id), H5Sclose};
    h.text("@" + name);
    hash_type(h, type.id);
    hash_shape(h, space.id);
    hash_values(
        h, type.id, space.id, [&](hid_t mem, void* buf) { return H5Aread(a.id, mem, buf); },
        [&](hid_t mem, void* buf) { H5Dvlen_reclaim(mem, space.id, H5P_DEFAULT, buf); }, file, path + "@" + name);
  }
}

void hash_object(Hasher& h, hid_t parent, const std::string& name, const std::string& path,
                 const std::set<std::string>& skip, const std::filesystem::path& file) {
  if (skip.contains(path)) return;
  Ids obj{H5Oopen(parent, name.c_str(), H5P_DEFAULT), H5Oclose};
  if (obj.id < 0) fail(file, path);
  H5O_info_t info;
  if (H5Oget_info2(obj.id, &info, H5O_INFO_BASIC) < 0) fail(file, path);
  h.text(path);
  hash_attributes(h, obj.id, path, skip, file);
  if (info.type == H5O_TYPE_DATASET) {
    Ids type{H5Dget_type(obj.id), H5Tclose};
    Ids space{H5Dget_space(obj.id), H5Sclose};
    h.text("dataset");
    hash_type(h, type.id);
    hash_shape(h, space.id);
    hash_values(
        h, type.id, space.id, [&](hid_t mem, void* buf) { return H5Dread(obj.id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
        [&](hid_t mem, void* buf) { H5Dvlen_reclaim(mem, space.id, H5P_DEFAULT, buf); }, file, path);
  } else if (info.type == H5O_TYPE_GROUP) {
    h.text("group");
    for (const std::string& child : h5::link_names(obj.id))
      hash_object(h, obj.id, child, (path == "/" ? "/" : path + "/") + child, skip, file);
  } else {
    h.text("other");
  }
}

}  // namespace

std::string text_digest(std::string_view text) {
  Hasher h;
  h.text(text);
  return h.hex();
}

std::string content_digest(const std::filesystem::path& file) {
  const h5::File f = h5::File::open_read(file);  // clear errors for missing or damaged files
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::vector<std::string> excluded = non_reproducible_paths();
  const std::set<std::string> skip(excluded.begin(), excluded.end());
  Hasher h;
  hash_object(h, f.root().id(), ".", "/", skip, file);
  return h.hex();
}

}  // namespace swerve
