// WorkerThread: engine work on threads whose stack holds what OMPL's recursive planners need.
#include <mbm/worker_thread.h>

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace mbm {
namespace {

// 1 KiB of stack per frame, kept by the volatile buffer.
int deep(int n) {
  volatile char frame[1024];
  frame[0] = static_cast<char>(n);
  if (n == 0) return frame[0];
  return deep(n - 1) + 1 + (frame[0] - static_cast<char>(n));
}

TEST(WorkerThread, HoldsARecursionFarDeeperThanADefaultThreadStack) {
  // 48 MiB of frames: six times a default 8 MiB thread stack (which this would overflow).
  int result = -1;
  WorkerThread t([&] { result = deep(48 * 1024); });
  t.join();
  EXPECT_EQ(result, 48 * 1024);
  EXPECT_FALSE(t.joinable());
}

TEST(WorkerThread, RunsEachFunctionOnceAndJoinsOnDestruction) {
  std::atomic<int> runs{0};
  {
    std::vector<WorkerThread> pool;
    for (int i = 0; i < 4; ++i) pool.emplace_back([&] { ++runs; });
    WorkerThread moved = std::move(pool.back());
    pool.pop_back();
    EXPECT_TRUE(moved.joinable());
  }  // destructors join
  EXPECT_EQ(runs.load(), 4);
}

}  // namespace
}  // namespace mbm
