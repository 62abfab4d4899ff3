// The refinement seeded by optimal control (core/route/refinement.h) against T*, on the jet.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/control/zermelo_shooting.h"
#include "core/field/analytic_fields.h"
#include "core/graph/obstacles.h"
#include "core/route/refinement.h"
#include "core/route/smoothing.h"
#include "tests/bench/refly.h"
#include "tests/core/route_test_util.h"
#include "tests/support/sanitizers.h"

namespace zermelo::core {
namespace {

// A jet case with T* from the global shooting (core/control, default options: its own horizon,
// not the refinement's bound), or given.
struct ControlCase {
  std::string name;
  Vec2 start;
  Vec2 goal;
  double depart;
  double t_star;  // NaN: solved here
};

// DESIGN.md's P1 to P3, and hard ones: across the core, climbing into it, starting on the core in
// current twice the glider's speed, and a long one along the core.
std::vector<ControlCase> Cases() {
  const double solve = std::nan("");
  std::vector<ControlCase> cases;
  for (const test_util::RouteCase& c : test_util::kJetCases) {
    cases.push_back({std::string(c.name), c.start, c.goal, c.depart, c.t_star});
  }
  cases.push_back({"across the core", {3.0, -3.0}, {4.0, 3.0}, 0.0, solve});
  cases.push_back({"climbing into the core", {2.0, -3.5}, {8.0, 1.085}, 0.0, solve});
  cases.push_back({"start on the core", {1.0, 0.8}, {5.0, -3.0}, 0.0, solve});
  cases.push_back({"along the core", {0.5, 1.2}, {9.5, 1.0}, 10.0, solve});
  if (test_support::kSanitized) cases.resize(4);  // 10 to 30 times slower there: P1..P3 and one
  return cases;
}

double TStar(const MeanderingJet& jet, const ControlCase& c) {
  if (!std::isnan(c.t_star)) return c.t_star;
  ShootingOptions options;
  options.speed = 0.5;
  const Result<OptimalTrajectory> optimum = SolveZermelo(jet, c.start, c.goal, c.depart, options);
  EXPECT_TRUE(optimum.ok()) << c.name << ": " << optimum.status().ToString();
  return optimum.ok() ? optimum->travel_time : std::nan("");
}

// Re-flown by refly.h's own integrator, the refined route is within 0.5 % of T* and never slower
// than the graph route; the optimal-control time it reports is T* (never below it).
TEST(RefineWithControlTest, JetCasesReflyWithinHalfAPercentOfTStar) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  const RefinementOptions options;
  for (const ControlCase& c : Cases()) {
    const double t_star = TStar(jet, c);
    ASSERT_TRUE(std::isfinite(t_star)) << c.name;
    const test_util::RouteCase route{c.name, c.start, c.goal, c.depart, t_star};
    const std::vector<PathPoint> graph_path = test_util::JetGraphPath(jet, route);
    ASSERT_FALSE(graph_path.empty()) << c.name;
    const Result<SmoothedPath> smoothed = SmoothPath(graph_path, context);
    ASSERT_TRUE(smoothed.ok()) << smoothed.status().ToString();
    const Result<RefinedPath> refined = RefinePath(smoothed->path, context, options);
    ASSERT_TRUE(refined.ok()) << refined.status().ToString();
    const std::vector<PathPoint>& path = refined->path;
    EXPECT_LE(path.size(), static_cast<std::size_t>(options.max_waypoints)) << c.name;
    EXPECT_EQ(path.front().position, c.start);
    EXPECT_EQ(path.back().position, c.goal);
    const double refly = bench::ReflyArrivalTime(jet, path, 0.5) - c.depart;
    EXPECT_LT(refly, 1.005 * t_star) << c.name;
    EXPECT_GT(refly, t_star * (1 - 1e-9)) << c.name;
    EXPECT_LE(path.back().time, graph_path.back().time) << c.name;
    EXPECT_LE(path.back().time, smoothed->path.back().time) << c.name;
    ASSERT_TRUE(refined->stats.control_travel_time.has_value()) << c.name;
    EXPECT_NEAR(*refined->stats.control_travel_time, t_star, 1e-7 * t_star) << c.name;
    EXPECT_GT(*refined->stats.control_travel_time, t_star * (1 - 1e-9)) << c.name;
    EXPECT_LE(*refined->stats.control_travel_time, path.back().time - c.depart) << c.name;
    EXPECT_EQ(refined->stats.control, ControlSeed::kUsed) << c.name;
  }
}

// Without the seed the BFGS alone stays further from T* on a route across the core: the seed is
// what brings it within 0.5 %.
TEST(RefineWithControlTest, TheSeedBeatsTheBfgsAloneAcrossTheCore) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  const test_util::RouteCase c{"across the core", {3.0, -3.0}, {4.0, 3.0}, 0.0, 0.0};
  const Result<SmoothedPath> smoothed = SmoothPath(test_util::JetGraphPath(jet, c), context);
  ASSERT_TRUE(smoothed.ok());
  RefinementOptions options;
  options.optimal_control = false;
  const Result<RefinedPath> alone = RefinePath(smoothed->path, context, options);
  options.optimal_control = true;
  const Result<RefinedPath> seeded = RefinePath(smoothed->path, context, options);
  ASSERT_TRUE(alone.ok() && seeded.ok());
  EXPECT_EQ(alone->stats.control, ControlSeed::kOff);
  EXPECT_FALSE(alone->stats.control_travel_time.has_value());
  EXPECT_LT(seeded->path.back().time, alone->path.back().time);
}

// In a uniform current the optimum is the straight line; through an island it is not a route at
// all: the seed is refused (blocked), no optimal-control time is reported, and the BFGS route
// around the island stands.
TEST(RefineWithControlTest, ATrajectoryThroughAnObstacleFallsBack) {
  const UniformCurrent current(Vec2(0.1, 0.0), Box{Vec2(0, 0), Vec2(10, 10)});
  const DiscObstacles island({{Vec2(5, 5), 1.0}});
  FlightContext context;
  context.field = &current;
  context.obstacles = &island;
  const std::vector<PathPoint> around = {
      {Vec2(1, 5), 0.0}, {Vec2(4, 7), 0.0}, {Vec2(6, 7), 0.0}, {Vec2(9, 5), 0.0}};
  const Result<RefinedPath> refined = RefinePath(around, context, RefinementOptions{});
  ASSERT_TRUE(refined.ok()) << refined.status().ToString();
  EXPECT_EQ(refined->stats.control, ControlSeed::kBlocked);
  EXPECT_FALSE(refined->stats.control_travel_time.has_value());
  const std::vector<PathPoint>& path = refined->path;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_FALSE(island.SegmentBlocked(path[i].position, path[i + 1].position)) << "leg " << i;
  }
  EXPECT_LT(path.back().time, FlyPolyline(test_util::Positions(around), 0, context)->back());
}

TEST(RefineWithControlTest, OptionsNameTheirField) {
  RefinementOptions options;
  options.control_deviation = 1.0;
  EXPECT_NE(options.Validate().message().find("control_deviation"), std::string::npos);
  options = {};
  options.control_deviation = std::nan("");
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  options = {};
  options.control_max_trajectories = 255;
  EXPECT_NE(options.Validate().message().find("control_max_trajectories"), std::string::npos);
  options = {};
  options.max_waypoints = kMaxRefinementWaypoints + 1;
  EXPECT_EQ(options.Validate().message(), "max_waypoints: must be at most 256 (got 257)");
  EXPECT_EQ(ControlSeedName(ControlSeed::kNotFaster), "not-faster");
}

}  // namespace
}  // namespace zermelo::core
