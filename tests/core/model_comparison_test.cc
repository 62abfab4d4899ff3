// One mission through several models (core/compare/model_comparison.h) and a route re-flown
// through another model's world (core/compare/route_reflight.h), over the meandering jet: the
// same field with and without an obstacle on the first route, so that every cell of the matrix
// has a value known from physics (a route flown through the same currents takes the same time).
#include "core/compare/model_comparison.h"

#include <cmath>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/thread_pool.h"
#include "core/compare/route_reflight.h"
#include "core/field/analytic_fields.h"
#include "core/graph/obstacles.h"
#include "core/mission/mission.h"
#include "tests/support/stopped_mission.h"

namespace zermelo::core {
namespace {

MissionRequest Jet(std::shared_ptr<const ObstacleMap> obstacles, const std::string& name) {
  MissionRequest request = test_support::JetP1Mission();
  request.refine = false;
  request.source = AnalyticSource{name, std::make_shared<MeanderingJet>(), std::move(obstacles)};
  return request;
}

// A disc on the middle of `plan`'s route, clear of its start and goal.
std::shared_ptr<const ObstacleMap> DiscOnRoute(const Plan& plan) {
  const std::size_t mid = plan.waypoints.size() / 2;
  const Vec2 a = plan.waypoints[mid - 1].local;
  const Vec2 b = plan.waypoints[mid].local;
  return std::make_shared<DiscObstacles>(std::vector<Disc>{{0.5 * (a + b), 0.3}});
}

EdgeCostOptions CostOf(const MissionRequest& request) {
  EdgeCostOptions cost;
  cost.speed = request.speed;
  cost.relative_tolerance = request.tolerance;
  return cost;
}

TEST(ModelComparisonTest, DiagonalIsEachPlanAndTheSameCurrentsGiveTheSameTime) {
  const Result<MissionResult> open = PlanMission(Jet(nullptr, "jet"));
  ASSERT_TRUE(open.ok()) << open.status().message();
  ASSERT_GE(open->plan.waypoints.size(), 3U);
  const std::vector<Result<MissionRequest>> requests = {
      Jet(nullptr, "jet"), Jet(DiscOnRoute(open->plan), "jet-with-disc"),
      Result<MissionRequest>(InvalidArgument("forecast_ids[2]: no forecast 'nosuch'"))};
  ThreadPool pool(2);
  std::mutex mutex;
  std::multiset<std::size_t> reported;
  const ModelComparison comparison =
      CompareModels(requests, &pool, [&](std::size_t k, const Result<MissionResult>&) {
        const std::lock_guard lock(mutex);
        reported.insert(k);
      });
  EXPECT_EQ(reported, (std::multiset<std::size_t>{0, 1, 2})) << "one report per model";
  ASSERT_EQ(comparison.models.size(), 3U);
  ASSERT_TRUE(comparison.models[0].ok());
  ASSERT_TRUE(comparison.models[1].ok());
  EXPECT_FALSE(comparison.models[2].ok()) << "the refused model stays refused";
  const Plan& a = comparison.models[0]->plan;
  const Plan& b = comparison.models[1]->plan;
  EXPECT_GT(b.travel_time, a.travel_time) << "the detour round the disc costs time";

  for (std::size_t k = 0; k < 2; ++k) {
    const RouteFlight& own = comparison.matrix[k][k];
    ASSERT_TRUE(own.arrival) << own.cannot_fly;
    const Plan& plan = comparison.models[k]->plan;
    // The smoother timed the legs in steps of its own: equal to the integration's tolerance.
    EXPECT_NEAR(*own.arrival, plan.arrival_time(), 1e-5 * plan.travel_time)
        << "model " << k << "'s route through its own world is its plan";
  }
  // B's route avoids the disc; through A's (the same currents, no disc) it takes B's time.
  ASSERT_TRUE(comparison.matrix[1][0].arrival) << comparison.matrix[1][0].cannot_fly;
  EXPECT_NEAR(*comparison.matrix[1][0].arrival, b.arrival_time(), 1e-5 * b.travel_time);
  EXPECT_EQ(*comparison.matrix[1][0].arrival, *comparison.matrix[1][1].arrival)
      << "the same flight through the same currents";
  // A's route runs through the disc.
  EXPECT_FALSE(comparison.matrix[0][1].arrival);
  EXPECT_NE(comparison.matrix[0][1].cannot_fly.find("crosses land in jet-with-disc"),
            std::string::npos)
      << comparison.matrix[0][1].cannot_fly;
  // The refused model: no route in its row, no field in its column.
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(comparison.matrix[2][k].cannot_fly.rfind("no route: forecast_ids[2]", 0), 0U)
        << comparison.matrix[2][k].cannot_fly;
    EXPECT_FALSE(comparison.matrix[2][k].arrival);
    EXPECT_EQ(comparison.matrix[k][2].cannot_fly.rfind(k == 2 ? "no route" : "no field", 0), 0U)
        << comparison.matrix[k][2].cannot_fly;
  }
}

TEST(RouteReflightTest, SaysWhyARouteCannotFly) {
  const MissionRequest request = Jet(nullptr, "jet");
  const Result<MissionResult> planned = PlanMission(request);
  ASSERT_TRUE(planned.ok()) << planned.status().message();
  const MissionWorld& world = *planned->world;

  Plan outside = planned->plan;
  outside.waypoints.back().local = Vec2(world.field->Domain().max.x() + 1.0, 0.0);
  outside.waypoints.back().lon_lat = {outside.waypoints.back().local.x(), 0.0};
  const RouteFlight off = ReFlyRoute(outside, world, CostOf(request));
  EXPECT_FALSE(off.arrival);
  EXPECT_NE(off.cannot_fly.find("is outside the area of jet"), std::string::npos) << off.cannot_fly;

  // Against the jet's core at a tenth of its speed, the line cannot be held.
  EdgeCostOptions slow = CostOf(request);
  slow.speed = 0.05;
  const RouteFlight weak = ReFlyRoute(planned->plan, world, slow);
  EXPECT_FALSE(weak.arrival);
  EXPECT_NE(weak.cannot_fly.find("cannot be held against the current of jet"), std::string::npos)
      << weak.cannot_fly;

  const RouteFlight none = ReFlyRoute(Plan{}, world, CostOf(request));
  EXPECT_EQ(none.cannot_fly, "the route has no waypoints");
}

}  // namespace
}  // namespace zermelo::core
