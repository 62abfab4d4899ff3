#include "server/result_conversion.h"

#include <stop_token>

#include <gtest/gtest.h>

#include "server/request_conversion.h"
#include "tests/server/service_fixture.h"
#include "tests/support/jet_cases.h"

namespace zermelo::server {
namespace {

// The jet's P1 planned in core, with the request that asked for it (an SVG map).
struct Planned {
  v1::MissionRequest request;
  core::MissionResult result;
};

Planned PlanJetWithMap() {
  Planned planned;
  planned.request = test::JetP1();
  planned.request.add_exports(v1::EXPORT_FORMAT_SVG);
  test::InProcessServer server;
  core::Result<ResolvedForecast> jet = server.service().Resolve("jet", "forecast_id");
  EXPECT_TRUE(jet.ok());
  core::Result<core::MissionRequest> mission = ToCoreMission(planned.request, *jet, {});
  EXPECT_TRUE(mission.ok()) << mission.status().ToString();
  core::Result<core::MissionResult> result = core::PlanMission(*mission);
  EXPECT_TRUE(result.ok());
  planned.result = *result;
  return planned;
}

TEST(ResultConversionTest, AResultPastTheSendBoundFailsNamingTheExport) {
  const Planned planned = PlanJetWithMap();
  ASSERT_EQ(planned.result.outcome, core::MissionOutcome::kReached);
  v1::PlanResult full;
  ASSERT_TRUE(ToProtoResult(planned.request, planned.result, true, {}, 1 << 22, &full).ok());
  ASSERT_EQ(full.exports_size(), 1);
  // A bound between the plan alone and the plan with its map.
  const std::size_t bound = full.ByteSizeLong() - full.exports(0).content().size() / 2;
  v1::PlanResult cut;
  const core::Status s = ToProtoResult(planned.request, planned.result, true, {}, bound, &cut);
  EXPECT_EQ(s.code(), core::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message().rfind("exports[0]: the result would be", 0), 0U) << s.message();
}

TEST(ResultConversionTest, ExportsStopWithTheCall) {
  const Planned planned = PlanJetWithMap();
  std::stop_source cancelled;
  cancelled.request_stop();
  v1::PlanResult out;
  const core::Status s = ToProtoResult(planned.request, planned.result, true,
                                       core::StopCondition(cancelled.get_token()), 1 << 22, &out);
  EXPECT_EQ(s.code(), core::StatusCode::kCancelled);
  EXPECT_EQ(out.exports_size(), 0) << "no export was rendered";
}

// A refined plan sends each stage's time, the optimal-control optimum (T* of P1) and the seed's
// fate; the caller's waypoint cap reaches core, and a bad one is refused naming the field.
TEST(ResultConversionTest, ARefinedPlanSendsEveryStagesTime) {
  v1::MissionRequest request = test::JetP1();
  request.set_path(v1::PATH_QUALITY_REFINED);
  request.set_refine_max_waypoints(20);
  test::InProcessServer server;
  core::Result<ResolvedForecast> jet = server.service().Resolve("jet", "forecast_id");
  ASSERT_TRUE(jet.ok());
  core::Result<core::MissionRequest> mission = ToCoreMission(request, *jet, {});
  ASSERT_TRUE(mission.ok()) << mission.status().ToString();
  EXPECT_EQ(mission->refinement.max_waypoints, 20);
  core::Result<core::MissionResult> result = core::PlanMission(*mission);
  ASSERT_TRUE(result.ok());
  v1::PlanResult out;
  ASSERT_TRUE(ToProtoResult(request, *result, true, {}, 1 << 22, &out).ok());
  const v1::PlanStats& stats = out.plan().stats();
  EXPECT_EQ(stats.refined_travel_time().field_time(), out.plan().travel_time().field_time());
  EXPECT_GE(stats.smoothed_travel_time().field_time(), stats.refined_travel_time().field_time());
  ASSERT_TRUE(stats.has_optimal_control_travel_time());
  EXPECT_NEAR(stats.optimal_control_travel_time().field_time(), test_support::kJetP1.t_star, 1e-8);
  ASSERT_EQ(stats.refinement_control_size(), 1);
  EXPECT_EQ(stats.refinement_control(0), "used");
  EXPECT_LE(stats.refined_waypoints(), 20);

  request.set_refine_max_waypoints(1);
  EXPECT_EQ(ToCoreMission(request, *jet, {}).status().message(),
            "refine_max_waypoints: must be 0 (16) or in [2, 256] (got 1)");
  request.set_path(v1::PATH_QUALITY_SMOOTHED);
  request.set_refine_max_waypoints(20);
  EXPECT_EQ(ToCoreMission(request, *jet, {}).status().code(), core::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace zermelo::server
