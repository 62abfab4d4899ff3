#include "core/common/thread_pool.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

TEST(ThreadPoolTest, ReportsItsSize) {
  const ThreadPool one(1);
  const ThreadPool three(3);
  EXPECT_EQ(one.size(), 1);
  EXPECT_EQ(three.size(), 3);
}

TEST(ThreadPoolTest, RunsEveryTaskOnItsWorkers) {
  std::atomic<int> ran{0};
  std::mutex mutex;
  std::set<std::thread::id> threads;
  {
    ThreadPool pool(3);
    for (int i = 0; i < 500; ++i) {
      pool.Submit([&] {
        ++ran;
        const std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
      });
    }
  }
  EXPECT_EQ(ran.load(), 500);
  EXPECT_EQ(threads.count(std::this_thread::get_id()), 0U);
  EXPECT_LE(threads.size(), 3U);
}

TEST(ThreadPoolTest, DestructionWaitsForQueuedTasks) {
  std::atomic<int> finished{0};
  std::promise<void> open;
  const std::shared_future<void> gate = open.get_future().share();
  {
    ThreadPool pool(2);
    for (int i = 0; i < 8; ++i) {
      pool.Submit([&] {
        gate.wait();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        ++finished;
      });
    }
    EXPECT_EQ(finished.load(), 0);  // none can finish before the gate opens, however fast
    // Opened just before the destructor: 8 tasks of 5 ms on 2 threads are still queued then.
    open.set_value();
  }
  EXPECT_EQ(finished.load(), 8);
}

TEST(ThreadPoolTest, RunsTasksSubmittedFromTasks) {
  std::atomic<int> ran{0};
  std::function<void(int)> chain;  // outlives the pool, whose tasks call it
  {
    ThreadPool pool(2);
    // Each task submits the next: the chain is still growing while the destructor drains.
    chain = [&](int depth) {
      ++ran;
      if (depth < 20) pool.Submit([&chain, depth] { chain(depth + 1); });
    };
    pool.Submit([&] { chain(1); });
  }
  EXPECT_EQ(ran.load(), 20);
}

TEST(ParallelForTest, CallsEveryIndexOnce) {
  ThreadPool pool(3);
  std::vector<std::atomic<int>> calls(100);
  ParallelFor(100, &pool, [&](int i) {
    ++calls[static_cast<std::size_t>(i)];
    return true;
  });
  for (const std::atomic<int>& c : calls) EXPECT_EQ(c.load(), 1);
}

TEST(ParallelForTest, RunsOnTheCallerWithoutAPool) {
  std::vector<std::thread::id> threads;
  ParallelFor(5, nullptr, [&](int /*i*/) {
    threads.push_back(std::this_thread::get_id());
    return true;
  });
  ASSERT_EQ(threads.size(), 5U);
  for (const std::thread::id& id : threads) EXPECT_EQ(id, std::this_thread::get_id());
}

TEST(ParallelForTest, StopsHandingOutIndicesWhenABodyReturnsFalse) {
  std::vector<int> seen;
  ParallelFor(10, nullptr, [&](int i) {
    seen.push_back(i);
    return i < 3;
  });
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3}));
}

TEST(ParallelForTest, FinishesWhenEveryWorkerIsBusy) {
  ThreadPool pool(1);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  pool.Submit([released] { released.wait(); });  // the only worker is blocked
  int sum = 0;
  ParallelFor(10, &pool, [&](int i) {
    sum += i;  // only the caller can be running: no race
    return true;
  });
  EXPECT_EQ(sum, 45);
  release.set_value();
}

TEST(ParallelForTest, FinishesWhenCalledFromAPoolTask) {
  ThreadPool pool(1);
  std::promise<int> done;
  pool.Submit([&] {
    std::atomic<int> sum{0};
    ParallelFor(10, &pool, [&](int i) {
      sum += i;
      return true;
    });
    done.set_value(sum.load());
  });
  std::future<int> result = done.get_future();
  ASSERT_EQ(result.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_EQ(result.get(), 45);
}

}  // namespace
}  // namespace zermelo::core
