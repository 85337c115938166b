#pragma once
// Every object of an HDF5 file read back, in a fixed order: what a content
// digest hashes and what a verification reads.
//
// The walk visits the root, then each group's children in name order; for each
// object it reports its path, then each attribute in name order, then (for a
// dataset) its values, or (for a group) its children. Values are read as stored
// (the file type as the memory type: no conversion), variable-length strings as
// strings. Reading a chunk checks its Fletcher-32 checksum and reading an object
// header checks its own, so a damaged byte there fails its read.
//
// Every failure to open, list or read goes to Visitor::unreadable with the
// object's path (an attribute's is "path@name") and HDF5's reason, and the walk
// goes on with the next object: a visitor that throws from it stops the walk.
#include <hdf5.h>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace swerve::h5 {

class File;

// The values of one attribute or dataset: `strings` for a variable-length
// string type, `bytes` (as stored) for every other type.
struct Values {
  hid_t object = -1;  // the open dataset or attribute
  hid_t type = -1;
  hid_t space = -1;
  std::span<const unsigned char> bytes;
  std::span<const std::string_view> strings;
  bool is_strings = false;
};

enum class ObjectKind { group, dataset, other };

class Visitor {
 public:
  virtual ~Visitor() = default;
  // An object or attribute path ("/cases/000001", "/@created_utc") not to read.
  virtual bool skip(const std::string& /*path*/) const { return false; }
  virtual void object(const std::string& /*path*/) {}  // before its attributes
  virtual void attribute(const std::string& /*path*/, const std::string& /*name*/, const Values& /*values*/) {}
  virtual void kind(const std::string& /*path*/, ObjectKind /*kind*/) {}  // after its attributes
  virtual void dataset(const std::string& /*path*/, const Values& /*values*/) {}
  virtual void unreadable(const std::string& path, const std::string& reason) = 0;
};

// Walks the open group or dataset `object`, reporting it as `path` and its
// children as path/child ("/" for a file's root: "/cases", ...).
void walk(hid_t object, const std::string& path, Visitor& visitor);
void walk(const File& file, Visitor& visitor);  // from the root, "/"

}  // namespace swerve::h5
