#pragma once
// A structural check of an HDF5 file's global heap collections, made when it
// is opened, before libhdf5 reads them. Variable-length strings (swerve's string attributes) live
// in these collections, which carry no checksum in any HDF5 format version,
// and Debian 12's libhdf5 1.10.8 trusts their sizes: one damaged byte there
// made H5HG_read memcpy past its buffer (a crash) or the collection loader
// loop forever (found by fuzz/fuzz_h5). The check walks every collection
// ("GCOL", version 1) the way the loader does and refuses one whose size or
// objects do not fit, so such a file is an InputError, not a crash or a hang.
#include <filesystem>

namespace swerve::h5 {

// Throws InputError "FILE: damaged HDF5 file: global heap at byte N: ..." .
// Files without the HDF5 signature at byte 0 (a user block) are not checked.
void check_global_heaps(const std::filesystem::path& path);

}  // namespace swerve::h5
