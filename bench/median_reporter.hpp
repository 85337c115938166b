#pragma once
// Google Benchmark's console reporter that also keeps each benchmark's median
// (of its repetitions), so a program can print ratios between benchmarks of
// one run at the end.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace swerve::bench {

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  using ConsoleReporter::ConsoleReporter;
  std::map<std::string, double> real_us, cpu_us;  // by function name
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.aggregate_name != "median") continue;
      real_us[r.run_name.function_name] = r.GetAdjustedRealTime();
      cpu_us[r.run_name.function_name] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace swerve::bench
