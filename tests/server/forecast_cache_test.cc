#include "server/forecast_cache.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <iostream>
#include <latch>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/forecast/forecast_data.h"
#include "server/forecast_catalog.h"
#include "tests/support/test_paths.h"

namespace zermelo::server {
namespace {

using core::StatusCode;

// A grid whose u_mps holds `floats` values, so BytesHeld grows with it.
core::ForecastGrid MakeGrid(std::size_t floats) {
  auto data = std::make_shared<core::ForecastData>();
  data->u_mps.assign(floats, 0.5F);
  return std::shared_ptr<const core::ForecastData>(std::move(data));
}

std::size_t BytesOf(std::size_t floats) {
  return core::BytesHeld(MakeGrid(floats));
}

CatalogEntry Entry(const std::string& id) {
  return {id, id + ".nc", "/nowhere/" + id + ".nc"};
}

// A fake loader: every id is a grid of kFloats floats unless `sizes` says otherwise; counts calls.
constexpr std::size_t kFloats = 1000;

class FakeLoader {
 public:
  ForecastLoader loader() {
    return [this](const CatalogEntry& entry) -> core::Result<core::ForecastGrid> {
      std::size_t floats = kFloats;
      {
        const std::lock_guard lock(mutex_);
        ++calls_[entry.id];
        if (const auto it = sizes_.find(entry.id); it != sizes_.end()) floats = it->second;
      }
      return MakeGrid(floats);
    };
  }
  void SetSize(const std::string& id, std::size_t floats) {
    const std::lock_guard lock(mutex_);
    sizes_[id] = floats;
  }
  int calls(const std::string& id) {
    const std::lock_guard lock(mutex_);
    return calls_[id];
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::size_t> sizes_;
  std::map<std::string, int> calls_;
};

// Polls `done` (a condition on the cache's own counters) until it holds, for at most a minute.
template <typename Condition>
bool WaitFor(Condition done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (!done()) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// Gets `id` without holding it afterwards (the request is over) and returns what was evicted for
// it; fails the test when the Get fails.
std::vector<std::string> GetAndRelease(ForecastCache& cache, const std::string& id) {
  const core::Result<CacheGetResult> result = cache.Get(Entry(id));
  EXPECT_TRUE(result.ok()) << id << ": " << result.status().ToString();
  return result.ok() ? result->evicted : std::vector<std::string>{};
}

std::vector<std::string> LoadedIds(const ForecastCache& cache) {
  std::vector<std::string> ids;
  for (const auto& forecast : cache.Loaded()) ids.push_back(forecast->id);
  return ids;
}

TEST(ForecastCacheTest, LoadsOnceThenServesFromMemory) {
  FakeLoader fake;
  ForecastCache cache(10 * BytesOf(kFloats), fake.loader());
  const core::Result<CacheGetResult> first = cache.Get(Entry("a"));
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  EXPECT_TRUE(first->loaded_now);
  EXPECT_EQ(first->forecast->id, "a");
  EXPECT_EQ(first->forecast->file_name, "a.nc");
  EXPECT_EQ(first->forecast->bytes, BytesOf(kFloats));
  EXPECT_GE(first->forecast->load_s, 0.0);
  const core::Result<CacheGetResult> second = cache.Get(Entry("a"));
  ASSERT_TRUE(second.ok());
  EXPECT_FALSE(second->loaded_now);
  EXPECT_EQ(second->forecast, first->forecast);
  EXPECT_EQ(cache.loads(), 1U);
  EXPECT_EQ(cache.bytes_used(), BytesOf(kFloats));
  EXPECT_EQ(cache.Find("a"), first->forecast);
  EXPECT_EQ(cache.Find("b"), nullptr);
  EXPECT_EQ(cache.loads(), 1U);  // Find never loads
}

// N threads released together ask for one id while its load is held open until all N - 1 others
// are waiting on it: exactly one read, one shared pointer.
TEST(ForecastCacheTest, ConcurrentGetsOfOneIdLoadOnce) {
  constexpr int kThreads = 8;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> calls{0};
  ForecastCache cache(10 * BytesOf(kFloats), [&](const CatalogEntry&) {
    ++calls;
    released.wait();
    return core::Result<core::ForecastGrid>(MakeGrid(kFloats));
  });
  std::latch start(kThreads);
  std::vector<std::shared_ptr<const CachedForecast>> got(kThreads);
  std::vector<bool> loaded_now(kThreads);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      start.arrive_and_wait();
      const core::Result<CacheGetResult> result = cache.Get(Entry("shared"));
      if (result.ok()) {
        got[static_cast<std::size_t>(i)] = result->forecast;
        loaded_now[static_cast<std::size_t>(i)] = result->loaded_now;
      }
    });
  }
  const bool all_waiting = WaitFor([&] { return cache.waiting() == kThreads - 1; });
  release.set_value();
  for (std::thread& thread : threads) thread.join();
  ASSERT_TRUE(all_waiting) << "only " << cache.waiting() << " Get()s waited for the load";
  EXPECT_EQ(calls.load(), 1);
  EXPECT_EQ(cache.loads(), 1U);
  ASSERT_NE(got[0], nullptr);
  for (int i = 0; i < kThreads; ++i) {
    EXPECT_EQ(got[static_cast<std::size_t>(i)], got[0]) << "thread " << i;
    EXPECT_TRUE(loaded_now[static_cast<std::size_t>(i)]) << "thread " << i;
  }
}

TEST(ForecastCacheTest, FailedLoadReachesEveryWaiterAndIsRetriedNextTime) {
  constexpr int kThreads = 4;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> calls{0};
  ForecastCache cache(10 * BytesOf(kFloats),
                      [&](const CatalogEntry& entry) -> core::Result<core::ForecastGrid> {
                        if (++calls == 1) {
                          released.wait();
                          return core::InvalidArgument(entry.path.string() + ": not netCDF");
                        }
                        return MakeGrid(kFloats);
                      });
  std::latch start(kThreads);
  std::vector<core::Status> statuses(kThreads);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      start.arrive_and_wait();
      const core::Result<CacheGetResult> result = cache.Get(Entry("bad"));
      statuses[static_cast<std::size_t>(i)] = result.ok() ? core::OkStatus() : result.status();
    });
  }
  const bool all_waiting = WaitFor([&] { return cache.waiting() == kThreads - 1; });
  release.set_value();
  for (std::thread& thread : threads) thread.join();
  ASSERT_TRUE(all_waiting);
  EXPECT_EQ(calls.load(), 1);
  for (const core::Status& status : statuses) {
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(status.message(), "/nowhere/bad.nc: not netCDF");
  }
  EXPECT_EQ(cache.Find("bad"), nullptr);
  EXPECT_EQ(cache.bytes_used(), 0U);
  // Not kept: the next Get reads the file again, and this time it loads.
  const core::Result<CacheGetResult> retry = cache.Get(Entry("bad"));
  ASSERT_TRUE(retry.ok()) << retry.status().ToString();
  EXPECT_EQ(calls.load(), 2);
  EXPECT_EQ(cache.loads(), 2U);
}

