// Calls whose forecast is being read hold no worker: the cache reads on its own loader threads
// (ForecastCache::GetAsync) and the call's job is queued when the forecast is ready. With one
// worker, a load held open by the test must not stop a plan on another forecast from finishing;
// the order of events is asserted, never a time (the deadlines are hang guards).
#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "core/forecast/load_forecast.h"
#include "server/forecast_cache.h"
#include "server/forecast_catalog.h"
#include "server/message_limits.h"
#include "server/planner_service.h"
#include "server/server_config.h"
#include "server/work_queue.h"
#include "tests/server/service_fixture.h"
#include "tests/support/test_paths.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::server {
namespace {

namespace fs = std::filesystem;

// A loader that reads the real file but only once the test opens the gate; it tells when a load
// has started.
class GatedLoader {
 public:
  ForecastLoader loader() {
    return [this](const CatalogEntry& entry) {
      {
        const std::lock_guard lock(mutex_);
        ++started_;
      }
      started_cv_.notify_all();
      gate_.wait();
      return core::LoadForecast(entry.path.string());
    };
  }
  // Hang guard only: false if no load started within a minute.
  bool WaitStarted(int n) {
    std::unique_lock lock(mutex_);
    return started_cv_.wait_for(lock, std::chrono::seconds(60), [&] { return started_ >= n; });
  }
  int started() {
    const std::lock_guard lock(mutex_);
    return started_;
  }
  void Open() { open_.set_value(); }

 private:
  std::mutex mutex_;
  std::condition_variable started_cv_;
  int started_ = 0;
  std::promise<void> open_;
  std::shared_future<void> gate_ = open_.get_future().share();
};

class ForecastLoadingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("zermelo_loading_" + std::to_string(std::random_device{}()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    fs::copy_file(test_paths::TestNcDir() + "/forecast_packed.nc", dir_ / "slow.nc");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

TEST_F(ForecastLoadingTest, GetAsyncLoadsOnceOffTheCallersThreadAndAnswersEveryone) {
  GatedLoader gated;
  ForecastCache cache(std::size_t{1} << 30, gated.loader());
  core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir_.string());
  ASSERT_TRUE(catalog.ok());
  core::Result<CatalogEntry> entry = catalog->Resolve("slow", "id");
  ASSERT_TRUE(entry.ok());

  std::mutex mutex;
  std::vector<core::Result<CacheGetResult>> answers;
  std::vector<std::thread::id> threads;
  const auto answer = [&](core::Result<CacheGetResult> got) {
    const std::lock_guard lock(mutex);
    answers.push_back(std::move(got));
    threads.push_back(std::this_thread::get_id());
  };
  cache.GetAsync(*entry, false, answer);  // returns at once: the load runs on a loader thread
  ASSERT_TRUE(gated.WaitStarted(1));
  cache.GetAsync(*entry, false, answer);  // joins the load under way
  cache.GetAsync(*entry, true, answer);   // a reload shares it too
  EXPECT_EQ(cache.waiting(), 2U);
  {
    const std::lock_guard lock(mutex);
    EXPECT_TRUE(answers.empty()) << "answered before the load ended";
  }
  gated.Open();
  for (int i = 0; i < 600; ++i) {  // hang guard: 60 s
    {
      const std::lock_guard lock(mutex);
      if (answers.size() == 3) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const std::lock_guard lock(mutex);
  ASSERT_EQ(answers.size(), 3U);
  for (std::size_t k = 0; k < answers.size(); ++k) {
    ASSERT_TRUE(answers[k].ok()) << answers[k].status().message();
    EXPECT_TRUE(answers[k]->loaded_now);
    EXPECT_EQ(answers[k]->forecast, answers[0]->forecast);
    EXPECT_NE(threads[k], std::this_thread::get_id());
  }
  EXPECT_EQ(cache.loads(), 1U);
  EXPECT_EQ(gated.started(), 1);
  EXPECT_EQ(cache.waiting(), 0U);

  // Loaded now: answered at once, on this thread, with no load.
  bool at_once = false;
  const std::thread::id caller = std::this_thread::get_id();
  cache.GetAsync(*entry, false, [&](core::Result<CacheGetResult> got) {
    at_once = got.ok() && !got->loaded_now && std::this_thread::get_id() == caller;
  });
  EXPECT_TRUE(at_once);
  EXPECT_EQ(cache.loads(), 1U);
}

TEST_F(ForecastLoadingTest, APlanOnAnotherForecastFinishesWhileALoadHoldsTheOnlyWorkersQueue) {
  ServerConfig config;
  config.forecast_dir = dir_.string();
  config.cache_bytes = std::size_t{1} << 30;
  GatedLoader gated;
  WorkQueue queue(1, 4);  // one worker
  ForecastCache cache(config.cache_bytes, gated.loader());
  core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(config.forecast_dir);
  ASSERT_TRUE(catalog.ok());
  PlannerService service(config, std::move(*catalog), &cache, &queue);
  grpc::ServerBuilder builder;
  builder.SetMaxSendMessageSize(static_cast<int>(kMaxSendMessageBytes));
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  std::unique_ptr<v1::Planner::Stub> stub =
      v1::Planner::NewStub(server->InProcessChannel(grpc::ChannelArguments()));

  // 1. A load of "slow" starts and is held open; a sample of it waits for the same load.
  auto load = std::async(std::launch::async, [&] {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(300));
    v1::LoadForecastRequest request;
    request.set_id("slow");
    v1::LoadForecastResponse response;
    return stub->LoadForecast(&context, request, &response);
  });
  ASSERT_TRUE(gated.WaitStarted(1)) << "the load never started";
  auto sample = std::async(std::launch::async, [&] {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(300));
    v1::SampleCurrentsRequest request;
    request.set_forecast_id("slow");
    request.add_points()->mutable_geo()->set_lon_deg(-19.0);
    request.mutable_points(0)->mutable_geo()->set_lat_deg(10.5);
    v1::SampleCurrentsResponse response;
    return stub->SampleCurrents(&context, request, &response);
  });

  // 2. While it is held: no worker is busy, and a plan on the built-in jet finishes. Before the
  //    fix the load ran on the only worker and the plan waited behind it until its deadline.
  EXPECT_EQ(queue.running(), 0) << "a worker waits for the load";
  const test::PlanStream jet = test::Plan(*stub, test::JetP1(), std::chrono::seconds(120));
  ASSERT_TRUE(jet.status.ok()) << jet.status.error_message();
  ASSERT_NE(jet.result(), nullptr);
  EXPECT_EQ(jet.result()->outcome(), v1::OUTCOME_REACHED);
  EXPECT_EQ(load.wait_for(std::chrono::seconds(0)), std::future_status::timeout)
      << "the load ended before the gate opened";
  EXPECT_EQ(sample.wait_for(std::chrono::seconds(0)), std::future_status::timeout);
  EXPECT_EQ(cache.loads(), 0U);

  // 3. The load ends: both calls on "slow" finish, from one read of the file.
  gated.Open();
  const grpc::Status loaded = load.get();
  EXPECT_TRUE(loaded.ok()) << loaded.error_message();
  const grpc::Status sampled = sample.get();
  EXPECT_TRUE(sampled.ok()) << sampled.error_message();
  EXPECT_EQ(cache.loads(), 1U);
  EXPECT_EQ(gated.started(), 1);
  server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
}

}  // namespace
}  // namespace zermelo::server
