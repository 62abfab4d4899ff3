// The mission API end to end: validation that names the request field, multi-leg timing,
// smoothing and the corridor through PlanMission, the departure window, and a real Slocum goto
// list re-planned through a real forecast that is shorter than the mission.
#include "core/mission/mission.h"

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/forecast/forecast_data.h"
#include "core/forecast/load_forecast.h"
#include "core/formats/slocum_goto.h"
#include "ocean_data.h"
#include "tests/support/jet_cases.h"
#include "tests/support/sanitizers.h"
#include "tests/support/test_paths.h"

namespace zermelo::core {
namespace {

using test_util::kOceanDir;
using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSlocumDir = test_paths::SharedDataDir() + "/slocum/";

MissionRequest JetRequest(const Vec2& start = test_support::kJetP1.start,
                          const Vec2& goal = test_support::kJetP1.goal) {
  MissionRequest request;
  request.source = AnalyticSource{"jet", std::make_shared<MeanderingJet>(), nullptr};
  request.start = start;
  request.goals = {goal};
  request.depart_time = 0.0;
  request.speed = 0.5;
  request.grid_spacing = 0.4;
  request.smooth = false;
  return request;
}

MissionResult Planned(const MissionRequest& request, ThreadPool* pool = nullptr) {
  Result<MissionResult> result = PlanMission(request, pool);
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  return result.ok() ? std::move(result).value() : MissionResult{};
}

TEST(MissionTest, RejectionsNameTheRequestField) {
  const auto message = [](const MissionRequest& r) {
    const Result<MissionResult> result = PlanMission(r);
    return result.ok() ? std::string("ok") : result.status().message();
  };
  MissionRequest r = JetRequest();
  r.speed = 0.0;
  EXPECT_THAT(message(r), HasSubstr("speed: must be positive (got 0)"));
  r = JetRequest();
  r.goals.clear();
  EXPECT_THAT(message(r), HasSubstr("goals: needs at least one goal"));
  r = JetRequest();
  r.goals.emplace_back(11.0, 0.0);
  EXPECT_THAT(message(r), HasSubstr("goals[1]: (11, 0) is outside the field's domain"));
  r = JetRequest({std::nan(""), 0.0});
  EXPECT_THAT(message(r), HasSubstr("start: must be finite"));
  r = JetRequest();
  r.corridor_width = -1.0;
  EXPECT_THAT(message(r), HasSubstr("corridor_width: must be positive"));
  r = JetRequest();
  r.beyond_forecast = BeyondForecast::kHoldLast;
  EXPECT_THAT(message(r), HasSubstr("beyond_forecast: jet is not a forecast"));
}

// A 5 x 5 forecast over (-125..-124, 44..45) and a mission 20 degrees west of it: its area misses
// the grid altogether (the fuzz finding request_area_outside_grid), and the error names the start
// as a point outside the grid is named, not the grid's internals.
TEST(MissionTest, AMissionAreaOffTheGridNamesTheStart) {
  auto data = std::make_shared<ForecastData>();
  data->path = "/server/path/small.nc";
  data->lon_deg = {-125.0, -124.75, -124.5, -124.25, -124.0};
  data->lat_deg = {44.0, 44.25, 44.5, 44.75, 45.0};
  data->depth_m = {0.0};
  data->time_unix_s = {0.0, 3600.0};
  const std::size_t cells = data->n_lat() * data->n_lon();
  data->u_mps.assign(data->n_time() * cells, 0.1F);
  data->v_mps.assign(data->n_time() * cells, 0.0F);
  data->water_mask.assign(cells, 1);
  MissionRequest r;
  r.source = ForecastSource{"small", std::shared_ptr<const ForecastData>(data), {}};
  r.start = Vec2(-145.0, 44.5);
  r.goals = {Vec2(-144.9, 44.6)};
  r.depart_time = 0.0;
  r.speed = 0.5;
  r.grid_spacing = 1000.0;
  const Result<MissionResult> result = PlanMission(r);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kOutOfRange);
  EXPECT_THAT(result.status().message(),
              ::testing::StartsWith("start: (-145, 44.5) is outside the forecast area of small"));
  EXPECT_THAT(result.status().message(), Not(HasSubstr("/server/path")));

