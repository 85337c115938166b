#pragma once
// Copies a group or dataset, with its attributes and everything below it,
// between HDF5 files. H5Ocopy would do it, but the HDF5 1.10 of Debian 12
// crashes copying variable-length string attributes held in dense storage
// (every case group has more than 8 attributes). Data are moved as their
// stored bytes, datasets keep their creation properties (layout, chunks,
// filters, no timestamps), and children and attributes are copied in name
// order, so the copy depends only on the source's content.
#include <string>

#include "generator/io/h5.hpp"

namespace swerve {

// Copies `src_parent/name` to `dst_parent/name` (which must not exist).
// Throws InputError naming the object on failure.
void copy_object(const h5::Group& src_parent, const std::string& name, const h5::Group& dst_parent);

}  // namespace swerve
