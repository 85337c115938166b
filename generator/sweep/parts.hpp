#pragma once
// The journal of a run: OUTPUT.parts/, a directory of part files.
//
// HDF5 files killed while open for writing can be left unreadable, so a run
// never keeps a file open while it works. Finished cases are committed in
// batches, each batch a small, complete dataset file (the layout of
// generator/io/dataset.hpp, with the grid text and settings at its root)
// written beside its final name and renamed into place after an fsync
// (AtomicOutput). A part file that exists is therefore whole; a batch that was
// being written when the process died is a hidden temporary, removed on resume.
// When every case is in, the parts are merged into OUTPUT (merge.hpp) and the
// directory is removed.
//
//   OUTPUT.parts/lock              flock()ed by the run that owns the directory
//   OUTPUT.parts/part-00000012.h5  a batch; the number is its smallest case index
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "generator/io/dataset.hpp"

namespace swerve {

std::filesystem::path parts_dir_for(const std::filesystem::path& output);

// Creates the directory (and makes its entry durable).
void create_parts_dir(const std::filesystem::path& dir);

// Exclusive ownership of a parts directory while the object lives. The kernel
// drops the lock when the process dies, SIGKILL included. Throws InputError
// when another process holds it.
class PartsLock {
 public:
  explicit PartsLock(const std::filesystem::path& dir);
  PartsLock(const PartsLock&) = delete;
  PartsLock& operator=(const PartsLock&) = delete;
  ~PartsLock();

 private:
  int fd_ = -1;
};

// Part files in name order.
std::vector<std::filesystem::path> list_part_files(const std::filesystem::path& dir);

// Removes the hidden temporaries of batches that a killed run left unfinished.
void remove_part_temporaries(const std::filesystem::path& dir);

struct PartInfo {
  std::filesystem::path path;
  DatasetRoot root;
  std::vector<std::size_t> cases;     // case indices, as in its summary
  std::vector<std::string> outcomes;  // parallel to cases
};

// Throws InputError naming the file when it is not a readable swerve dataset.
PartInfo read_part(const std::filesystem::path& path);

// Writes one batch atomically; returns its path.
std::filesystem::path write_part(const std::filesystem::path& dir, const DatasetRoot& root,
                                 const std::vector<std::pair<std::size_t, const SolveResult*>>& cases);

// Removes the directory: first renamed out of the way (atomic), so a run
// killed while deleting never leaves a half-emptied journal that looks live.
void remove_parts_dir(const std::filesystem::path& dir);

}  // namespace swerve