TEST(ForecastCacheTest, ThrowingLoaderIsInternalNotAHang) {
  ForecastCache cache(10 * BytesOf(kFloats),
                      [](const CatalogEntry&) -> core::Result<core::ForecastGrid> {
                        throw std::runtime_error("boom");
                      });
  const core::Result<CacheGetResult> result = cache.Get(Entry("x"));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInternal);
  EXPECT_NE(result.status().message().find("boom"), std::string::npos);
}

TEST(ForecastCacheTest, EvictsLeastRecentlyUsedFirst) {
  FakeLoader fake;
  ForecastCache cache(3 * BytesOf(kFloats), fake.loader());
  for (const char* id : {"a", "b", "c"}) EXPECT_TRUE(GetAndRelease(cache, id).empty());
  EXPECT_EQ(LoadedIds(cache), (std::vector<std::string>{"c", "b", "a"}));
  ASSERT_NE(cache.Find("a"), nullptr);  // a is now the most recent
  EXPECT_EQ(LoadedIds(cache), (std::vector<std::string>{"a", "c", "b"}));

  EXPECT_EQ(GetAndRelease(cache, "d"), std::vector<std::string>{"b"});
  EXPECT_TRUE(GetAndRelease(cache, "c").empty());  // c is used again, so a is the oldest now
  EXPECT_EQ(GetAndRelease(cache, "e"), std::vector<std::string>{"a"});
  EXPECT_EQ(LoadedIds(cache), (std::vector<std::string>{"e", "c", "d"}));
  EXPECT_EQ(cache.bytes_used(), 3 * BytesOf(kFloats));
  EXPECT_EQ(cache.loads(), 5U);

  // A bigger one evicts as many as it needs, oldest first.
  fake.SetSize("big", 2 * kFloats);
  EXPECT_EQ(GetAndRelease(cache, "big"), (std::vector<std::string>{"d", "c"}));
  EXPECT_EQ(LoadedIds(cache), (std::vector<std::string>{"big", "e"}));
  EXPECT_LE(cache.bytes_used(), cache.byte_limit());
}

