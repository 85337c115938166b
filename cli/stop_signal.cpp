#include "cli/stop_signal.hpp"

#include <csignal>

namespace swerve::cli {

namespace {

// A signal handler can only talk through a global; this is the one, and
// nothing but the handler writes it.
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (stop_signal) {  // a second signal: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  stop_signal = sig;
}

}  // namespace

StopSignals::StopSignals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool stop_requested() { return stop_signal != 0; }

}  // namespace swerve::cli
