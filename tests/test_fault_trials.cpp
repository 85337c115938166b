// Fault trials of issue 9 beyond the sweep's own (test_sweep_kill.cpp):
// `swerve replay` and `swerve merge` SIGKILLed at random moments and rerun;
// `swerve generate` on a file system that fills up; every command that writes
// refusing a read-only output directory before it starts any work.
#include <sys/mount.h>

#include <catch2/catch.hpp>
#include <cstdlib>

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "generator/sweep/digest.hpp"
#include "generator/util/random.hpp"
#include "test_process.hpp"
#include "test_sweep_fixture.hpp"

using namespace swerve;
namespace fs = std::filesystem;
using swerve::test::ScratchDir;
using swerve::test::write_text;

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// Runs `args` to the end (exit 0 required) and returns its wall time.
double timed_run(const std::vector<std::string>& args, const fs::path& log) {
  const auto t0 = clock_type::now();
  const int code = test::run_swerve(args, log);
  INFO(test::slurp(log));
  REQUIRE(code == 0);
  return seconds_since(t0);
}

struct KillTrial {
  int kills = 0;     // runs SIGKILL interrupted
  int attempts = 0;  // runs started
};

// Starts `args` and SIGKILLs it at a random moment in [0, span_s), until
// `kills` runs were interrupted; `after_kill` checks the state each kill left.
template <class AfterKill>
KillTrial kill_trial(const std::vector<std::string>& args, int kills, double span_s, std::uint64_t seed,
                     const fs::path& log, AfterKill after_kill) {
  Rng rng(seed);
  KillTrial t;
  while (t.kills < kills) {
    REQUIRE(t.attempts < 20 * kills);  // the kills must land before the run ends
    ++t.attempts;
    const pid_t pid = test::spawn_swerve(args, log);
    std::this_thread::sleep_for(std::chrono::duration<double>(rng.uniform(0.0, span_s)));
    ::kill(pid, SIGKILL);
    const int status = test::wait_status(pid);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
      ++t.kills;
      after_kill();
    } else {
      INFO(test::slurp(log));
      REQUIRE(WIFEXITED(status));
      REQUIRE(WEXITSTATUS(status) == 0);
    }
  }
  return t;
}

// The replay file's bytes with every /timing column zeroed (cache hits and
// CPU times differ between runs; nothing else may).
std::string replay_bytes_without_timing(const fs::path& p) {
  std::string bytes = test::slurp(p);
  for (const char* name : {"timing/case_index", "timing/fuzzy_cpu_s", "timing/brake_cpu_s", "timing/optimiser_wall_s",
                           "timing/optimiser_cached"})
    test::blank_chunks(bytes, p, name);
  return bytes;
}

std::string replay_grid() {
  return "name = \"replay-kill\"\n[cases]\nspeed_kmh = [50, 70, 90]\nsurface = [\"dry\", \"wet\"]\n"
         "gap_over_limit = 1.6\n" +
         test::tiny_settings();
}

void replay_trial(int kills, std::uint64_t seed) {
  ScratchDir tmp(kills > 3 ? "replay_kill_long" : "replay_kill");
  const fs::path grid = write_text(tmp / "grid.toml", replay_grid());
  const fs::path rules = tmp / "rules.fll";
  fs::copy_file(fs::path(SWERVE_SOURCE_DIR) / "examples/replay/hand_lane_change.fll", rules);
  const auto args = [&](const std::string& out, const std::string& cache) {
    return std::vector<std::string>{"replay",  rules.string(),         grid.string(), "-o", (tmp / out).string(),
                                    "--cache", (tmp / cache).string(), "--threads",   "2",  "--quiet"};
  };
  const double t_ref = timed_run(args("ref.h5", "ref_cache"), tmp / "log");
  // Kills spread over the first run (all cases solved) and the reruns (cache hits).
  const KillTrial t = kill_trial(args("run.h5", "run_cache"), kills, t_ref, seed, tmp / "log", [&] {
    // A killed replay leaves its old output or none, never a half-written one at the final name.
    if (fs::exists(tmp / "run.h5")) CHECK(content_digest(tmp / "run.h5") == content_digest(tmp / "ref.h5"));
  });
  timed_run(args("run.h5", "run_cache"), tmp / "log");
  WARN("replay kill trial: " << t.kills << " SIGKILLs landed in " << t.attempts << " runs; uninterrupted run " << t_ref
                             << " s");
  CHECK(t.kills == kills);
  CHECK(replay_bytes_without_timing(tmp / "run.h5") == replay_bytes_without_timing(tmp / "ref.h5"));
  CHECK(content_digest(tmp / "run.h5") == content_digest(tmp / "ref.h5"));
  // The rerun cleaned what the kills left: no temporary file anywhere.
  CHECK(test::temporaries_under(tmp.dir).empty());
}

