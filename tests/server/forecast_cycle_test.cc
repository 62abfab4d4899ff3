// A forecast file replaced on disk by a new cycle, end to end through the service: the plan under
// way keeps the copy it started with, the next one reads the new file, ListForecasts shows the
// new cycle, and the cache's bytes come back when the old copy's last user ends.
#include <chrono>
#include <filesystem>
#include <future>
#include <map>
#include <string>
#include <thread>

#include <google/protobuf/util/message_differencer.h>
#include <google/protobuf/util/time_util.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/server/service_fixture.h"
#include "tests/server/temp_dir.h"

namespace zermelo::server {
namespace {

namespace fs = std::filesystem;
using google::protobuf::util::MessageDifferencer;
using google::protobuf::util::TimeUtil;

// Nordland coast, inside both MET Norway files (Nordic-4km and Arctic-20km).
v1::MissionRequest NordlandMission(const std::string& forecast_id) {
  v1::MissionRequest m;
  m.set_forecast_id(forecast_id);
  m.mutable_start()->mutable_geo()->set_lon_deg(13.2);
  m.mutable_start()->mutable_geo()->set_lat_deg(67.3);
  auto* goal = m.add_goals()->mutable_geo();
  goal->set_lon_deg(13.6);
  goal->set_lat_deg(67.6);
  *m.mutable_depart()->mutable_utc() = TimeUtil::SecondsToTimestamp(1454414400);  // 02-02T12Z
  m.set_speed_mps(0.3);
  m.set_grid_spacing_m(4000);
  return m;
}

std::uint64_t Inode(const fs::path& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 ? static_cast<std::uint64_t>(info.st_ino) : 0;
}

std::map<std::string, v1::Forecast> List(v1::Planner::Stub& stub, std::uint64_t* bytes_used) {
  grpc::ClientContext context;
  v1::ListForecastsResponse response;
  EXPECT_TRUE(stub.ListForecasts(&context, v1::ListForecastsRequest(), &response).ok());
  std::map<std::string, v1::Forecast> by_id;
  for (const v1::Forecast& f : response.forecasts()) by_id[f.id()] = f;
  *bytes_used = response.cache_bytes_used();
  return by_id;
}

// The route itself: waypoints (positions and times) and legs, not which file or copy it came from.
bool SameRoute(const v1::Plan& a, const v1::Plan& b) {
  if (a.waypoints_size() != b.waypoints_size() || a.legs_size() != b.legs_size()) return false;
  for (int k = 0; k < a.waypoints_size(); ++k) {
    if (!MessageDifferencer::Equals(a.waypoints(k), b.waypoints(k))) return false;
  }
  return MessageDifferencer::Equals(a.arrival(), b.arrival());
}

TEST(ForecastCycleTest, ARunningPlanKeepsItsCopyAndTheNextPlanReadsTheNewCycle) {
  const fs::path nordic = fs::path(test::kOceanDir) / "Nordic_subset.nc";
  const fs::path arctic = fs::path(test::kOceanDir) / "Arctic20_1to5Feb_2016.nc";
  if (!fs::exists(nordic) || !fs::exists(arctic)) GTEST_SKIP() << "no shared ocean data";
  const test_util::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  fs::copy_file(nordic, dir.path() / "cycle.nc");
  fs::copy_file(nordic, dir.path() / "old_cycle.nc");  // the old file, kept, for comparison
  const std::uint64_t old_inode = Inode(dir.path() / "cycle.nc");

  ServerConfig config = test::InProcessServer::DefaultConfig();
  config.forecast_dir = dir.path().string();
  test::InProcessServer server(config, /*threads=*/1);

  const test::PlanStream on_old = test::Plan(server.stub(), NordlandMission("old_cycle"));
  ASSERT_TRUE(on_old.status.ok()) << on_old.status.error_message();
  ASSERT_NE(on_old.result(), nullptr);

  // The one worker is held, so the plan on "cycle" has its forecast (loaded, held by the queued
  // job) but has not run when the file is replaced.
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  ASSERT_TRUE(server.queue().TrySubmit([released] { released.wait(); }));
  auto running = std::async(std::launch::async,
                            [&] { return test::Plan(server.stub(), NordlandMission("cycle")); });
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (true) {
    const std::shared_ptr<const CachedForecast> held = server.cache().Find("cycle");
    // The cache's entry, this copy and the queued plan's.
    if (held != nullptr && held.use_count() >= 3) break;
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "the plan never got its forecast";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::uint64_t bytes_before = 0;
  const std::uint64_t old_copy_bytes =
      List(server.stub(), &bytes_before)["cycle"].bytes_in_memory();
  ASSERT_GT(old_copy_bytes, 0U);

  // The new cycle arrives as pilots' scripts deliver it: written beside, renamed over.
  fs::copy_file(arctic, dir.path() / "cycle.nc.part");
  fs::rename(dir.path() / "cycle.nc.part", dir.path() / "cycle.nc");
  const std::uint64_t new_inode = Inode(dir.path() / "cycle.nc");
  ASSERT_NE(new_inode, old_inode);
  std::uint64_t bytes_used = 0;
  {
    // Not yet read again: listed as the directory's file, not as the stale copy.
    const v1::Forecast listed = List(server.stub(), &bytes_used)["cycle"];
    EXPECT_FALSE(listed.loaded());
    EXPECT_FALSE(listed.has_cycle());
  }

  release.set_value();
  const test::PlanStream during = running.get();
  ASSERT_TRUE(during.status.ok()) << during.status.error_message();
  ASSERT_NE(during.result(), nullptr);
  const v1::Plan& during_plan = during.result()->plan();
  EXPECT_TRUE(SameRoute(during_plan, on_old.result()->plan()));
  EXPECT_EQ(during_plan.forecast_cycle().file().inode(), old_inode);
  EXPECT_EQ(during_plan.forecast_cycle().source(), v1::REFERENCE_TIME_SOURCE_UNSPECIFIED);

  // The next plan reads the new file: MET Norway's Arctic-20km run of 2016-02-01T12Z.
  const test::PlanStream next = test::Plan(server.stub(), NordlandMission("cycle"));
  ASSERT_TRUE(next.status.ok()) << next.status.error_message();
  ASSERT_NE(next.result(), nullptr);
  const v1::ForecastCycle& cycle = next.result()->plan().forecast_cycle();
  EXPECT_EQ(cycle.file().inode(), new_inode);
  EXPECT_EQ(cycle.file().size_bytes(), fs::file_size(arctic));
  EXPECT_EQ(cycle.source(), v1::REFERENCE_TIME_SOURCE_CF_VARIABLE);
  EXPECT_EQ(TimeUtil::TimestampToSeconds(cycle.reference_time()), 1454328000);
  EXPECT_FALSE(SameRoute(next.result()->plan(), on_old.result()->plan()));

  // ListForecasts shows the new cycle; the cache holds the two loaded files and nothing of the
  // old copy, which the finished plan let go.
  const std::map<std::string, v1::Forecast> after = List(server.stub(), &bytes_used);
  const v1::Forecast& listed = after.at("cycle");
  EXPECT_TRUE(listed.loaded());
  EXPECT_EQ(listed.cycle().source(), v1::REFERENCE_TIME_SOURCE_CF_VARIABLE);
  EXPECT_EQ(TimeUtil::TimestampToSeconds(listed.cycle().reference_time()), 1454328000);
  EXPECT_EQ(listed.cycle().file().inode(), new_inode);
  EXPECT_EQ(bytes_used, listed.bytes_in_memory() + after.at("old_cycle").bytes_in_memory());
  EXPECT_EQ(bytes_before, old_copy_bytes + after.at("old_cycle").bytes_in_memory());
}

}  // namespace
}  // namespace zermelo::server
