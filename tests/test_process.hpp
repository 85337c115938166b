#pragma once
// Real swerve processes for the fault trials: started with posix_spawn (stdout
// and stderr to a log, creation time fixed by SOURCE_DATE_EPOCH so files can
// be compared byte for byte), killed at random moments, waited for.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace swerve::test {

// swerve ARGS..., output to `log`.
inline pid_t spawn_swerve(const std::vector<std::string>& swerve_args, const std::filesystem::path& log) {
  std::vector<std::string> args{SWERVE_BINARY};
  args.insert(args.end(), swerve_args.begin(), swerve_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env{"SOURCE_DATE_EPOCH=946684800"};
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "SOURCE_DATE_EPOCH=", 18) != 0) env.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, SWERVE_BINARY, &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  REQUIRE(rc == 0);
  return pid;
}

inline int wait_status(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Runs swerve ARGS to the end; returns its exit code and the CPU time it used.
struct Finished {
  int exit_code;  // -1 if a signal ended it
  double cpu_s;   // user + system
};
inline Finished run_swerve_timed(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const pid_t pid = spawn_swerve(args, log);
  int status = 0;
  rusage u{};
  while (::wait4(pid, &status, 0, &u) < 0 && errno == EINTR) {
  }
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec)};
}

// Runs swerve ARGS to the end; returns its exit code (-1 if a signal ended it).
inline int run_swerve(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const int status = wait_status(spawn_swerve(args, log));
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Hidden temporary files (".NAME.tmp.PID") anywhere under `dir`: what a
// killed writer leaves until the next run cleans it.
inline std::vector<std::string> temporaries_under(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(".") && name.find(".tmp.") != std::string::npos) found.push_back(e.path().string());
  }
  return found;
}

}  // namespace swerve::test