  // A start on the grid with a goal off it still names the goal.
  r.goals = {Vec2(-145.0, 44.5)};
  r.start = Vec2(-124.6, 44.6);
  const Result<MissionResult> goal_off = PlanMission(r);
  ASSERT_FALSE(goal_off.ok());
  EXPECT_EQ(goal_off.status().code(), StatusCode::kOutOfRange);
  EXPECT_THAT(goal_off.status().message(), ::testing::StartsWith("goals[0]: (-145, 44.5)"));
}

// Each leg leaves when the one before arrives: the second leg of a two-goal mission is the
// one-goal mission from the first goal at that arrival time.
TEST(MissionTest, LegsLeaveWhenThePreviousArrives) {
  MissionRequest two = JetRequest({1.2, -2.0}, {5.2, 0.0});
  two.goals.emplace_back(8.8, 2.0);
  const MissionResult both = Planned(two);
  ASSERT_EQ(both.outcome, MissionOutcome::kReached) << both.reason;
  const MissionResult first = Planned(JetRequest({1.2, -2.0}, {5.2, 0.0}));
  MissionRequest second_request = JetRequest({5.2, 0.0}, {8.8, 2.0});
  second_request.depart_time = first.plan.arrival_time();
  const MissionResult second = Planned(second_request);
  ASSERT_EQ(second.outcome, MissionOutcome::kReached);
  EXPECT_NEAR(both.plan.travel_time, first.plan.travel_time + second.plan.travel_time, 1e-9);
  int goals = 0;
  for (const PlanWaypoint& w : both.plan.waypoints) goals += w.is_goal ? 1 : 0;
  EXPECT_EQ(goals, 2);
  EXPECT_EQ(both.plan.legs.size(), both.plan.waypoints.size() - 1);
  EXPECT_EQ(both.plan.stats.searches, 2U);
}

// Smoothing, refinement and the corridor through the mission: never slower than the graph path,
// and the corridor never faster than the full fine graph it is a part of.
TEST(MissionTest, SmoothingRefinementAndCorridorKeepTheirPromises) {
  const MissionResult graph = Planned(JetRequest());
  ASSERT_EQ(graph.outcome, MissionOutcome::kReached);
  MissionRequest smooth = JetRequest();
  smooth.smooth = true;
  const MissionResult smoothed = Planned(smooth);
  ASSERT_EQ(smoothed.outcome, MissionOutcome::kReached);
  EXPECT_LE(smoothed.plan.travel_time, graph.plan.travel_time + 1e-9);
  EXPECT_LT(smoothed.plan.waypoints.size(), graph.plan.waypoints.size());
  smooth.refine = true;
  const MissionResult refined = Planned(smooth);
  ASSERT_EQ(refined.outcome, MissionOutcome::kReached);
  EXPECT_LE(refined.plan.travel_time, smoothed.plan.travel_time + 1e-9);
  EXPECT_GE(refined.plan.travel_time, test_support::kJetP1.t_star * (1.0 - 1e-6));
  // The plan reports every stage's time: the smoothed one is smoothing's alone, the refined one
  // the plan's, and the optimal-control optimum is T* (it converged), below them all.
  const PlanStats& stats = refined.plan.stats;
  EXPECT_EQ(stats.graph_travel_time, graph.plan.travel_time);
  EXPECT_EQ(stats.smoothed_travel_time, smoothed.plan.travel_time);
  EXPECT_EQ(stats.refined_travel_time, refined.plan.travel_time);
  EXPECT_EQ(stats.refined_waypoints, refined.plan.waypoints.size());
  ASSERT_TRUE(stats.optimal_control_travel_time.has_value());
  EXPECT_NEAR(*stats.optimal_control_travel_time, test_support::kJetP1.t_star, 1e-8);
  EXPECT_EQ(stats.refinement_control, std::vector<std::string>{"used"});
  EXPECT_LT(refined.plan.travel_time, 1.005 * test_support::kJetP1.t_star);
  EXPECT_FALSE(smoothed.plan.stats.optimal_control_travel_time.has_value());
  EXPECT_EQ(smoothed.plan.stats.refined_travel_time, 0.0);
  EXPECT_TRUE(smoothed.plan.stats.refinement_control.empty());
  MissionRequest corridor = JetRequest();
  corridor.corridor_width = 1.0;
  const MissionResult piped = Planned(corridor);
  ASSERT_EQ(piped.outcome, MissionOutcome::kReached);
  EXPECT_GE(piped.plan.travel_time, graph.plan.travel_time - 1e-9);
}

// The best departure of a window is no worse than any departure the search sampled, and its
// plan leaves then.
TEST(MissionTest, DepartureWindowPlansTheBestDeparture) {
  MissionRequest request = JetRequest();
  request.depart_time.reset();
  request.grid_spacing = 0.8;
  request.departure_window = DepartureWindow{0.0, 6.0, 1.5, 0.05, 0.0};
  ThreadPool pool(2);
  const MissionResult result = Planned(request, &pool);
  ASSERT_EQ(result.outcome, MissionOutcome::kReached) << result.reason;
  ASSERT_TRUE(result.departure.has_value());
  EXPECT_EQ(result.plan.depart_time, result.departure->best_depart_time);
  EXPECT_GE(result.departure->samples.size(), 5U);
  for (const DepartureSample& s : result.departure->samples) {
    if (s.travel_time) {
      EXPECT_LE(result.departure->best_travel_time, *s.travel_time + 1e-9);
    }
  }
  EXPECT_NEAR(result.plan.travel_time, result.departure->best_travel_time, 1e-9);
}

// DESIGN.md's real case: goto_l90.ma re-planned through WCOFS_subset.nc. The file holds four
// hourly steps and the mission takes days, so by default it fails saying so, and with hold-last
// it is planned with a warning; its goto files load back to the plan's waypoints, and no leg
// crosses land.
TEST(MissionTest, GotoL90ThroughWcofsHoldsTheLastStepAndLoadsBack) {
  const std::string wcofs = kOceanDir + "WCOFS_subset.nc";
  if (!std::filesystem::exists(wcofs)) GTEST_SKIP() << "no " << wcofs;
  const Result<GotoList> goals = ReadGotoList(kSlocumDir + "goto_l90.ma");
  ASSERT_TRUE(goals.ok()) << goals.status().ToString();
  ASSERT_EQ(goals->waypoints.size(), 4U);
  Result<ForecastGrid> grid = LoadForecast(wcofs);
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  MissionRequest request;
  request.source = ForecastSource{"WCOFS_subset.nc", *grid, {}};
  request.start = {goals->waypoints[0].lon_deg, goals->waypoints[0].lat_deg};
  for (std::size_t k = 1; k < goals->waypoints.size(); ++k) {
    request.goals.emplace_back(goals->waypoints[k].lon_deg, goals->waypoints[k].lat_deg);
  }
  request.speed = 0.3;
  // Coarse, so that the test stays quick in Debug; coarser still under the sanitizers.
  request.grid_spacing = test_support::SanitizerSpacing(4000.0);
  request.smooth = true;

  const MissionResult failed = Planned(request);
  EXPECT_EQ(failed.outcome, MissionOutcome::kUnreachable);
  EXPECT_THAT(failed.reason, HasSubstr("before the forecast ends at"));

  request.beyond_forecast = BeyondForecast::kHoldLast;
  const MissionResult held = Planned(request);
  ASSERT_EQ(held.outcome, MissionOutcome::kReached) << held.reason;
  ASSERT_EQ(held.plan.warnings.size(), 1U);
  EXPECT_THAT(held.plan.warnings[0], HasSubstr("holds its last step"));
  const Plan& plan = held.plan;
  for (std::size_t k = 0; k + 1 < plan.waypoints.size(); ++k) {
    EXPECT_FALSE(
        held.world->obstacles->SegmentBlocked(plan.waypoints[k].local, plan.waypoints[k + 1].local))
        << "leg " << k;
  }
  EXPECT_EQ(plan.waypoints.back().lon_lat.lon_deg, request.goals.back().x());

  GotoListOptions options;
  options.list_number = 90;
  options.max_waypoints_per_file = 4;
  const Result<std::vector<GotoFile>> files = WriteGotoLists(plan, options);
  ASSERT_TRUE(files.ok()) << files.status().ToString();
  std::size_t next = 1;  // the files hold the waypoints after the start, in order
  for (const GotoFile& file : *files) {
    const Result<GotoList> back = ParseGotoList(file.text, file.file_name);
    ASSERT_TRUE(back.ok()) << back.status().ToString();
    for (const LonLat& p : back->waypoints) {
      ASSERT_LT(next, plan.waypoints.size());
      // DDMM.MMMM keeps 1e-4 minutes: 1.7e-6 degrees.
      EXPECT_NEAR(p.lon_deg, plan.waypoints[next].lon_lat.lon_deg, 1e-6) << next;
      EXPECT_NEAR(p.lat_deg, plan.waypoints[next].lon_lat.lat_deg, 1e-6) << next;
      ++next;
    }
  }
  EXPECT_EQ(next, plan.waypoints.size());
}

// The French coast file's deepest level is 92.3 m and a Slocum dives to 200 m by default: the
// plan says that the currents below 92.3 m are held at that level's values (the CLI prints plan
// warnings). A dive within the file's levels plans without that warning.
TEST(MissionTest, ADiveBelowTheDeepestLevelIsAWarningInThePlan) {
  const std::string french = kOceanDir + "dataset_french_coast.nc";
  if (!std::filesystem::exists(french)) GTEST_SKIP() << "no " << french;
  Result<ForecastGrid> grid = LoadForecast(french);
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  const auto& data = *std::get<std::shared_ptr<const ForecastData>>(*grid);
  ASSERT_NEAR(data.depth_m.back(), 92.3, 0.05);
  // A row of five columns with water at every level: start and goal 0.33 degrees apart.
  std::optional<Vec2> start;
  std::optional<Vec2> goal;
  const auto deep = [&](std::size_t j, std::size_t i) {
    for (std::size_t k = 0; k < data.n_depth(); ++k) {
      if (!data.IsWater(k, j, i)) return false;
    }
    return true;
  };
  for (std::size_t j = 0; j < data.n_lat() && !start; ++j) {
    for (std::size_t i = 0; i + 4 < data.n_lon() && !start; ++i) {
      if (deep(j, i) && deep(j, i + 1) && deep(j, i + 2) && deep(j, i + 3) && deep(j, i + 4)) {
        start = Vec2(data.lon_deg[i], data.lat_deg[j]);
        goal = Vec2(data.lon_deg[i + 4], data.lat_deg[j]);
      }
    }
  }
  ASSERT_TRUE(start.has_value()) << "no five deep columns in a row";
  MissionRequest request;
  request.source = ForecastSource{"dataset_french_coast.nc", *grid, {}};
  request.start = *start;
  request.goals = {*goal};
  request.speed = 0.5;
  request.grid_spacing = test_support::SanitizerSpacing(3000.0);
  request.beyond_forecast = BeyondForecast::kHoldLast;
  request.dive = DiveProfile{};  // 200 m

  const MissionResult deep_dive = Planned(request);
  ASSERT_EQ(deep_dive.outcome, MissionOutcome::kReached) << deep_dive.reason;
  EXPECT_THAT(deep_dive.plan.warnings,
              Contains(HasSubstr("the dive to 200 m goes below the deepest level of "
                                 "dataset_french_coast.nc (92.3")));
  EXPECT_THAT(deep_dive.plan.warnings, Contains(HasSubstr("are held at that level's values")));

  request.dive = DiveProfile{.climb_to_m = 0.0, .dive_to_m = 50.0};
  const MissionResult shallow = Planned(request);
  ASSERT_EQ(shallow.outcome, MissionOutcome::kReached) << shallow.reason;
  EXPECT_THAT(shallow.plan.warnings, Not(Contains(HasSubstr("deepest level"))));
}

}  // namespace
}  // namespace zermelo::core
