#include <mbm/log.h>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <set>

namespace mbm {

namespace {
std::mutex g_mutex;
std::set<std::string> g_seen;
std::atomic<bool> g_enabled{true};
std::atomic<int> g_count{0};
}  // namespace

void warn(const std::string& message) {
  ++g_count;
  if (!g_enabled) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "mbm: warning: %s\n", message.c_str());
}

void warnOnce(const std::string& key, const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (!g_seen.insert(key).second) return;
  }
  warn(message);
}

void setWarningsEnabled(bool enabled) { g_enabled = enabled; }

int warningCount() { return g_count; }

}  // namespace mbm
