#include "server/result_conversion.h"

#include <stop_token>

#include <gtest/gtest.h>

#include "server/request_conversion.h"
#include "tests/server/service_fixture.h"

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

}  // namespace
}  // namespace zermelo::server
