#include "plan/plan_output.h"

#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plan/plan_options.h"
#include "plan/plan_run.h"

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

TEST(PlanToJsonTest, HasEveryKey) {
  const PlanSetup setup = MakeSetup("jet", "1.2,-2", "8.8,2");
  const nlohmann::ordered_json plan = PlanToJson(setup, RunSearch(setup));
  for (const char* key : {"method", "field", "start", "goal", "t0", "grid", "sectors", "speed",
                          "tolerance", "outcome", "travel_time", "waypoints", "stats"}) {
    EXPECT_TRUE(plan.contains(key)) << key;
  }
  for (const char* key : {"cfc", "cmc", "settled", "wall_s", "zermelo_fallback"}) {
    EXPECT_TRUE(plan["stats"].contains(key)) << key;
  }
  EXPECT_EQ(plan["method"], "zatve");
  EXPECT_EQ(plan["outcome"], "reached");
  EXPECT_EQ(plan["sectors"], 3);
  EXPECT_GT(plan["stats"]["cfc"].get<std::uint64_t>(), 0U);
}

TEST(PlanToJsonTest, WaypointsRunFromStartToGoalInTime) {
  const PlanSetup setup = MakeSetup("jet", "1.2,-2", "8.8,2");
  const nlohmann::ordered_json plan = PlanToJson(setup, RunSearch(setup));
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
}

TEST(PlanToJsonTest, RoundTripsDoubles) {
  const PlanSetup setup = MakeSetup("jet", "1.2,-2", "8.8,2");
  const core::SearchResult result = RunSearch(setup);
  const nlohmann::json parsed = nlohmann::json::parse(PlanToJson(setup, result).dump());
  EXPECT_EQ(parsed["travel_time"].get<double>(), result.travel_time);
  EXPECT_EQ(parsed["waypoints"][1]["t"].get<double>(), result.path[1].time);
}

TEST(PlanToJsonTest, UnreachableHasNoWaypointsAndNullTime) {
  // Against a current twice the vehicle's speed, upstream is out of reach.
  const PlanSetup setup = MakeSetup("uniform:1,0", "8,0", "2,0");
  const core::SearchResult result = RunSearch(setup);
  EXPECT_EQ(ExitCodeFor(result.outcome), kExitUnreachable);
  const nlohmann::ordered_json plan = PlanToJson(setup, result);
  EXPECT_EQ(plan["outcome"], "unreachable");
  EXPECT_TRUE(plan["waypoints"].empty());
  EXPECT_TRUE(plan["travel_time"].is_null());
}

TEST(WritePlanTableTest, EndsWithTheSummaryLine) {
  const PlanSetup setup = MakeSetup("uniform:0,0", "1.2,0", "2.8,0");
  std::ostringstream out;
  WritePlanTable(out, RunSearch(setup));
  // Still water: 1.6 length units at speed 0.5.
  EXPECT_THAT(out.str(), HasSubstr("outcome reached, travel time 3.200000, CFC "));
  EXPECT_THAT(out.str(), HasSubstr("2.800000"));
}

TEST(ExitCodeTest, MapsOutcomesAndCoreErrors) {
  EXPECT_EQ(ExitCodeFor(core::SearchOutcome::kReached), 0);
  EXPECT_EQ(ExitCodeFor(core::SearchOutcome::kUnreachable), 3);
  EXPECT_EQ(ExitCodeFor(core::SearchOutcome::kStopped), 4);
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
