// zermelo-plan's engine (plan/local_planner.h) against the server: the same zermelo.v1 mission
// planned in-process and through an in-process PlannerService gives the same route, the same
// travel time and the same files; a bad request is refused with the server's words.
#include "plan/local_planner.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/server/service_fixture.h"
#include "tests/server/temp_dir.h"
#include "tests/support/jet_cases.h"
#include "tests/support/rtofs_mission.h"

namespace zermelo::plan {
namespace {

namespace v1 = zermelo::v1;
using server::test::InProcessServer;

// The route of `local` is the route of `remote`, waypoint by waypoint, to the last bit.
void ExpectSameRoute(const v1::PlanResult& local, const v1::PlanResult& remote) {
  EXPECT_EQ(local.outcome(), remote.outcome());
  ASSERT_EQ(local.plan().waypoints_size(), remote.plan().waypoints_size());
  for (int k = 0; k < local.plan().waypoints_size(); ++k) {
    EXPECT_EQ(local.plan().waypoints(k).position().SerializeAsString(),
              remote.plan().waypoints(k).position().SerializeAsString())
        << "waypoint " << k;
    EXPECT_EQ(local.plan().waypoints(k).arrival().SerializeAsString(),
              remote.plan().waypoints(k).arrival().SerializeAsString())
        << "waypoint " << k;
  }
  EXPECT_EQ(local.plan().travel_time().SerializeAsString(),
            remote.plan().travel_time().SerializeAsString());
}

TEST(LocalPlannerTest, TheJetPlansAsTheServerPlansIt) {
  const v1::MissionRequest mission = server::test::JetP1();
  InProcessServer server;
  const server::test::PlanStream remote = server::test::Plan(server.stub(), mission);
  ASSERT_TRUE(remote.status.ok()) << remote.status.error_message();
  ASSERT_NE(remote.result(), nullptr);

  const core::Result<LocalForecast> jet = OpenLocalForecast("jet", "--forecast");
  ASSERT_TRUE(jet.ok()) << jet.status().ToString();
  const core::Result<v1::PlanResult> local = PlanLocally(mission, *jet, nullptr, {});
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ASSERT_EQ(local->outcome(), v1::OUTCOME_REACHED) << local->reason();
  ExpectSameRoute(*local, *remote.result());
  // No route beats optimal control's T* (DESIGN.md); a grid route on 0.4 is within a few %.
  const double t_star = test_support::kJetP1.t_star;
  EXPECT_GE(local->plan().travel_time().field_time(), t_star * (1.0 - 1e-9));
  EXPECT_LE(local->plan().travel_time().field_time(), t_star * 1.05);
}

TEST(LocalPlannerTest, ABadRequestIsRefusedInTheServersWords) {
  v1::MissionRequest mission = server::test::JetP1();
  mission.set_speed_mps(-1.0);
  InProcessServer server;
  const server::test::PlanStream remote = server::test::Plan(server.stub(), mission);
  ASSERT_EQ(remote.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  const core::Result<LocalForecast> jet = OpenLocalForecast("jet", "--forecast");
  ASSERT_TRUE(jet.ok());
  const core::Result<v1::PlanResult> local = PlanLocally(mission, *jet, nullptr, {});
  ASSERT_FALSE(local.ok());
  EXPECT_EQ(local.status().code(), core::StatusCode::kInvalidArgument);
  EXPECT_EQ(local.status().message(), remote.status.error_message());
}

// `bathymetry` is a local path to zermelo-plan and an id to the server: the same file plans the
// same route, and a missing path is named with the field.
TEST(LocalPlannerTest, ABathymetryPathPlansAsTheServerPlansItsId) {
  const server::test_util::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::filesystem::path data = test_paths::TestNcDir();
  for (const char* name : {"forecast_ridge.nc", "bathy_ridge.nc"}) {
    std::filesystem::copy_file(data / name, dir.path() / name);
  }
  server::ServerConfig config = InProcessServer::DefaultConfig();
  config.forecast_dir = dir.path().string();
  InProcessServer server(config);
  v1::MissionRequest mission;
  mission.set_forecast_id("forecast_ridge");
  mission.mutable_start()->mutable_geo()->set_lon_deg(0.2);
  mission.mutable_start()->mutable_geo()->set_lat_deg(45.2);
  auto* goal = mission.add_goals()->mutable_geo();
  goal->set_lon_deg(1.8);
  goal->set_lat_deg(45.3);
  mission.set_speed_mps(0.3);
  mission.set_grid_spacing_m(4000.0);
  mission.set_min_depth_m(6.0);
  mission.set_bathymetry("bathy_ridge");
  const server::test::PlanStream remote = server::test::Plan(server.stub(), mission);
  ASSERT_TRUE(remote.status.ok()) << remote.status.error_message();
  ASSERT_NE(remote.result(), nullptr);

  const core::Result<LocalForecast> forecast =
      OpenLocalForecast((dir.path() / "forecast_ridge.nc").string(), "--forecast");
  ASSERT_TRUE(forecast.ok()) << forecast.status().ToString();
  mission.set_bathymetry((dir.path() / "bathy_ridge.nc").string());
  const core::Result<v1::PlanResult> local = PlanLocally(mission, *forecast, nullptr, {});
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ExpectSameRoute(*local, *remote.result());

  mission.set_bathymetry((dir.path() / "none.nc").string());
  const core::Result<v1::PlanResult> missing = PlanLocally(mission, *forecast, nullptr, {});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), core::StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("bathymetry: none.nc"), std::string::npos)
      << missing.status().message();
}

TEST(LocalPlannerTest, AMissingFileIsNamedWithTheFlag) {
  const core::Result<LocalForecast> missing =
      OpenLocalForecast("/nonexistent/forecast.nc", "--forecast");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().message().rfind("--forecast: ", 0), 0U) << missing.status().message();
}

// A real forecast, read by the server by id and here by path: the same route and goto file.
TEST(LocalPlannerTest, AForecastFilePlansAsTheServerPlansIt) {
  if (!server::test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  v1::MissionRequest mission = test_support::RtofsStraitMission();
  mission.set_grid_spacing_m(4000);
  mission.add_exports(v1::EXPORT_FORMAT_SLOCUM_GOTO);
  InProcessServer server;
  const server::test::PlanStream remote = server::test::Plan(server.stub(), mission);
  ASSERT_TRUE(remote.status.ok()) << remote.status.error_message();
  ASSERT_NE(remote.result(), nullptr);

  const core::Result<LocalForecast> file =
      OpenLocalForecast(server::test::kOceanDir + "/wa_RTOFS_global.nc", "--forecast");
  ASSERT_TRUE(file.ok()) << file.status().ToString();
  const core::Result<v1::PlanResult> local = PlanLocally(mission, *file, nullptr, {});
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ASSERT_EQ(local->outcome(), v1::OUTCOME_REACHED) << local->reason();
  ExpectSameRoute(*local, *remote.result());
  ASSERT_EQ(local->exports_size(), 1);
  ASSERT_EQ(remote.result()->exports_size(), 1);
  EXPECT_EQ(local->exports(0).content(), remote.result()->exports(0).content());
}

}  // namespace
}  // namespace zermelo::plan
