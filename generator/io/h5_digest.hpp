#pragma once
// A 128-bit fingerprint (32 hex digits) of everything under an HDF5 object, as
// read back: every group, dataset and attribute in the walk's order
// (h5_walk.hpp), with its path, type, shape and values. The same content gives
// the same digest whatever the file's layout, so a case group keeps its digest
// when it is copied into another file.
#include <hdf5.h>

#include <set>
#include <string>
#include <string_view>

namespace swerve::h5 {

// `path` names `object` in the paths hashed ("/" for a file's root, "." for a
// group hashed on its own); `skip` lists object paths and attribute paths
// ("path@name", "/@name" at the root) left out. Throws InputError, prefixed by
// `context`, when anything cannot be read.
std::string object_digest(hid_t object, const std::string& path, const std::set<std::string>& skip = {},
                          std::string_view context = {});

}  // namespace swerve::h5
