// WorkQueue: the server's bounded work pool. Admission is decided at once (TrySubmit never
// blocks), so a full server answers RESOURCE_EXHAUSTED instead of queueing without bound.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>

#include "core/common/thread_pool.h"

namespace zermelo::server {

// Thread-safe. Jobs run first in, first out on `threads` workers.
class WorkQueue {
 public:
  // `threads` >= 1 workers (a core::ThreadPool) and room for `queue_capacity` >= 0 jobs waiting
  // beyond those running (smaller values are raised to those bounds).
  WorkQueue(int threads, int queue_capacity);
  // Stops admitting, runs or finishes every admitted job, then joins the workers.
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;
  WorkQueue(WorkQueue&&) = delete;
  WorkQueue& operator=(WorkQueue&&) = delete;

  // Admits the job if fewer than threads + queue_capacity jobs are admitted and not finished;
  // false at once otherwise (the caller answers RESOURCE_EXHAUSTED), and false after
  // StopAdmitting() (the caller answers UNAVAILABLE). The job runs on a worker; it must not
  // throw (one that does is caught, counted in jobs_thrown() and its slot freed).
  bool TrySubmit(std::function<void()> job);
  // TrySubmit in two steps, for a call whose job cannot run yet (its forecast is loading, off the
  // workers): TryReserve admits it now as TrySubmit would, and the slot counts as queued (so
  // WaitIdle waits for it) until SubmitReserved hands over the job, which must then follow exactly
  // once, and is run even after StopAdmitting().
  bool TryReserve();
  void SubmitReserved(std::function<void()> job);
  // Shutdown: no new jobs; admitted ones still run.
  void StopAdmitting();
  bool admitting() const;
  // Blocks until no admitted job is left or the deadline passes; true if drained.
  // time_point::max() waits without a timeout.
  bool WaitIdle(std::chrono::steady_clock::time_point deadline);

  // For core::ParallelFor inside a job: its calling (worker) thread takes items too, so a loop
  // finishes even when every other worker is busy.
  core::ThreadPool* pool() { return &pool_; }
  int threads() const { return threads_; }
  int queue_capacity() const { return queue_capacity_; }
  int running() const;  // jobs started and not finished
  int queued() const;   // jobs admitted and not started (reserved slots included)
  std::uint64_t jobs_thrown() const;

 private:
  void Run(const std::function<void()>& job);

  const int threads_;
  const int queue_capacity_;
  mutable std::mutex mutex_;
  std::condition_variable idle_;
  int queued_ = 0;
  int running_ = 0;
  bool admitting_ = true;
  std::uint64_t jobs_thrown_ = 0;
  core::ThreadPool pool_;  // last: destroyed (drained and joined) before the state above
};

}  // namespace zermelo::server