TEST(ForecastCacheTest, NeverEvictsAForecastInUse) {
  FakeLoader fake;
  ForecastCache cache(2 * BytesOf(kFloats), fake.loader());
  std::shared_ptr<const CachedForecast> held_a = cache.Get(Entry("a"))->forecast;  // in use
  EXPECT_TRUE(GetAndRelease(cache, "b").empty());                                  // not in use
  // a is the least recently used, but held: b goes.
  EXPECT_EQ(GetAndRelease(cache, "c"), std::vector<std::string>{"b"});
  const std::shared_ptr<const CachedForecast> held_c = cache.Find("c");
  ASSERT_NE(held_c, nullptr);

  // Both a and c held: d cannot fit and is not kept; nothing is evicted for it.
  {
    const core::Result<CacheGetResult> d = cache.Get(Entry("d"));
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.status().code(), StatusCode::kResourceExhausted);
    const std::string& message = d.status().message();
    std::cout << "message: " << message << "\n";
    EXPECT_NE(message.find("'d' needs " + DescribeBytes(BytesOf(kFloats))), std::string::npos);
    EXPECT_NE(message.find("limit is " + DescribeBytes(cache.byte_limit())), std::string::npos);
    EXPECT_NE(
        message.find(DescribeBytes(2 * BytesOf(kFloats)) + " is held by forecasts in use (a, c)"),
        std::string::npos);
  }
  EXPECT_EQ(cache.Find("d"), nullptr);
  EXPECT_EQ(LoadedIds(cache), (std::vector<std::string>{"c", "a"}));

  // Once a's request is done, a can go.
  held_a.reset();
  EXPECT_EQ(GetAndRelease(cache, "d"), std::vector<std::string>{"a"});
  EXPECT_EQ(held_c->id, "c");
  EXPECT_EQ(LoadedIds(cache), (std::vector<std::string>{"d", "c"}));
}

TEST(ForecastCacheTest, TooBigForTheLimitIsResourceExhaustedAndEvictsNothing) {
  FakeLoader fake;
  fake.SetSize("huge", 10 * kFloats);
  ForecastCache cache(3 * BytesOf(kFloats), fake.loader());
  ASSERT_TRUE(cache.Get(Entry("a")).ok());
  const core::Result<CacheGetResult> huge = cache.Get(Entry("huge"));
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(huge.status().message().find("'huge' needs"), std::string::npos);
  EXPECT_NE(huge.status().message().find(std::to_string(BytesOf(10 * kFloats)) + " bytes"),
            std::string::npos);
  EXPECT_EQ(LoadedIds(cache), std::vector<std::string>{"a"});
  EXPECT_EQ(cache.bytes_used(), BytesOf(kFloats));
}

