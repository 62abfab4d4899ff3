#include "plan/plan_output.h"

#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plan/mission_flags.h"
#include "plan/mission_output.h"
#include "plan/plan_options.h"
#include "plan/plan_run.h"
#include "tests/support/jet_cases.h"
#include "tests/support/stopped_mission.h"

namespace zermelo::plan {
namespace {

using ::testing::HasSubstr;

PlanSetup MakeSetup(const char* field, const char* start, const char* goal) {
  PlanFlags flags;
  flags.field = field;
  flags.start = start;
  flags.goal = goal;
  core::Result<PlanSetup> setup = BuildPlanSetup(flags);
  EXPECT_TRUE(setup.ok()) << setup.status().message();
  return std::move(setup).value();
}

core::SearchResult RunSearch(const PlanSetup& setup) {
  core::Result<core::SearchResult> result = RunPlan(setup);
  EXPECT_TRUE(result.ok()) << result.status().message();
  return std::move(result).value();
}

struct Planned {
  PlanSetup setup;
  core::MissionRequest request;
  core::MissionResult result;
};

Planned Plan(const char* field, const char* start, const char* goal,
             const MissionFlags& mission = {}) {
  Planned p{MakeSetup(field, start, goal), {}, {}};
  core::Result<core::MissionRequest> request = BuildMissionRequest(p.setup, mission);
  EXPECT_TRUE(request.ok()) << request.status().message();
  p.request = std::move(request).value();
  core::Result<core::MissionResult> result = RunMission(p.request, std::nullopt);
  EXPECT_TRUE(result.ok()) << result.status().message();
  p.result = std::move(result).value();
  return p;
}

nlohmann::ordered_json Json(const Planned& p) {
  return PlanToJson(p.setup, p.request, p.result);
}

TEST(PlanToJsonTest, HasEveryKey) {
  const nlohmann::ordered_json plan = Json(Plan("jet", "1.2,-2", "8.8,2"));
  for (const char* key :
       {"method",   "field",     "start",     "goal",        "goals",    "t0",
        "grid",     "sectors",   "speed",     "tolerance",   "smooth",   "refine",
        "corridor", "outcome",   "reason",    "travel_time", "warnings", "waypoints",
        "legs",     "departure", "smoothing", "refinement",  "stats"}) {
    EXPECT_TRUE(plan.contains(key)) << key;
  }
  for (const char* key : {"cfc", "cmc", "settled", "searches", "wall_s", "zermelo_fallback"}) {
    EXPECT_TRUE(plan["stats"].contains(key)) << key;
  }
  EXPECT_EQ(plan["method"], "zatve");
  EXPECT_EQ(plan["outcome"], "reached");
  EXPECT_EQ(plan["sectors"], 3);
  EXPECT_GT(plan["stats"]["cfc"].get<std::uint64_t>(), 0U);
}

TEST(PlanToJsonTest, WaypointsRunFromStartToGoalInTime) {
  const nlohmann::ordered_json plan = Json(Plan("jet", "1.2,-2", "8.8,2"));
  const nlohmann::ordered_json& waypoints = plan["waypoints"];
  ASSERT_GE(waypoints.size(), 2U);
  EXPECT_EQ(waypoints.front()["x"], 1.2);
  EXPECT_EQ(waypoints.front()["y"], -2.0);
  EXPECT_EQ(waypoints.front()["t"], 0.0);
  EXPECT_EQ(waypoints.back()["x"], 8.8);
  EXPECT_EQ(waypoints.back()["y"], 2.0);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    EXPECT_GT(waypoints[i]["t"].get<double>(), waypoints[i - 1]["t"].get<double>()) << i;
  }
  EXPECT_DOUBLE_EQ(plan["travel_time"].get<double>(), waypoints.back()["t"].get<double>());
  EXPECT_EQ(plan["legs"].size(), waypoints.size() - 1);
}

// The mission without smoothing is the graph search itself: the same path and time.
TEST(PlanToJsonTest, TheUnsmoothedMissionIsTheSearch) {
  const Planned p = Plan("jet", "1.2,-2", "8.8,2");
  const core::SearchResult search = RunSearch(p.setup);
  ASSERT_EQ(p.result.plan.waypoints.size(), search.path.size());
  EXPECT_EQ(p.result.plan.travel_time, search.travel_time);
  for (std::size_t k = 0; k < search.path.size(); ++k) {
    EXPECT_EQ(p.result.plan.waypoints[k].local, search.path[k].position) << k;
    EXPECT_EQ(p.result.plan.waypoints[k].time, search.path[k].time) << k;
  }
}

// Smoothing keeps the time no worse and the waypoints fewer; a second goal adds a leg that
// leaves when the first one arrives.
TEST(PlanToJsonTest, SmoothedMultiLegMission) {
  MissionFlags mission;
  mission.smooth = true;
  mission.extra_goals = {"1.2,-2"};
  const Planned p = Plan("jet", "1.2,-2", "8.8,2", mission);
  ASSERT_EQ(p.result.outcome, core::MissionOutcome::kReached) << p.result.reason;
  const core::Plan& plan = p.result.plan;
  const core::SearchResult first_leg = RunSearch(p.setup);
  std::size_t goals = 0;
  double first_arrival = 0.0;
  for (const core::PlanWaypoint& w : plan.waypoints) {
    if (w.is_goal && goals++ == 0) first_arrival = w.time;
  }
  EXPECT_EQ(goals, 2U);
  EXPECT_LE(first_arrival, first_leg.travel_time + 1e-9);
  EXPECT_EQ(plan.waypoints.back().local, core::Vec2(1.2, -2.0));
  EXPECT_LT(plan.stats.smoothed_waypoints, plan.stats.graph_waypoints);
  EXPECT_LE(plan.stats.smoothed_travel_time, plan.stats.graph_travel_time + 1e-9);
  EXPECT_EQ(plan.stats.searches, 2U);
}

// A refined plan reports each stage's time and the optimal-control optimum, T* of P1; the table
// prints them on one line. The waypoint cap is the caller's.
TEST(PlanToJsonTest, RefinedPlanReportsEveryStagesTime) {
  MissionFlags mission;
  mission.refine = true;
  mission.refine_waypoints = "24";
  const Planned p = Plan("jet", "1.2,-2", "8.8,2", mission);
  ASSERT_EQ(p.result.outcome, core::MissionOutcome::kReached) << p.result.reason;
  EXPECT_EQ(p.request.refinement.max_waypoints, 24);
  EXPECT_LE(p.result.plan.waypoints.size(), 24U);
  const nlohmann::ordered_json json = Json(p);
  const nlohmann::ordered_json& refinement = json["refinement"];
  EXPECT_EQ(refinement["travel_time"].get<double>(), p.result.plan.travel_time);
  EXPECT_NEAR(refinement["optimal_control_travel_time"].get<double>(), test_support::kJetP1.t_star,
              1e-8);
  EXPECT_EQ(refinement["control"], nlohmann::ordered_json::array({"used"}));
  EXPECT_GE(json["smoothing"]["travel_time"].get<double>(), p.result.plan.travel_time);
  std::ostringstream table;
  WriteMissionTable(table, p.result);
  EXPECT_THAT(table.str(), HasSubstr("optimal control 8.518128 (seed used)"));
  EXPECT_TRUE(Json(Plan("jet", "1.2,-2", "8.8,2"))["refinement"].is_null());
}

TEST(PlanToJsonTest, RefineWaypointsNeedsRefineAndAWholeNumber) {
  const PlanSetup setup = MakeSetup("jet", "1.2,-2", "8.8,2");
  MissionFlags mission;
  mission.refine_waypoints = "24";
  EXPECT_EQ(BuildMissionRequest(setup, mission).status().message(),
            "--refine-waypoints: needs --refine");
  mission.refine = true;
  for (const char* bad : {"1", "257", "2.5", "x"}) {
    mission.refine_waypoints = bad;
    const core::Status status = BuildMissionRequest(setup, mission).status();
    EXPECT_THAT(status.message(), HasSubstr("--refine-waypoints: must be a whole number from 2 to "
                                            "256"))
        << bad;
  }
}

TEST(PlanToJsonTest, RoundTripsDoubles) {
  const Planned p = Plan("jet", "1.2,-2", "8.8,2");
  const nlohmann::json parsed = nlohmann::json::parse(Json(p).dump());
  EXPECT_EQ(parsed["travel_time"].get<double>(), p.result.plan.travel_time);
  EXPECT_EQ(parsed["waypoints"][1]["t"].get<double>(), p.result.plan.waypoints[1].time);
}

TEST(PlanToJsonTest, UnreachableHasNoWaypointsAndNullTime) {
  // Against a current twice the vehicle's speed, upstream is out of reach.
  const Planned p = Plan("uniform:1,0", "8,0", "2,0");
  EXPECT_EQ(ExitCodeFor(p.result.outcome), kExitUnreachable);
  const nlohmann::ordered_json plan = Json(p);
  EXPECT_EQ(plan["outcome"], "unreachable");
  EXPECT_THAT(plan["reason"].get<std::string>(), HasSubstr("no route reaches goals[0]"));
  EXPECT_TRUE(plan["waypoints"].empty());
  EXPECT_TRUE(plan["travel_time"].is_null());
}

TEST(WritePlanTableTest, EndsWithTheSummaryLine) {
  std::ostringstream out;
  WriteMissionTable(out, Plan("uniform:0,0", "1.2,0", "2.8,0").result);
  // Still water: 1.6 length units at speed 0.5.
  EXPECT_THAT(out.str(), HasSubstr("outcome reached, travel time 3.200000, CFC "));
  EXPECT_THAT(out.str(), HasSubstr("2.800000"));
}

// The deadline fired as the refinement began: the table and the JSON say approximate, where
// and why, and still carry the route (re-flown, reaching the goal); the exit code is 6.
TEST(PlanToJsonTest, AnApproximatePlanSaysSoAndKeepsItsRoute) {
  MissionFlags mission;
  mission.smooth = true;
  mission.refine = true;
  Planned p{MakeSetup("jet", "1.2,-2", "8.8,2"), {}, {}};
  core::Result<core::MissionRequest> request = BuildMissionRequest(p.setup, mission);
  ASSERT_TRUE(request.ok()) << request.status().message();
  p.request = std::move(request).value();
  core::Result<core::MissionResult> stopped = test_support::PlanStopped(
      p.request, core::MissionStage::kRefining, test_support::StopKind::kDeadline);
  ASSERT_TRUE(stopped.ok()) << stopped.status().message();
  p.result = std::move(stopped).value();
  ASSERT_EQ(p.result.outcome, core::MissionOutcome::kApproximate);
  test_support::ExpectFlownToTheGoal(p.result, p.request);
  EXPECT_EQ(ExitCodeFor(p.result.outcome), kExitApproximate);

  const nlohmann::ordered_json json = Json(p);
  EXPECT_EQ(json["outcome"], "approximate");
  EXPECT_EQ(json["termination"]["reason"], "deadline");
  EXPECT_EQ(json["termination"]["stage"], "refining");
  EXPECT_THAT(json["reason"].get<std::string>(), HasSubstr("deadline exceeded during refining"));
  EXPECT_EQ(json["travel_time"].get<double>(), p.result.plan.travel_time);
  EXPECT_EQ(json["waypoints"].size(), p.result.plan.waypoints.size());

  std::ostringstream table;
  WriteMissionTable(table, p.result);
  EXPECT_THAT(table.str(), HasSubstr("outcome approximate (deadline during refining: the route "
                                     "found until then), travel time "));
}

TEST(ExitCodeTest, MapsOutcomesAndCoreErrors) {
  EXPECT_EQ(ExitCodeFor(core::SearchOutcome::kReached), 0);
  EXPECT_EQ(ExitCodeFor(core::SearchOutcome::kUnreachable), 3);
  EXPECT_EQ(ExitCodeFor(core::SearchOutcome::kStopped), 4);
  EXPECT_EQ(ExitCodeFor(core::MissionOutcome::kReached), 0);
  EXPECT_EQ(ExitCodeFor(core::MissionOutcome::kUnreachable), 3);
  EXPECT_EQ(ExitCodeFor(core::MissionOutcome::kApproximate), 6);
  EXPECT_EQ(ExitCodeFor(core::Status(core::StatusCode::kDeadlineExceeded, "x")), 4);
  EXPECT_EQ(ExitCodeFor(core::InvalidArgument("x")), 2);
  EXPECT_EQ(ExitCodeFor(core::OutOfRange("x")), 2);
  EXPECT_EQ(ExitCodeFor(core::Internal("x")), 1);
}

TEST(RunPlanTest, ATinyTimeoutStops) {
  PlanFlags flags;
  flags.start = "1.2,-2";
  flags.goal = "8.8,2";
  flags.timeout_s = "1e-9";
  const core::Result<PlanSetup> setup = BuildPlanSetup(flags);
  ASSERT_TRUE(setup.ok()) << setup.status().message();
  EXPECT_EQ(RunSearch(*setup).outcome, core::SearchOutcome::kStopped);
}

}  // namespace
}  // namespace zermelo::plan
