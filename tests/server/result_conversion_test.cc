#include "server/result_conversion.h"

#include <stop_token>
#include <string>

#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "client/enum_text.h"
#include "server/request_conversion.h"
#include "tests/server/service_fixture.h"
#include "tests/support/jet_cases.h"
#include "tests/support/stopped_mission.h"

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

// One name per enumerator: the proto's value names, as the CLI shortens them, are core's names,
// which the server logs and zermelo-plan prints; every enumerator maps to a distinct proto value.
TEST(ResultConversionTest, EnumNamesAgreeWithCore) {
  for (const core::MissionOutcome o :
       {core::MissionOutcome::kReached, core::MissionOutcome::kApproximate,
        core::MissionOutcome::kUnreachable}) {
    EXPECT_EQ(client::OutcomeText(ToProtoOutcome(o)), core::MissionOutcomeName(o));
  }
  for (const core::Termination t : {core::Termination::kCompleted, core::Termination::kIterationCap,
                                    core::Termination::kDeadline, core::Termination::kCancelled}) {
    EXPECT_EQ(client::TerminationText(ToProtoTermination(t)), core::TerminationName(t));
  }
  for (const core::MissionStage s : {core::MissionStage::kPreparing, core::MissionStage::kSearching,
                                     core::MissionStage::kSmoothing, core::MissionStage::kRefining,
                                     core::MissionStage::kDeparture}) {
    EXPECT_EQ(client::StageText(ToStage(s)), core::MissionStageName(s));
  }
  EXPECT_EQ(client::OutcomeText(static_cast<v1::Outcome>(42)), "unknown");
}

// An approximate plan (the deadline fired as the refinement began) goes over the wire and back
// whole: its outcome, termination, stage and reason, the route with its times, and the exports
// (written although the stop fired: they are what makes the route usable).
TEST(ResultConversionTest, AnApproximatePlanRoundTrips) {
  v1::MissionRequest request = test::JetP1();
  request.set_path(v1::PATH_QUALITY_REFINED);
  request.add_exports(v1::EXPORT_FORMAT_SVG);
  test::InProcessServer server;
  core::Result<ResolvedForecast> jet = server.service().Resolve("jet", "forecast_id");
  ASSERT_TRUE(jet.ok());
  core::Result<core::MissionRequest> mission = ToCoreMission(request, *jet, {});
  ASSERT_TRUE(mission.ok()) << mission.status().ToString();
  const core::Result<core::MissionResult> stopped = test_support::PlanStopped(
      *mission, core::MissionStage::kRefining, test_support::StopKind::kDeadline);
  ASSERT_TRUE(stopped.ok()) << stopped.status().ToString();
  ASSERT_EQ(stopped->outcome, core::MissionOutcome::kApproximate);

  v1::PlanResult sent;
  const core::StopCondition fired =
      core::StopCondition::WithDeadline(core::StopCondition::Clock::time_point::min());
  ASSERT_TRUE(ToProtoResult(request, *stopped, true, fired, 1 << 22, &sent).ok());
  v1::PlanResult received;
  ASSERT_TRUE(received.ParseFromString(sent.SerializeAsString()));
  EXPECT_EQ(received.outcome(), v1::OUTCOME_APPROXIMATE);
  EXPECT_EQ(received.reason(), stopped->reason);
  EXPECT_EQ(received.plan().stats().termination(), v1::TERMINATION_DEADLINE);
  EXPECT_EQ(received.plan().stats().termination_stage(), v1::STAGE_REFINING);
  ASSERT_EQ(received.plan().waypoints_size(), static_cast<int>(stopped->plan.waypoints.size()));
  for (int k = 0; k < received.plan().waypoints_size(); ++k) {
    EXPECT_EQ(received.plan().waypoints(k).arrival().field_time(),
              stopped->plan.waypoints[static_cast<std::size_t>(k)].time);
  }
  EXPECT_EQ(received.plan().travel_time().field_time(), stopped->plan.travel_time);
  EXPECT_EQ(received.exports_size(), 1);

  // The JSON mapping a script reads names them as the proto does.
  std::string json;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(received, &json).ok());
  EXPECT_NE(json.find("\"outcome\":\"OUTCOME_APPROXIMATE\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"termination\":\"TERMINATION_DEADLINE\""), std::string::npos);
  EXPECT_NE(json.find("\"terminationStage\":\"STAGE_REFINING\""), std::string::npos);
}

// A departure sweep cut short reports how many samples it meant to take.
TEST(ResultConversionTest, AStoppedDepartureSaysHowManySamplesWerePlanned) {
  core::DepartureResult departure;
  departure.samples = {{.depart_time = 0.0, .travel_time = 9.0, .excluded_reason = ""}};
  departure.samples_planned = 9;
  departure.termination = core::Termination::kCancelled;
  v1::DepartureResult out;
  ToProtoDeparture(departure, true, &out);
  EXPECT_EQ(out.samples_size(), 1);
  EXPECT_EQ(out.samples_planned(), 9);
}

}  // namespace
}  // namespace zermelo::server
