#include "generator/io/h5_walk.hpp"

#include <string>
#include <vector>

#include "generator/io/h5.hpp"
#include "generator/util/error.hpp"

namespace swerve::h5 {

namespace {

// Reads n values with `read(mem_type, buffer)` and hands them to `use`; false
// (with the reason) when the read fails.
template <class Read, class Use>
bool read_values(hid_t object, hid_t type, hid_t space, Read read, Use use, std::string& reason) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) {
    reason = failure_reason();
    return false;
  }
  Values v{object, type, space, {}, {}, false};
  if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0) {
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type));
    if (n > 0 && read(mem.get(), ptrs.data()) < 0) {
      reason = failure_reason();
      return false;
    }
    std::vector<std::string_view> strings;
    for (char* p : ptrs) strings.emplace_back(p ? std::string_view(p) : std::string_view());
    v.strings = strings;
    v.is_strings = true;
    try {
      use(v);
    } catch (...) {
      if (n > 0) H5Dvlen_reclaim(mem.get(), space, H5P_DEFAULT, ptrs.data());
      throw;
    }
    if (n > 0) H5Dvlen_reclaim(mem.get(), space, H5P_DEFAULT, ptrs.data());
    return true;
  }
  std::vector<unsigned char> buf(static_cast<std::size_t>(n) * H5Tget_size(type), 0);
  if (n > 0 && read(type, buf.data()) < 0) {
    reason = failure_reason();
    return false;
  }
  v.bytes = buf;
  use(v);
  return true;
}

// Reads the values of an open attribute or dataset and hands them to `use`,
// or reports `path` unreadable.
template <class Read, class Use>
void visit_values(hid_t object, hid_t type, hid_t space, const std::string& path, Read read, Use use,
                  Visitor& visitor) {
  if (type < 0 || space < 0) {
    visitor.unreadable(path, failure_reason());
    return;
  }
  std::string reason;
  if (!read_values(object, type, space, read, use, reason)) visitor.unreadable(path, reason);
}

std::string child_path(const std::string& parent, const std::string& name) {
  return (parent == "/" ? "/" : parent + "/") + name;
}

void walk_attributes(hid_t obj, const std::string& path, Visitor& visitor) {
  std::vector<std::string> names;
  try {
    names = attribute_names(obj);
  } catch (const InputError& e) {
    visitor.unreadable(path, e.what());
    return;
  }
  for (const std::string& name : names) {
    const std::string at = (path == "/" ? "/@" : path + "@") + name;
    if (visitor.skip(at)) continue;
    Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
    if (a.get() < 0) {
      visitor.unreadable(at, failure_reason());
      continue;
    }
    Handle type(H5Aget_type(a.get()), H5Tclose);
    Handle space(H5Aget_space(a.get()), H5Sclose);
    visit_values(
        a.get(), type.get(), space.get(), at, [&](hid_t mem, void* buf) { return H5Aread(a.get(), mem, buf); },
        [&](const Values& v) { visitor.attribute(path, name, v); }, visitor);
  }
}

void walk_object(hid_t parent, const std::string& name, const std::string& path, Visitor& visitor) {
  if (visitor.skip(path)) return;
  Handle obj(H5Oopen(parent, name.c_str(), H5P_DEFAULT), H5Oclose);
  H5O_info_t info;
  if (obj.get() < 0 || H5Oget_info2(obj.get(), &info, H5O_INFO_BASIC) < 0) {
    visitor.unreadable(path, failure_reason());
    return;
  }
  visitor.object(path);
  walk_attributes(obj.get(), path, visitor);
  if (info.type == H5O_TYPE_DATASET) {
    visitor.kind(path, ObjectKind::dataset);
    Handle type(H5Dget_type(obj.get()), H5Tclose);
    Handle space(H5Dget_space(obj.get()), H5Sclose);
    visit_values(
        obj.get(), type.get(), space.get(), path,
        [&](hid_t mem, void* buf) { return H5Dread(obj.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
        [&](const Values& v) { visitor.dataset(path, v); }, visitor);
  } else if (info.type == H5O_TYPE_GROUP) {
    visitor.kind(path, ObjectKind::group);
    std::vector<std::string> children;
    try {
      children = link_names(obj.get());
    } catch (const InputError& e) {
      visitor.unreadable(path, e.what());
      return;
    }
    for (const std::string& child : children) walk_object(obj.get(), child, child_path(path, child), visitor);
  } else {
    visitor.kind(path, ObjectKind::other);
  }
}

}  // namespace

void walk(hid_t object, const std::string& path, Visitor& visitor) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  walk_object(object, ".", path, visitor);
}

void walk(const File& file, Visitor& visitor) { walk(file.root().id(), "/", visitor); }

}  // namespace swerve::h5
