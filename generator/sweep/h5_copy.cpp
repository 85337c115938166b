#include "generator/sweep/h5_copy.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <vector>

#include "generator/util/error.hpp"

namespace swerve {

namespace {

struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Id(const Id&) = delete;
  ~Id() {
    if (id >= 0) close(id);
  }
};

[[noreturn]] void fail(const std::string& path, std::string_view what) {
  throw InputError(fmt::format("cannot copy '{}': {}", path, what));
}

hid_t must(hid_t id, const std::string& path, std::string_view what) {
  if (id < 0) fail(path, what);
  return id;
}

void must(herr_t rc, const std::string& path, std::string_view what) {
  if (rc < 0) fail(path, what);
}

bool is_vlen_string(hid_t type) { return H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0; }

// Reads all values of an attribute or dataset and writes them to its copy.
template <class Read, class Write>
void move_values(hid_t type, hid_t space, Read read, Write write, const std::string& path) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) fail(path, "cannot size the values");
  if (n == 0) return;
  if (is_vlen_string(type)) {
    Id mem(must(H5Tcopy(H5T_C_S1), path, "string type"), H5Tclose);
    H5Tset_size(mem.id, H5T_VARIABLE);
    H5Tset_cset(mem.id, H5Tget_cset(type));
    std::vector<char*> values(static_cast<std::size_t>(n), nullptr);
    must(read(mem.id, values.data()), path, "cannot read the strings");
    const herr_t w = write(mem.id, values.data());
    H5Dvlen_reclaim(mem.id, space, H5P_DEFAULT, values.data());
    must(w, path, "cannot write the strings");
    return;
  }
  std::vector<unsigned char> buf(static_cast<std::size_t>(n) * H5Tget_size(type));
  must(read(type, buf.data()), path, "cannot read the values");
  must(write(type, buf.data()), path, "cannot write the values");
}

void copy_attributes(hid_t src, hid_t dst, const std::string& path) {
  for (const std::string& name : h5::attribute_names(src)) {
    Id a(must(H5Aopen(src, name.c_str(), H5P_DEFAULT), path, "cannot open an attribute"), H5Aclose);
    const std::string apath = path + "@" + name;
    Id type(must(H5Aget_type(a.id), apath, "type"), H5Tclose);
    Id space(must(H5Aget_space(a.id), apath, "shape"), H5Sclose);
    Id b(must(H5Acreate2(dst, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), apath,
              "cannot create the attribute"),
         H5Aclose);
    move_values(
        type.id, space.id, [&](hid_t mem, void* buf) { return H5Aread(a.id, mem, buf); },
        [&](hid_t mem, const void* buf) { return H5Awrite(b.id, mem, buf); }, apath);
  }
}

void copy_dataset(hid_t src_parent, const std::string& name, hid_t dst_parent, const std::string& path) {
  Id src(must(H5Dopen2(src_parent, name.c_str(), H5P_DEFAULT), path, "cannot open"), H5Dclose);
  Id type(must(H5Dget_type(src.id), path, "type"), H5Tclose);
  Id space(must(H5Dget_space(src.id), path, "shape"), H5Sclose);
  Id dcpl(must(H5Dget_create_plist(src.id), path, "creation properties"), H5Pclose);
  Id dst(must(H5Dcreate2(dst_parent, name.c_str(), type.id, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), path,
              "cannot create"),
         H5Dclose);
  move_values(
      type.id, space.id, [&](hid_t mem, void* buf) { return H5Dread(src.id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
      [&](hid_t mem, const void* buf) { return H5Dwrite(dst.id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); }, path);
  copy_attributes(src.id, dst.id, path);
}

void copy_into(const h5::Group& src_parent, const std::string& name, const h5::Group& dst_parent) {
  const std::string path = src_parent.path() + (src_parent.path() == "/" ? "" : "/") + name;
  H5O_info_t info;
  must(H5Oget_info_by_name2(src_parent.id(), name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT), path, "no such object");
  if (info.type == H5O_TYPE_DATASET) return copy_dataset(src_parent.id(), name, dst_parent.id(), path);
  if (info.type != H5O_TYPE_GROUP) fail(path, "neither a group nor a dataset");
  const h5::Group src = src_parent.open_group(name);
  const h5::Group dst = dst_parent.create_group(name);  // the h5 layer's timestamp-free groups
  copy_attributes(src.id(), dst.id(), path);
  for (const std::string& child : src.children()) copy_into(src, child, dst);
}

}  // namespace

void copy_object(const h5::Group& src_parent, const std::string& name, const h5::Group& dst_parent) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  copy_into(src_parent, name, dst_parent);
}

}  // namespace swerve
