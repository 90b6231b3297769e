#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>

namespace {
std::atomic<bool> g_stop{false};
extern "C" void mbmOnInterrupt(int) { g_stop = true; }
}  // namespace

namespace mbm::app {

InterruptGuard::InterruptGuard() {
  g_stop = false;
  std::signal(SIGINT, mbmOnInterrupt);
  std::signal(SIGTERM, mbmOnInterrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>* InterruptGuard::flag() const { return &g_stop; }

std::string formatDuration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) % 3600) / 60);
  return buf;
}

ProgressLine::ProgressLine(std::string unit) : unit_(std::move(unit)), tty_(isatty(fileno(stderr))) {}

void ProgressLine::update(std::size_t done, std::size_t total, double elapsed, const std::string& extra) {
  const double frac = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const double eta = done ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
  const std::string tail = extra.empty() ? "" : ", " + extra;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu %s%s, ETA %s   ", filled, "##############################",
                 width - filled, "", done, total, unit_.c_str(), tail.c_str(), formatDuration(eta).c_str());
    if (done == total) std::fprintf(stderr, "\n");
  } else if (done == total || first_ || done >= last_line_ + std::max<std::size_t>(1, total / 20)) {
    first_ = false;
    last_line_ = done;
    std::fprintf(stderr, "%zu/%zu %s%s, elapsed %s, ETA %s\n", done, total, unit_.c_str(), tail.c_str(),
                 formatDuration(elapsed).c_str(), formatDuration(eta).c_str());
  }
}

}  // namespace mbm::app