// Two shards of a grid whose merge takes long enough for kills to land in it.
struct Shards {
  fs::path grid, a, b, ref;
  double merge_s = 0.0;
};

Shards make_shards(const ScratchDir& tmp) {
  Shards s;
  std::string settings = test::tiny_settings();
  settings.replace(settings.find("output_interval_s = 0.1"), 23, "output_interval_s = 0.005");
  s.grid = write_text(tmp / "grid.toml",
                      "name = \"merge-kill\"\n[cases]\nspeed_kmh = {start = 40, stop = 90, step = "
                      "10}\nsurface = [\"dry\", \"wet\"]\ngap_over_limit = [1.3, 2.0]\n" +
                          settings);
  s.a = tmp / "part-0.h5";
  s.b = tmp / "part-1.h5";
  s.ref = tmp / "ref.h5";
  timed_run({"generate", s.grid.string(), "-o", s.a.string(), "--shard", "0/2", "--quiet"}, tmp / "log");
  timed_run({"generate", s.grid.string(), "-o", s.b.string(), "--shard", "1/2", "--quiet"}, tmp / "log");
  s.merge_s = timed_run({"merge", "-o", s.ref.string(), s.a.string(), s.b.string()}, tmp / "log");
  return s;
}

void merge_trial(int kills, std::uint64_t seed) {
  ScratchDir tmp(kills > 4 ? "merge_kill_long" : "merge_kill");
  const Shards s = make_shards(tmp);
  const fs::path out = tmp / "run.h5";
  const std::vector<std::string> args{"merge", "-o", out.string(), s.a.string(), s.b.string()};
  const std::string ref_bytes = test::bytes_without_timing(s.ref);
  int outputs_seen = 0;
  const KillTrial t = kill_trial(args, kills, 1.2 * s.merge_s, seed, tmp / "log", [&] {
    // Either no output or the whole merged file: never a half-written one.
    if (fs::exists(out)) {
      ++outputs_seen;
      CHECK(test::bytes_without_timing(out) == ref_bytes);
      fs::remove(out);  // so the next kill lands on a fresh merge
    }
  });
  timed_run(args, tmp / "log");
  WARN("merge kill trial: " << t.kills << " SIGKILLs landed in " << t.attempts << " runs (" << outputs_seen
                            << " after the rename); uninterrupted merge " << s.merge_s << " s");
  CHECK(t.kills == kills);
  CHECK(test::bytes_without_timing(out) == ref_bytes);
  CHECK(content_digest(out) == content_digest(s.ref));
  CHECK(test::temporaries_under(tmp.dir).empty());
}

bool is_root() { return ::geteuid() == 0; }

