#include "server/work_queue.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <future>
#include <latch>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/thread_pool.h"

namespace zermelo::server {
namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point Generous() {
  return Clock::now() + std::chrono::minutes(1);
}

TEST(WorkQueueTest, AdmitsThreadsPlusCapacityAndRefusesTheRest) {
  WorkQueue queue(/*threads=*/1, /*queue_capacity=*/1);
  EXPECT_EQ(queue.threads(), 1);
  EXPECT_EQ(queue.queue_capacity(), 1);
  std::latch started(1);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> ran{0};
  ASSERT_TRUE(queue.TrySubmit([&] {
    started.count_down();
    released.wait();
    ++ran;
  }));
  started.wait();
  EXPECT_TRUE(queue.TrySubmit([&] { ++ran; }));   // waits for the worker
  EXPECT_FALSE(queue.TrySubmit([&] { ++ran; }));  // full: refused at once
  EXPECT_EQ(queue.running(), 1);
  EXPECT_EQ(queue.queued(), 1);

  release.set_value();
  ASSERT_TRUE(queue.WaitIdle(Generous()));
  EXPECT_EQ(ran.load(), 2);  // the refused job never ran
  EXPECT_EQ(queue.running(), 0);
  EXPECT_EQ(queue.queued(), 0);

  // Finished jobs free their slots: two more are admitted.
  EXPECT_TRUE(queue.TrySubmit([&] { ++ran; }));
  EXPECT_TRUE(queue.TrySubmit([&] { ++ran; }));
  ASSERT_TRUE(queue.WaitIdle(Generous()));
  EXPECT_EQ(ran.load(), 4);
}

TEST(WorkQueueTest, ZeroCapacityAdmitsOnlyWhatCanRun) {
  WorkQueue queue(2, 0);
  std::latch started(2);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(queue.TrySubmit([&] {
      started.count_down();
      released.wait();
    }));
  }
  started.wait();
  EXPECT_FALSE(queue.TrySubmit([] {}));
  release.set_value();
  EXPECT_TRUE(queue.WaitIdle(Generous()));
}

TEST(WorkQueueTest, WaitIdleGivesUpAtTheDeadline) {
  WorkQueue queue(1, 0);
  std::latch started(1);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  ASSERT_TRUE(queue.TrySubmit([&] {
    started.count_down();
    released.wait();
  }));
  started.wait();
  // The job cannot finish before it is released, so this must time out.
  EXPECT_FALSE(queue.WaitIdle(Clock::now() + std::chrono::milliseconds(20)));
  release.set_value();
  EXPECT_TRUE(queue.WaitIdle(Clock::time_point::max()));
}

TEST(WorkQueueTest, StopAdmittingRefusesNewJobsButRunsAdmittedOnes) {
  std::atomic<int> ran{0};
  {
    // Declared before the queue: the queue's destructor runs the jobs that use them.
    std::latch started(1);
    std::promise<void> release;
    std::shared_future<void> released = release.get_future().share();
    WorkQueue queue(1, 3);
    ASSERT_TRUE(queue.TrySubmit([&] {
      started.count_down();
      released.wait();
      ++ran;
    }));
    started.wait();
    ASSERT_TRUE(queue.TrySubmit([&] { ++ran; }));
    ASSERT_TRUE(queue.TrySubmit([&] { ++ran; }));
    queue.StopAdmitting();
    EXPECT_FALSE(queue.admitting());
    EXPECT_FALSE(queue.TrySubmit([&] { ++ran; }));
    EXPECT_EQ(queue.queued(), 2);
    release.set_value();
    // The destructor runs the two queued jobs before it returns.
  }
  EXPECT_EQ(ran.load(), 3);
}

