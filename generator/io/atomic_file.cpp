#include "generator/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "generator/util/error.hpp"

namespace swerve {
namespace {

std::filesystem::path dir_of(const std::filesystem::path& p) {
  std::filesystem::path d = p.parent_path();
  return d.empty() ? std::filesystem::path(".") : d;
}

// fsync by path; directories need O_RDONLY|O_DIRECTORY, files any read fd.
int fsync_path(const std::filesystem::path& p, bool directory) {
  int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
  if (fd < 0) return errno;
  int err = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return err;
}

}  // namespace

void check_writable_directory(const std::filesystem::path& dir_in) {
  std::filesystem::path dir = dir_in.empty() ? std::filesystem::path(".") : dir_in;
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    throw InputError(fmt::format("output directory '{}' {}", dir.string(),
                                 errno == ENOENT ? "does not exist" : std::strerror(errno)));
  }
  if (!S_ISDIR(st.st_mode)) throw InputError(fmt::format("output directory '{}' is not a directory", dir.string()));
  std::filesystem::path probe = dir / fmt::format(".swerve-write-probe.{}", ::getpid());
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0 && errno == EEXIST) {  // a probe left by a killed process with our pid
    ::unlink(probe.c_str());
    fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  }
  if (fd < 0)
    throw InputError(fmt::format("output directory '{}' is not writable: {}", dir.string(), std::strerror(errno)));
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_creatable_directory(const std::filesystem::path& dir_in) {
  std::filesystem::path dir = dir_in.empty() ? std::filesystem::path(".") : dir_in;
  std::error_code ec;
  while (!std::filesystem::exists(dir, ec) && dir.has_relative_path() && dir != dir.parent_path())
    dir = dir.parent_path().empty() ? std::filesystem::path(".") : dir.parent_path();
  check_writable_directory(dir);
}

AtomicOutput::AtomicOutput(std::filesystem::path final_path) : final_(std::move(final_path)) {
  if (final_.filename().empty()) throw InputError(fmt::format("output path '{}' names no file", final_.string()));
  std::error_code ec;
  if (std::filesystem::is_directory(final_, ec))
    throw InputError(fmt::format("output path '{}' is a directory", final_.string()));
  check_writable_directory(final_.parent_path());
  temp_ = final_.parent_path() / fmt::format(".{}.tmp.{}", final_.filename().string(), ::getpid());
  std::filesystem::remove(temp_, ec);  // stale, from a killed process that had our pid
  remove_stale_temporaries(final_);
}

void remove_stale_temporaries(const std::filesystem::path& final_path) {
  const std::filesystem::path dir = dir_of(final_path);
  const std::string prefix = fmt::format(".{}.tmp.", final_path.filename().string());
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    // Only a writer that no longer exists: a live one (another run writing the
    // same file, or an unrelated process that reused the pid) is left alone.
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code rm;
      std::filesystem::remove(it->path(), rm);
    }
  }
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicOutput::commit() {
  if (committed_) throw std::logic_error("AtomicOutput::commit called twice for " + final_.string());
  auto fail = [&](std::string_view step, int err) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    throw InputError(fmt::format("cannot write '{}': {}: {}", final_.string(), step, std::strerror(err)));
  };
  if (int err = fsync_path(temp_, false)) fail("sync of the temporary file", err);
  if (::rename(temp_.c_str(), final_.c_str()) != 0) fail("rename into place", errno);
  committed_ = true;
  // The rename is done; a failed directory sync only weakens durability after
  // a power cut, and the file is in place, so report it without undoing.
  if (int err = fsync_path(dir_of(final_), true))
    throw InputError(
        fmt::format("wrote '{}' but could not sync its directory: {}", final_.string(), std::strerror(err)));
}

}  // namespace swerve