// A tmpfs of `size` mounted on `dir` for the test's lifetime (root only).
struct TmpfsMount {
  fs::path dir;
  bool mounted = false;
  TmpfsMount(fs::path d, const std::string& options) : dir(std::move(d)) {
    fs::create_directories(dir);
    mounted = ::mount("swerve-test", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  bool remount(unsigned long flags, const std::string& options) {
    return ::mount("swerve-test", dir.c_str(), "tmpfs", MS_REMOUNT | flags, options.c_str()) == 0;
  }
  ~TmpfsMount() {
    if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
  }
};

}  // namespace

TEST_CASE("replay: SIGKILLed at random moments and rerun with its cache, the file equals an uninterrupted run's",
          "[replay][kill]") {
  replay_trial(3, 99);
}

TEST_CASE("replay: at least 10 random SIGKILLs, each followed by a rerun", "[replay][kill][slow]") {
  replay_trial(12, 1234);
}

TEST_CASE("merge: SIGKILLed at random moments leaves no output or the whole one; the rerun's bytes are the same",
          "[merge][kill]") {
  merge_trial(4, 31);
}

TEST_CASE("merge: at least 10 random SIGKILLs, each followed by a rerun", "[merge][kill][slow]") {
  merge_trial(20, 4321);
}

TEST_CASE("generate: a full disk is one clear line, and --resume completes the run once there is room",
          "[sweep][disk]") {
  if (!is_root()) {
    WARN("skipped: mounting a small tmpfs needs root (CI runs as root)");
    return;
  }
  ScratchDir tmp("disk_full");
  std::string settings = test::tiny_settings();
  settings.replace(settings.find("output_interval_s = 0.1"), 23, "output_interval_s = 0.005");
  const fs::path grid = write_text(tmp / "grid.toml",
                                   "name = \"disk\"\n[cases]\nspeed_kmh = {start = 40, stop = 90, "
                                   "step = 10}\nsurface = [\"dry\", \"wet\"]\ngap_over_limit = "
                                   "[1.3, 2.0]\n" +
                                       settings);
  timed_run({"generate", grid.string(), "-o", (tmp / "ref.h5").string(), "--quiet"}, tmp / "log");
  const auto ref_size = fs::file_size(tmp / "ref.h5");
  // Room for about half of the parts: the run fails while committing cases.
  TmpfsMount disk(tmp / "disk", "size=" + std::to_string(ref_size / 2));
  if (!disk.mounted) {
    WARN("skipped: mount -t tmpfs failed here (a container without CAP_SYS_ADMIN?)");
    return;
  }
  const fs::path out = disk.dir / "data.h5";
  const std::vector<std::string> args{"generate", grid.string(), "-o", out.string(), "--quiet", "--commit-cases", "2"};
  // Under ASan: the part file whose flush failed cannot be closed (closing
  // flushes again), and swerve exits without H5close (HDF5's exit handler
  // crashed on that file), so libhdf5 still holds its cache at exit and
  // LeakSanitizer would turn the exit code 2 into 1. That memory goes with the
  // process; leak checks are off for this one run only.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string asan_before = asan ? asan : "";
  ::setenv("ASAN_OPTIONS", (asan_before + ":detect_leaks=0").c_str(), 1);
  const int code = test::run_swerve(args, tmp / "log");
  if (asan)
    ::setenv("ASAN_OPTIONS", asan_before.c_str(), 1);
  else
    ::unsetenv("ASAN_OPTIONS");
  const std::string log = test::slurp(tmp / "log");
  INFO(log);
  CHECK(code == 2);
  CHECK(std::count(log.begin(), log.end(), '\n') == 1);
  CHECK_THAT(log, Catch::StartsWith("swerve: error: ") && Catch::Contains("No space left on device") &&
                      Catch::Contains("run the same command with --resume"));
  CHECK_FALSE(fs::exists(out));
  REQUIRE(fs::exists(out.string() + ".parts"));
  // Room again: --resume finishes it, and the file is the uninterrupted run's.
  REQUIRE(disk.remount(0, "size=" + std::to_string(4 * ref_size + (1 << 20))));
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  timed_run(resume, tmp / "log");
  CHECK(test::bytes_without_timing(out) == test::bytes_without_timing(tmp / "ref.h5"));
  CHECK_FALSE(fs::exists(out.string() + ".parts"));
  CHECK(test::temporaries_under(disk.dir).empty());
}

TEST_CASE("every command that writes refuses a read-only output directory before it starts any work",
          "[cli][readonly]") {
  ScratchDir tmp("readonly");
  const fs::path ro = tmp / "ro";
  std::optional<TmpfsMount> mount;
  if (is_root()) {  // root writes through permission bits: only a read-only mount stops it
    mount.emplace(ro, "size=1m");
    if (!mount->mounted || !mount->remount(MS_RDONLY, "size=1m")) {
      WARN("skipped: a read-only tmpfs cannot be mounted here");
      return;
    }
  } else {
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const std::string src = SWERVE_SOURCE_DIR;
  // 16 cases: about 15 CPU seconds of work, if it started (a refusal takes milliseconds).
  const std::string smoke = src + "/grids/smoke.toml";
  const fs::path csv = write_text(tmp / "in.csv", "t_s,steer_rad,brake_n\n0,0,0\n1,0.01,0\n");
  const fs::path tiny = write_text(tmp / "tiny.toml", test::tiny_grid(1));
  timed_run({"generate", tiny.string(), "-o", (tmp / "tiny.h5").string(), "--quiet"}, tmp / "log");
  const std::string rules = src + "/examples/replay/hand_lane_change.fll";
  const std::vector<std::vector<std::string>> commands{
      {"generate", smoke, "-o", (ro / "smoke.h5").string()},
      {"solve", "--speed-kmh", "90", "--gap-m", "25", "-o", (ro / "case.h5").string()},
      {"simulate", "--speed-kmh", "80", "--inputs", csv.string(), "-o", (ro / "out.csv").string()},
      {"fit", (tmp / "tiny.h5").string(), "-o", (ro / "rules.fll").string()},
      {"replay", rules, smoke, "-o", (ro / "replay.h5").string()},
      {"replay", rules, smoke, "-o", (tmp / "replay.h5").string(), "--cache", (ro / "cache").string()},
      {"merge", "-o", (ro / "merged.h5").string(), (tmp / "tiny.h5").string()},
  };
  for (const auto& c : commands) {
    std::string line;
    for (const auto& a : c) line += a + " ";
    INFO(line);
    const test::Finished run = test::run_swerve_timed(c, tmp / "log");
    const std::string log = test::slurp(tmp / "log");
    INFO(log);
    CHECK(run.exit_code == 2);
    CHECK(std::count(log.begin(), log.end(), '\n') == 1);
    CHECK_THAT(log, Catch::StartsWith("swerve: error: output directory '") && Catch::Contains("not writable"));
    CHECK(run.cpu_s < 1.0);  // refused before the work: CPU time, whatever the machine's load
    CHECK_FALSE(fs::exists(tmp / "replay.h5"));
  }
  CHECK(fs::is_empty(ro));
  if (!is_root()) fs::permissions(ro, fs::perms::owner_all);
}
