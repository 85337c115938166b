#pragma once
// SIGINT/SIGTERM for the long commands (generate, fit --dagger): the first
// signal asks the work to stop after what is in flight is committed; a second
// one stops at once (the journal is safe at any instant).
namespace swerve::cli {

// While alive, SIGINT and SIGTERM set the stop request; afterwards the default handlers are back.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

bool stop_requested();

}  // namespace swerve::cli