TEST(ForecastCacheTest, ReloadReplacesTheEntryButHoldersKeepTheOldCopy) {
  FakeLoader fake;
  ForecastCache cache(3 * BytesOf(kFloats), fake.loader());
  std::shared_ptr<const CachedForecast> old_copy;
  {
    const core::Result<CacheGetResult> first = cache.Get(Entry("a"));
    ASSERT_TRUE(first.ok());
    old_copy = first->forecast;  // a request under way
  }
  const std::weak_ptr<const CachedForecast> watch = old_copy;
  fake.SetSize("a", 2 * kFloats);  // the file changed on disk

  const core::Result<CacheGetResult> reloaded = cache.Get(Entry("a"), /*reload=*/true);
  ASSERT_TRUE(reloaded.ok());
  EXPECT_TRUE(reloaded->loaded_now);
  EXPECT_NE(reloaded->forecast, old_copy);
  EXPECT_EQ(fake.calls("a"), 2);
  EXPECT_EQ(cache.Find("a"), reloaded->forecast);
  // Both copies are in memory while the request holds the old one.
  EXPECT_EQ(cache.bytes_used(), BytesOf(kFloats) + BytesOf(2 * kFloats));
  // The old copy is intact for the request that holds it...
  const auto& old_data = std::get<std::shared_ptr<const core::ForecastData>>(old_copy->grid);
  EXPECT_EQ(old_data->u_mps.size(), kFloats);
  EXPECT_EQ(old_copy->bytes, BytesOf(kFloats));
  // ...and the cache keeps no reference to it: it is freed when that request lets go, and its
  // bytes with it.
  old_copy.reset();
  EXPECT_TRUE(watch.expired());
  EXPECT_EQ(cache.bytes_used(), BytesOf(2 * kFloats));
}

TEST(ForecastCacheTest, LoadedForecastsDoNotWaitForAnotherFilesLoad) {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::latch slow_started(1);
  ForecastCache cache(10 * BytesOf(kFloats), [&](const CatalogEntry& entry) {
    if (entry.id == "slow") {
      slow_started.count_down();
      released.wait();
    }
    return core::Result<core::ForecastGrid>(MakeGrid(kFloats));
  });
  ASSERT_TRUE(cache.Get(Entry("ready")).ok());
  std::thread slow([&] { (void)cache.Get(Entry("slow")); });
  slow_started.wait();
  // While "slow" is being read (holding the load mutex), "ready" is served.
  auto ready = std::async(std::launch::async, [&] { return cache.Get(Entry("ready")); });
  const bool served = ready.wait_for(std::chrono::seconds(30)) == std::future_status::ready;
  release.set_value();
  slow.join();
  ASSERT_TRUE(served) << "Get of a loaded forecast waited for another file's load";
  const core::Result<CacheGetResult> result = ready.get();
  ASSERT_TRUE(result.ok());
  EXPECT_FALSE(result->loaded_now);
  EXPECT_EQ(cache.loads(), 2U);
}

