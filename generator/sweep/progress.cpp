#include "generator/sweep/progress.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

namespace swerve {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02d}s", s / 60, s % 60);
  return fmt::format("{}h{:02d}m", s / 3600, (s % 3600) / 60);
}

std::string progress_line(const ProgressCounts& c) {
  const double pct = c.total ? 100.0 * static_cast<double>(c.done) / static_cast<double>(c.total) : 100.0;
  std::string s = fmt::format("{:>{}}/{} cases ({:.1f}%)", c.done, fmt::format("{}", c.total).size(), c.total, pct);
  if (c.done > 0)
    s += fmt::format(", {:.1f}% success", 100.0 * static_cast<double>(c.success) / static_cast<double>(c.done));
  const std::size_t computed = c.done - c.resumed;
  if (computed > 0 && c.elapsed_s > 0) {
    const double rate = static_cast<double>(computed) / c.elapsed_s;
    s += rate >= 1.0 ? fmt::format(", {:.2f} cases/s", rate) : fmt::format(", {:.0f} cases/h", rate * 3600.0);
    if (c.done < c.total) {
      const double eta_s = c.eta_s >= 0.0 ? c.eta_s : static_cast<double>(c.total - c.done) / rate;
      s += ", ETA " + format_duration(eta_s);
    }
  }
  return s;
}

ProgressPrinter::ProgressPrinter(std::FILE* out, bool live, std::function<ProgressCounts()> sample)
    : out_(out), live_(live), sample_(std::move(sample)), thread_([this] { loop(); }) {}

ProgressPrinter::~ProgressPrinter() { stop(); }

void ProgressPrinter::stop() {
  {
    std::lock_guard lock(m_);
    if (stopping_) return;
    stopping_ = true;
  }
  cv_.notify_all();
  thread_.join();
  const std::string line = progress_line(sample_());
  if (live_)
    fmt::print(out_, "\r\033[K{}\n", line);
  else
    fmt::print(out_, "{}\n", line);
  std::fflush(out_);
}

void ProgressPrinter::loop() {
  using namespace std::chrono_literals;
  const auto tick = live_ ? 250ms : 500ms;
  auto last_print = std::chrono::steady_clock::now();
  std::size_t last_decile = 0;
  std::unique_lock lock(m_);
  while (!cv_.wait_for(lock, tick, [this] { return stopping_; })) {
    const ProgressCounts c = sample_();
    if (live_) {
      fmt::print(out_, "\r\033[K{}", progress_line(c));
      std::fflush(out_);
      continue;
    }
    const auto now = std::chrono::steady_clock::now();
    const std::size_t decile = c.total ? 10 * c.done / c.total : 10;
    if (now - last_print >= 10s || decile > last_decile) {
      fmt::print(out_, "{}\n", progress_line(c));
      std::fflush(out_);
      last_print = now;
      last_decile = decile;
    }
  }
}

}  // namespace swerve
