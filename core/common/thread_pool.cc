#include "core/common/thread_pool.h"

#include <algorithm>
#include <cassert>
#include <memory>
#include <utility>

namespace zermelo::core {

ThreadPool::ThreadPool(int threads) {
  assert(threads >= 1 && "ThreadPool needs at least one thread");
  workers_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::Submit(std::function<void()> task) {
  {
    const std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  wake_.notify_one();
}

void ThreadPool::WorkerLoop() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
      // Drain before leaving: a worker exits only when stopping and nothing is queued, so tasks
      // submitted by tasks during destruction still run.
      if (tasks_.empty()) return;
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    task();
  }
}

namespace {

// Shared by the caller and the pool tasks of one ParallelFor; tasks that start after the loop
// ended keep it alive through their shared_ptr and see that nothing is left.
struct LoopState {
  std::mutex mutex;
  std::condition_variable finished;
  int next = 0;
  int count = 0;
  int running = 0;
  bool halted = false;
  const std::function<bool(int)>* body = nullptr;  // valid while the caller waits
};

void TakeItems(LoopState& state) {
  std::unique_lock lock(state.mutex);
  while (!state.halted && state.next < state.count) {
    const int index = state.next++;
    ++state.running;
    lock.unlock();
    const bool go_on = (*state.body)(index);
    lock.lock();
    --state.running;
    if (!go_on) state.halted = true;
  }
  if (state.running == 0) state.finished.notify_all();
}

}  // namespace

void ParallelFor(int count, ThreadPool* pool, const std::function<bool(int)>& body) {
  if (count <= 0) return;
  auto state = std::make_shared<LoopState>();
  state->count = count;
  state->body = &body;
  if (pool != nullptr) {
    const int helpers = std::min(pool->size(), count - 1);
    for (int i = 0; i < helpers; ++i) pool->Submit([state] { TakeItems(*state); });
  }
  TakeItems(*state);
  std::unique_lock lock(state->mutex);
  state->finished.wait(
      lock, [&] { return state->running == 0 && (state->halted || state->next >= state->count); });
}

}  // namespace zermelo::core
