// Real `swerve generate` processes killed at random moments (SIGKILL: no
// chance to clean up) and resumed: the final file must equal an uninterrupted
// run's, with no case lost or repeated. SIGINT must stop cleanly with a hint.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "generator/io/h5.hpp"
#include "generator/util/random.hpp"
#include "test_process.hpp"
#include "test_sweep_fixture.hpp"

using namespace swerve;
namespace fs = std::filesystem;
using swerve::test::ScratchDir;

namespace {

using clock_type = std::chrono::steady_clock;

// swerve generate GRID -o OUT ARGS..., stdout and stderr to `log`, creation time fixed.
pid_t spawn_generate(const fs::path& grid, const fs::path& out, const std::vector<std::string>& extra,
                     const fs::path& log) {
  std::vector<std::string> args{"generate", grid.string(), "-o", out.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::spawn_swerve(args, log);
}

using test::wait_status;

double run_to_end(const fs::path& grid, const fs::path& out, const std::vector<std::string>& extra,
                  const fs::path& log) {
  const auto t0 = clock_type::now();
  const int status = wait_status(spawn_generate(grid, out, extra, log));
  INFO(test::slurp(log));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

struct KillTrial {
  int kills = 0;     // runs that SIGKILL actually interrupted
  int attempts = 0;  // runs started
};

// Starts `--resume` runs and SIGKILLs each at a random moment in [0, span_s)
// until `kills` of them were interrupted, then lets one finish.
KillTrial kill_and_resume(const fs::path& grid, const fs::path& out, int kills, double span_s, std::uint64_t seed,
                          const fs::path& log) {
  Rng rng(seed);
  KillTrial t;
  const std::vector<std::string> args{"--resume", "--commit-cases", "1", "--threads", "2"};
  while (t.kills < kills) {
    REQUIRE(t.attempts < 20 * kills);  // the kills must land before the run ends
    ++t.attempts;
    const pid_t pid = spawn_generate(grid, out, args, log);
    std::this_thread::sleep_for(std::chrono::duration<double>(rng.uniform(0.0, span_s)));
    ::kill(pid, SIGKILL);
    const int status = wait_status(pid);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      ++t.kills;
    else if (fs::exists(out) && !fs::exists(out.string() + ".parts")) {
      // It finished before the kill: start over so every kill lands in a run.
      fs::remove(out);
    }
  }
  run_to_end(grid, out, args, log);
  return t;
}

void check_same_cases(const fs::path& a, const fs::path& b) {
  const auto ia = h5::read_table(h5::File::open_read(a).root(), "summary").get<std::uint64_t>("case_index");
  const auto ib = h5::read_table(h5::File::open_read(b).root(), "summary").get<std::uint64_t>("case_index");
  CHECK(ia == ib);
  for (std::size_t k = 0; k < ia.size(); ++k) CHECK(ia[k] == k);  // each case once, in order
  CHECK(test::bytes_without_timing(a) == test::bytes_without_timing(b));
}

}  // namespace

TEST_CASE("sweep: SIGKILLed at random moments and resumed, the file equals an uninterrupted run's", "[sweep][kill]") {
  ScratchDir tmp("sweep_kill");
  const auto grid = test::write_text(tmp / "tiny.toml", test::tiny_grid(3));
  const double t_ref = run_to_end(grid, tmp / "ref.h5", {"--threads", "2"}, tmp / "log");
  const KillTrial t = kill_and_resume(grid, tmp / "run.h5", 3, 0.5 * t_ref, 4242, tmp / "log");
  CHECK(t.kills == 3);
  check_same_cases(tmp / "run.h5", tmp / "ref.h5");
  CHECK_FALSE(fs::exists(tmp / "run.h5.parts"));
}

TEST_CASE("sweep: SIGINT finishes the cases in flight, exits 130 and says --resume continues", "[sweep][kill]") {
  ScratchDir tmp("sweep_sigint");
  const auto grid = test::write_text(tmp / "tiny.toml", test::tiny_grid(4));
  const pid_t pid = spawn_generate(grid, tmp / "run.h5", {"--threads", "2"}, tmp / "log");
  // Wait for the journal to exist, so the signal arrives while cases are being solved.
  for (int i = 0; i < 2000 && !fs::exists(tmp / "run.h5.parts" / "lock"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGINT);
  const int status = wait_status(pid);
  REQUIRE(WIFEXITED(status));
  const std::string log = test::slurp(tmp / "log");
  INFO(log);
  if (WEXITSTATUS(status) == 0) {
    WARN("the run finished before SIGINT arrived; nothing to check");
    return;
  }
  CHECK(WEXITSTATUS(status) == 130);
  CHECK_THAT(log, Catch::Contains("run the same command with --resume to continue"));
  CHECK_FALSE(fs::exists(tmp / "run.h5"));
  run_to_end(grid, tmp / "run.h5", {"--resume"}, tmp / "log");
  run_to_end(grid, tmp / "ref.h5", {}, tmp / "log");
  check_same_cases(tmp / "run.h5", tmp / "ref.h5");
}

TEST_CASE("sweep: at least 10 random SIGKILLs across one run, each followed by --resume", "[sweep][kill][slow]") {
  ScratchDir tmp("sweep_kill_long");
  // 60 cases: long enough for many kills to land at different stages.
  const auto grid = test::write_text(tmp / "grid.toml", test::tiny_grid(15));
  const double t_ref = run_to_end(grid, tmp / "ref.h5", {"--threads", "2"}, tmp / "log");
  // Kills spread so that together they cut into about 3/4 of the run's work.
  const KillTrial t = kill_and_resume(grid, tmp / "run.h5", 12, 1.5 * t_ref / 12, 777, tmp / "log");
  WARN("kill-and-resume trial: " << t.kills << " SIGKILLs landed in " << t.attempts << " runs; reference run " << t_ref
                                 << " s");
  CHECK(t.kills >= 10);
  check_same_cases(tmp / "run.h5", tmp / "ref.h5");
}
