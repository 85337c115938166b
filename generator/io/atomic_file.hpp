#pragma once
// All-or-nothing output files: a run that fails or is interrupted leaves either
// the previous file or nothing at the final path, never a half-written one.
//
//   check_writable_directory(out.parent_path());   // before hours of work
//   AtomicOutput out("runs/case.h5");
//   write_everything_to(out.temp());                // ".case.h5.tmp.<pid>" beside it
//   out.commit();                                   // fsync, rename into place, fsync dir
//
// The temp file lives in the final file's directory so that rename() is atomic
// (same file system). Without commit() the destructor removes it. Two
// AtomicOutputs for the same final path in one process would share a temp
// name: don't.
#include <filesystem>

namespace swerve {

// Throws InputError naming `dir` if it is missing, not a directory or not
// writable (checked by creating and removing a probe file, which also catches
// read-only mounts and gives root no special pass). "" means ".".
void check_writable_directory(const std::filesystem::path& dir);

// For a directory a run will create (a cache): if it exists it must pass
// check_writable_directory, otherwise its nearest existing ancestor must. So
// a run fails before its work, not after it, and creates nothing to check.
void check_creatable_directory(const std::filesystem::path& dir);

// Removes the temporary files of `final_path` left by writers that were
// killed (SIGKILL, power loss) before they could commit or clean up: those
// whose process no longer exists. Called by AtomicOutput's constructor, so a
// rerun after a kill leaves no half-written file behind. On a file system
// shared by several machines a pid means nothing elsewhere; two machines must
// not write the same final path (Slurm tasks each write their own part).
void remove_stale_temporaries(const std::filesystem::path& final_path);

class AtomicOutput {
 public:
  // Checks the directory; throws InputError if final_path is a directory.
  explicit AtomicOutput(std::filesystem::path final_path);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();  // removes the temp file unless committed; never throws

  const std::filesystem::path& temp() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  bool committed() const { return committed_; }

  // Close every handle on temp() first. Throws InputError if the temp file is
  // missing or any step fails (the temp file is then removed); std::logic_error
  // if called twice.
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace swerve
