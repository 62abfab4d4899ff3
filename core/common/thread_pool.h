// ThreadPool: the only threads core ever runs on. Core owns none of its own: the caller (the
// server's work pool, a CLI, a benchmark) constructs a pool and passes it in.
//
// ParallelFor spreads a loop over a pool *and the calling thread*: the caller takes items too, so
// a loop started from a pool task (all other workers busy, or a pool of one) still finishes
// instead of waiting for a worker that will never come.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace zermelo::core {

// A fixed number of worker threads taking tasks first in, first out. Thread-safe: any thread,
// including a task, may Submit. The destructor runs every task already queued (and those they
// submit) and joins the workers. A task must not throw (as with std::thread, that terminates).
class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads >= 1 (asserted)
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  ThreadPool(ThreadPool&&) = delete;
  ThreadPool& operator=(ThreadPool&&) = delete;

  int size() const { return static_cast<int>(workers_.size()); }
  void Submit(std::function<void()> task);

 private:
  void WorkerLoop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;  // last: started once the rest is ready
};

// Calls body(i) for every i in [0, count) once, on the calling thread and on up to
// min(pool->size(), count - 1) pool tasks (only the calling thread when pool is null), and returns
// when every call has returned. When a body returns false, no further index is started (those
// running finish). Items are handed out in increasing order. Tasks still queued when the loop
// ends find nothing left and return at once without calling `body`.
void ParallelFor(int count, ThreadPool* pool, const std::function<bool(int)>& body);

}  // namespace zermelo::core
