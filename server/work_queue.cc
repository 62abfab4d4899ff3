#include "server/work_queue.h"

#include <algorithm>
#include <utility>

namespace zermelo::server {

WorkQueue::WorkQueue(int threads, int queue_capacity)
    : threads_(std::max(threads, 1)),
      queue_capacity_(std::max(queue_capacity, 0)),
      pool_(threads_) {}

WorkQueue::~WorkQueue() {
  StopAdmitting();
  // pool_'s destructor (it is the last member, so it runs first) runs what is queued and joins.
}

bool WorkQueue::TrySubmit(std::function<void()> job) {
  if (!TryReserve()) return false;
  SubmitReserved(std::move(job));
  return true;
}

bool WorkQueue::TryReserve() {
  const std::lock_guard lock(mutex_);
  if (!admitting_ || queued_ + running_ >= threads_ + queue_capacity_) return false;
  ++queued_;
  return true;
}

void WorkQueue::SubmitReserved(std::function<void()> job) {
  pool_.Submit([this, job = std::move(job)] { Run(job); });
}

void WorkQueue::Run(const std::function<void()>& job) {
  {
    const std::lock_guard lock(mutex_);
    --queued_;
    ++running_;
  }
  bool threw = false;
  try {
    job();
  } catch (...) {
    threw = true;
  }
  bool idle = false;
  {
    const std::lock_guard lock(mutex_);
    --running_;
    if (threw) ++jobs_thrown_;
    idle = running_ == 0 && queued_ == 0;
  }
  if (idle) idle_.notify_all();
}

void WorkQueue::StopAdmitting() {
  const std::lock_guard lock(mutex_);
  admitting_ = false;
}

bool WorkQueue::admitting() const {
  const std::lock_guard lock(mutex_);
  return admitting_;
}

bool WorkQueue::WaitIdle(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  const auto drained = [this] { return running_ == 0 && queued_ == 0; };
  if (deadline == std::chrono::steady_clock::time_point::max()) {
    idle_.wait(lock, drained);
    return true;
  }
  return idle_.wait_until(lock, deadline, drained);
}

int WorkQueue::running() const {
  const std::lock_guard lock(mutex_);
  return running_;
}

int WorkQueue::queued() const {
  const std::lock_guard lock(mutex_);
  return queued_;
}

std::uint64_t WorkQueue::jobs_thrown() const {
  const std::lock_guard lock(mutex_);
  return jobs_thrown_;
}

}  // namespace zermelo::server
