#include <mbm/worker_thread.h>

#include <pthread.h>

#include <system_error>
#include <utility>

namespace mbm {

struct WorkerThread::State {
  pthread_t id{};
  std::function<void()> fn;
};

namespace {

void* runWorker(void* arg) {
  auto* s = static_cast<WorkerThread::State*>(arg);
  s->fn();  // an exception escaping it terminates, as std::thread's would
  return nullptr;
}

}  // namespace

WorkerThread::WorkerThread(std::function<void()> fn, std::size_t stack) : state_(new State) {
  state_->fn = std::move(fn);
  pthread_attr_t attr;
  int rc = pthread_attr_init(&attr);
  if (rc != 0) {
    delete state_;
    state_ = nullptr;
    throw std::system_error(rc, std::generic_category(), "pthread_attr_init");
  }
  rc = pthread_attr_setstacksize(&attr, stack);
  if (rc == 0) rc = pthread_create(&state_->id, &attr, &runWorker, state_);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    delete state_;
    state_ = nullptr;
    throw std::system_error(rc, std::generic_category(), "pthread_create");
  }
}

WorkerThread::WorkerThread(WorkerThread&& other) noexcept : state_(std::exchange(other.state_, nullptr)) {}

WorkerThread& WorkerThread::operator=(WorkerThread&& other) noexcept {
  if (this != &other) {
    join();
    state_ = std::exchange(other.state_, nullptr);
  }
  return *this;
}

WorkerThread::~WorkerThread() { join(); }

void WorkerThread::join() {
  if (!state_) return;
  pthread_join(state_->id, nullptr);
  delete state_;
  state_ = nullptr;
}

}  // namespace mbm