// A departure job spreads its samples with ParallelFor over the queue's own pool. With one worker
// (the one running the job) no helper can start, yet the loop finishes: the caller does the work.
TEST(WorkQueueTest, ParallelForInsideAJobFinishesOnASingleWorker) {
  WorkQueue queue(1, 1);
  constexpr int kCount = 200;
  std::vector<int> done(kCount, 0);
  std::promise<std::int64_t> total;
  std::future<std::int64_t> result = total.get_future();
  ASSERT_TRUE(queue.TrySubmit([&] {
    core::ParallelFor(kCount, queue.pool(), [&](int i) {
      done[static_cast<std::size_t>(i)] += 1;
      return true;
    });
    std::int64_t sum = 0;
    for (const int d : done) sum += d;
    total.set_value(sum);
  }));
  ASSERT_EQ(result.wait_for(std::chrono::minutes(1)), std::future_status::ready)
      << "ParallelFor inside a job never finished";
  EXPECT_EQ(result.get(), kCount);  // every index exactly once
  EXPECT_TRUE(queue.WaitIdle(Generous()));
}

// The same with every other worker busy.
TEST(WorkQueueTest, ParallelForInsideAJobFinishesWhileOtherWorkersAreBusy) {
  WorkQueue queue(2, 2);
  std::latch started(1);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  ASSERT_TRUE(queue.TrySubmit([&] {
    started.count_down();
    released.wait();
  }));
  started.wait();
  std::atomic<int> items{0};
  std::promise<void> finished;
  std::future<void> loop_done = finished.get_future();
  ASSERT_TRUE(queue.TrySubmit([&] {
    core::ParallelFor(50, queue.pool(), [&](int) {
      ++items;
      return true;
    });
    finished.set_value();
  }));
  const bool ok = loop_done.wait_for(std::chrono::minutes(1)) == std::future_status::ready;
  release.set_value();
  ASSERT_TRUE(ok) << "ParallelFor waited for a busy worker";
  EXPECT_EQ(items.load(), 50);
  EXPECT_TRUE(queue.WaitIdle(Generous()));
}

TEST(WorkQueueTest, AThrowingJobIsCountedAndFreesItsSlot) {
  WorkQueue queue(1, 0);
  ASSERT_TRUE(queue.TrySubmit([] { throw std::runtime_error("bug"); }));
  ASSERT_TRUE(queue.WaitIdle(Generous()));
  EXPECT_EQ(queue.jobs_thrown(), 1U);
  std::atomic<bool> ran{false};
  EXPECT_TRUE(queue.TrySubmit([&] { ran = true; }));
  ASSERT_TRUE(queue.WaitIdle(Generous()));
  EXPECT_TRUE(ran.load());
}

// A call waiting for its forecast holds a reserved slot: admitted, counted as queued, waited for
// by WaitIdle, and its job still runs when handed over after StopAdmitting.
TEST(WorkQueueTest, AReservedSlotCountsUntilItsJobRunsEvenAfterStopAdmitting) {
  WorkQueue queue(1, 1);
  ASSERT_TRUE(queue.TryReserve());
  ASSERT_TRUE(queue.TryReserve());
  EXPECT_FALSE(queue.TryReserve());
  EXPECT_FALSE(queue.TrySubmit([] {}));
  EXPECT_EQ(queue.queued(), 2);
  EXPECT_EQ(queue.running(), 0);
  EXPECT_FALSE(queue.WaitIdle(std::chrono::steady_clock::now()));
  queue.StopAdmitting();
  std::atomic<int> ran{0};
  queue.SubmitReserved([&] { ++ran; });
  queue.SubmitReserved([&] { ++ran; });
  ASSERT_TRUE(queue.WaitIdle(Generous()));
  EXPECT_EQ(ran.load(), 2);
  EXPECT_EQ(queue.queued(), 0);
}

TEST(WorkQueueTest, ClampsBadSizes) {
  const WorkQueue queue(0, -3);
  EXPECT_EQ(queue.threads(), 1);
  EXPECT_EQ(queue.queue_capacity(), 0);
}

}  // namespace
}  // namespace zermelo::server
