// A thread for engine work, with a deep stack. OMPL's planners recurse: LBKPIECE1 removes a
// tree of invalid motions recursively, one frame per motion, and a long run overflows the
// 8 MB a thread gets by default (measured: the LBKPIECE runs of the reproducibility test on
// the built-in box). The stack is address space reserved up front; pages are used as touched.
//
//   WorkerThread t([&] { work(); });
//   t.join();
#pragma once

#include <cstddef>
#include <functional>

namespace mbm {

class WorkerThread {
 public:
  /// Stack of each worker thread (bytes).
  static constexpr std::size_t kStackBytes = std::size_t{256} << 20;

  WorkerThread() = default;
  /// Starts `fn` on a new thread with `stack` bytes of stack (an exception escaping fn ends the
  /// program, as with std::thread). Throws std::system_error when no thread can be made.
  explicit WorkerThread(std::function<void()> fn, std::size_t stack = kStackBytes);
  WorkerThread(WorkerThread&& other) noexcept;
  WorkerThread& operator=(WorkerThread&& other) noexcept;
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;
  /// Joins the thread if it still runs.
  ~WorkerThread();

  bool joinable() const { return state_ != nullptr; }
  void join();

  struct State;  // the thread and its function (worker_thread.cpp)

 private:
  State* state_ = nullptr;  // owned; null once joined
};

}  // namespace mbm
