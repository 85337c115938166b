#pragma once
// Progress of a sweep on stderr: on a terminal one live line rewritten in
// place; otherwise (a log file, Slurm) a plain line every 10 s or every 10%
// of the cases, whichever comes first.
#include <condition_variable>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace swerve {

struct ProgressCounts {
  std::size_t total = 0;    // cases of the run (the selection)
  std::size_t done = 0;     // finished, including those of earlier runs
  std::size_t resumed = 0;  // finished by earlier runs
  std::size_t success = 0;  // successes among the finished
  double elapsed_s = 0.0;   // of this run
  // The wall seconds left when known (RemainingTime, eta.hpp); when negative
  // the ETA goes by the count of cases.
  double eta_s = -1.0;
};

// "45s", "12m05s", "3h07m".
std::string format_duration(double seconds);

// "  120/1000 cases (12.0%), 87.5% success, 2.31 cases/s, ETA 6m21s"
std::string progress_line(const ProgressCounts& c);

class ProgressPrinter {
 public:
  // `sample` is called from the printer's own thread.
  ProgressPrinter(std::FILE* out, bool live, std::function<ProgressCounts()> sample);
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;
  ~ProgressPrinter();  // stop()
  // Prints a last line (a live line is ended) and stops the thread. Idempotent.
  void stop();

 private:
  void loop();
  std::FILE* out_;
  bool live_;
  std::function<ProgressCounts()> sample_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace swerve
