// A progress line on stderr: a bar redrawn in place on a terminal, plain lines (about every
// 5 %) otherwise, so logs of batch jobs stay readable.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>

namespace mbm::app {

/// "42s", "3m05s", "1h02m".
std::string formatDuration(double seconds);

class ProgressLine {
 public:
  explicit ProgressLine(std::string unit);  // e.g. "runs", "problems"
  /// `extra` follows the counts, e.g. "12 solved".
  void update(std::size_t done, std::size_t total, double elapsed, const std::string& extra);

 private:
  std::string unit_;
  bool tty_;
  std::size_t last_line_ = 0;
  bool first_ = true;
};

/// While alive, SIGINT and SIGTERM set a flag instead of ending the process, so that a
/// long job stops cleanly and keeps what it finished.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  const std::atomic<bool>* flag() const;
};

}  // namespace mbm::app