// Load errors reach clients: they name the file by its name in the catalog, never by the
// server's path to it.
TEST(ForecastCacheTest, LoadErrorsNameTheFileNotTheServerPath) {
  ForecastCache cache(std::size_t{1} << 20);
  const core::Status missing = cache.Get(Entry("gone")).status();
  EXPECT_EQ(missing.code(), StatusCode::kNotFound);
  EXPECT_EQ(missing.message(), "gone.nc: forecast file not found");
  const std::string truncated = test_paths::TestNcDir() + "/forecast_truncated.nc";
  const core::Status bad =
      cache.Get({"forecast_truncated", "forecast_truncated.nc", truncated}).status();
  EXPECT_EQ(bad.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(bad.message().starts_with("forecast_truncated.nc: ")) << bad.message();
  EXPECT_EQ(bad.message().find(test_paths::TestNcDir()), std::string::npos) << bad.message();
}

// The default loader passes the cache bound to the reader, which refuses a grid that can never
// fit from its header (before, the 20000 x 4000 grid was read in full, then refused by Admit).
TEST(ForecastCacheTest, RefusesAGridLargerThanTheBoundFromItsHeader) {
  ForecastCache cache(std::size_t{64} << 20);
  const std::string path = test_paths::TestNcDir() + "/forecast_huge_grid.nc";
  const core::Status status = cache.Get({"huge", "huge.nc", path}).status();
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(status.message().starts_with("huge.nc: its grid (1 times x 1 levels x 20000 x 4000"))
      << status.message();
  EXPECT_NE(status.message().find("refused before reading it"), std::string::npos);
  EXPECT_EQ(cache.bytes_used(), 0U);
}

// One cache-wide load lock made a slow read of one file stall the first use of every other
// forecast. A gated loader holds "slow" mid-read; "other", not loaded yet, must load meanwhile.
// (Before, this Get blocked on the load lock until the gate opened: the watchdog fails it.)
TEST(ForecastCacheTest, LoadOfOneForecastDoesNotWaitForAnotherOnesLoad) {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::latch slow_started(1);
  ForecastCache cache(10 * BytesOf(kFloats), [&](const CatalogEntry& entry) {
    if (entry.id == "slow") {
      slow_started.count_down();
      released.wait();
    }
    return core::Result<core::ForecastGrid>(MakeGrid(kFloats));
  });
  std::thread slow([&] { (void)cache.Get(Entry("slow")); });
  slow_started.wait();
  auto other = std::async(std::launch::async, [&] { return cache.Get(Entry("other")); });
  // A watchdog, not a timing: the load of "other" waits on nothing once the fix is in.
  const bool loaded = other.wait_for(std::chrono::seconds(60)) == std::future_status::ready;
  EXPECT_EQ(cache.waiting(), 0U);  // nobody queued behind the slow load
  release.set_value();
  slow.join();
  ASSERT_TRUE(loaded) << "the load of 'other' waited for the load of 'slow'";
  const core::Result<CacheGetResult> result = other.get();
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_TRUE(result->loaded_now);
  EXPECT_EQ(cache.loads(), 2U);
}

TEST(ForecastCacheTest, LoadsARealForecastFile) {
  const std::filesystem::path dir = test_paths::SharedDataDir() + "/ocean";
  if (!std::filesystem::exists(dir / "wa_RTOFS_global.nc")) {
    GTEST_SKIP() << "shared ocean data not found at " << dir << " (see DESIGN.md)";
  }
  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir);
  ASSERT_TRUE(catalog.ok()) << catalog.status().ToString();
  const core::Result<CatalogEntry> entry = catalog->Resolve("wa_RTOFS_global", "id");
  ASSERT_TRUE(entry.ok()) << entry.status().ToString();
  ForecastCache cache(std::size_t{1} << 30);
  const core::Result<CacheGetResult> result = cache.Get(*entry);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  const CachedForecast& forecast = *result->forecast;
  std::cout << forecast.file_name << ": " << forecast.bytes << " bytes, loaded in "
            << forecast.load_s * 1000.0 << " ms\n";
  EXPECT_EQ(forecast.id, "wa_RTOFS_global");
  EXPECT_EQ(forecast.bytes, core::BytesHeld(forecast.grid));
  EXPECT_GT(forecast.bytes, 0U);
  EXPECT_FALSE(core::TimeSteps(forecast.grid).empty());
  EXPECT_EQ(cache.bytes_used(), forecast.bytes);
}

}  // namespace
}  // namespace zermelo::server
