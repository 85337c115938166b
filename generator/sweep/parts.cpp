#include "generator/sweep/parts.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "generator/io/atomic_file.hpp"
#include "generator/sweep/verify.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace fs = std::filesystem;

namespace {

void fsync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

fs::path parent_or_dot(const fs::path& p) { return p.parent_path().empty() ? fs::path(".") : p.parent_path(); }

}  // namespace

fs::path parts_dir_for(const fs::path& output) { return fs::path(output.string() + ".parts"); }

void create_parts_dir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::create_directory(dir, ec) && ec)
    throw InputError(fmt::format("cannot create '{}': {}", dir.string(), ec.message()));
  fsync_dir(parent_or_dot(dir));
}

PartsLock::PartsLock(const fs::path& dir) {
  const fs::path lock = dir / "lock";
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(fmt::format("cannot open '{}': {}", lock.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(fmt::format("'{}' is in use by another swerve generate (its lock is held)", dir.string()));
    throw InputError(fmt::format("cannot lock '{}': {}", lock.string(), std::strerror(err)));
  }
}

PartsLock::~PartsLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

std::vector<fs::path> list_part_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.starts_with("part-") && name.ends_with(".h5")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void remove_part_temporaries(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(".part-")) {
      std::error_code ec;
      fs::remove(e.path(), ec);
    }
  }
}

PartInfo read_part(const fs::path& path) {
  PartInfo info;
  info.path = path;
  try {
    const h5::File f = h5::File::open_read(path);
    info.root = read_dataset_root(f);
    const h5::Table summary = h5::read_table(f.root(), "summary");
    for (std::uint64_t i : summary.get<std::uint64_t>("case_index")) info.cases.push_back(static_cast<std::size_t>(i));
    info.outcomes = summary.get<std::string>("outcome");
  } catch (const std::exception& e) {
    throw InputError(fmt::format("part file '{}' is unreadable ({}); delete it and its cases are computed again",
                                 path.string(), e.what()));
  }
  if (const VerifyReport v = verify_dataset(path); !v.ok())
    throw InputError(fmt::format("part file '{}': {}; delete it and its cases are computed again", path.string(),
                                 damage_summary(v)));
  return info;
}

fs::path write_part(const fs::path& dir, const DatasetRoot& root,
                    const std::vector<std::pair<std::size_t, const SolveResult*>>& cases) {
  std::size_t first = cases.front().first;
  for (const auto& c : cases) first = std::min(first, c.first);
  const fs::path path = dir / fmt::format("part-{:08d}.h5", first);
  if (fs::exists(path)) throw std::logic_error("part file " + path.string() + " exists already");
  AtomicOutput out(path);
  {
    std::vector<std::pair<std::size_t, const SolveResult*>> sorted = cases;
    std::sort(sorted.begin(), sorted.end());
    h5::File f = h5::File::create(out.temp());
    begin_dataset(f, root);
    append_cases(f, sorted);
    f.close();
  }
  out.commit();
  return path;
}

void remove_parts_dir(const fs::path& dir) {
  const fs::path trash = dir.parent_path() / fmt::format(".{}.removing.{}", dir.filename().string(), ::getpid());
  std::error_code ec;
  fs::rename(dir, trash, ec);
  if (ec) throw InputError(fmt::format("cannot remove '{}': {}", dir.string(), ec.message()));
  fsync_dir(parent_or_dot(dir));
  fs::remove_all(trash, ec);
}

}  // namespace swerve
