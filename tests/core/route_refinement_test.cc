#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/graph/obstacles.h"
#include "core/route/refinement.h"
#include "core/route/smoothing.h"
#include "tests/core/route_test_util.h"

namespace zermelo::core {
namespace {

using test_util::kJetCases;

const Box kSquare{Vec2(0, 0), Vec2(10, 10)};

// P1..P3 from the smoothed ZA*TVE path: never slower than the input, within 0.5 % of T* and
// never below it (beyond the edge integration's error).
TEST(RefinePathTest, JetCasesComeWithinHalfAPercentOfTStar) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  const RefinementOptions options;
  for (const test_util::RouteCase& c : kJetCases) {
    const std::vector<PathPoint> graph_path = test_util::JetGraphPath(jet, c);
    ASSERT_FALSE(graph_path.empty()) << c.name;
    const Result<SmoothedPath> smoothed = SmoothPath(graph_path, context);
    ASSERT_TRUE(smoothed.ok()) << smoothed.status().ToString();
    const Result<RefinedPath> refined = RefinePath(smoothed->path, context, options);
    ASSERT_TRUE(refined.ok()) << refined.status().ToString();
    const std::vector<PathPoint>& path = refined->path;
    const double t = path.back().time - c.depart_time;
    EXPECT_LE(path.back().time, smoothed->path.back().time) << c.name;
    EXPECT_LT(t, 1.005 * c.t_star) << c.name;
    EXPECT_GT(t, c.t_star * (1 - 1e-6)) << c.name;
    EXPECT_LE(path.size(), static_cast<std::size_t>(options.max_waypoints)) << c.name;
    EXPECT_EQ(path.front().position, c.start);
    EXPECT_EQ(path.back().position, c.goal);
    EXPECT_EQ(path.front().time, c.depart_time);
    EXPECT_GT(refined->stats.iterations, 0);
    const std::vector<double> times =
        *FlyPolyline(test_util::Positions(path), c.depart_time, context);
    for (std::size_t i = 0; i < path.size(); ++i) EXPECT_EQ(path[i].time, times[i]) << c.name;
  }
}

// In a uniform current the straight line is optimal: a bent path straightens to its time.
TEST(RefinePathTest, BentPathInAUniformCurrentStraightens) {
  const Vec2 w(0.1, -0.05);
  const UniformCurrent current(w, kSquare);
  FlightContext context;
  context.field = &current;
  const Vec2 start(1, 1);
  const Vec2 goal(9, 6);
  const std::vector<PathPoint> bent = {
      {start, 0.0}, {Vec2(3, 5), 0.0}, {Vec2(7, 7), 0.0}, {goal, 0.0}};
  RefinementOptions options;
  options.max_waypoints = 4;
  const Result<RefinedPath> refined = RefinePath(bent, context, options);
  ASSERT_TRUE(refined.ok());
  const Vec2 e = (goal - start).normalized();
  const double along = e.dot(w);
  const double straight =
      (goal - start).norm() / (along + std::sqrt(along * along + 0.25 - w.squaredNorm()));
  EXPECT_EQ(refined->path.size(), 4U);
  EXPECT_GE(refined->path.back().time, straight * (1 - 1e-12));
  EXPECT_LT(refined->path.back().time, straight * (1 + 1e-4));
  EXPECT_LT(refined->path.back().time, FlyPolyline(test_util::Positions(bent), 0, context)->back());
}

TEST(RefinePathTest, RespectsMaxWaypointsAndKeepsALargerInputsCount) {
  const UniformCurrent current(Vec2(0.1, 0), kSquare);
  FlightContext context;
  context.field = &current;
  const std::vector<PathPoint> two = {{Vec2(1, 1), 0.0}, {Vec2(9, 2), 0.0}};
  RefinementOptions options;
  options.max_waypoints = 3;
  const Result<RefinedPath> refined = RefinePath(two, context, options);
  ASSERT_TRUE(refined.ok());
  EXPECT_LE(refined->path.size(), 3U);
  // Already optimal: the result is no slower than the input.
  EXPECT_LE(refined->path.back().time, FlyPolyline({Vec2(1, 1), Vec2(9, 2)}, 0, context)->back());

  const std::vector<PathPoint> five = {{Vec2(1, 1), 0.0},
                                       {Vec2(3, 3), 0.0},
                                       {Vec2(5, 1), 0.0},
                                       {Vec2(7, 3), 0.0},
                                       {Vec2(9, 1), 0.0}};
  const double five_time = FlyPolyline(test_util::Positions(five), 0, context)->back();
  // The BFGS alone moves the input's waypoints and keeps their count.
  options.optimal_control = false;
  const Result<RefinedPath> kept = RefinePath(five, context, options);
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(kept->path.size(), 5U);
  EXPECT_LT(kept->path.back().time, five_time);
  // The control route has at most max_waypoints: here the straight line, which wins.
  options.optimal_control = true;
  const Result<RefinedPath> control = RefinePath(five, context, options);
  ASSERT_TRUE(control.ok());
  EXPECT_EQ(control->stats.control, ControlSeed::kUsed);
  EXPECT_LE(control->path.size(), 3U);
  EXPECT_LE(control->path.back().time, kept->path.back().time);
}

TEST(RefinePathTest, NoLegTouchesAnObstacle) {
  const UniformCurrent current(Vec2(0.1, 0.0), kSquare);
  const DiscObstacles island({{Vec2(5, 5), 1.3}});
  FlightContext context;
  context.field = &current;
  context.obstacles = &island;
  // A wide detour around the island; the optimum hugs it.
  const std::vector<PathPoint> detour = {
      {Vec2(1, 4.5), 0.0}, {Vec2(3, 8), 0.0}, {Vec2(7, 8), 0.0}, {Vec2(9, 5.5), 0.0}};
  RefinementOptions options;
  options.max_waypoints = 8;
  const Result<RefinedPath> refined = RefinePath(detour, context, options);
  ASSERT_TRUE(refined.ok());
  const std::vector<PathPoint>& path = refined->path;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_FALSE(island.SegmentBlocked(path[i].position, path[i + 1].position)) << "leg " << i;
  }
  const double before = FlyPolyline(test_util::Positions(detour), 0, context)->back();
  EXPECT_LT(path.back().time, 0.95 * before);  // the detour is far from tight
}

TEST(RefinementOptionsTest, ValidateRejectsBadOptionsNamingTheField) {
  EXPECT_TRUE(RefinementOptions{}.Validate().ok());
  RefinementOptions options;
  options.max_waypoints = 1;
  EXPECT_EQ(options.Validate().message(), "max_waypoints: must be at least 2 (got 1)");
  options = {};
  options.max_iterations = 0;
  EXPECT_NE(options.Validate().message().find("max_iterations"), std::string::npos);
  options = {};
  options.relative_tolerance = 0;
  EXPECT_NE(options.Validate().message().find("relative_tolerance"), std::string::npos);
  options.relative_tolerance = std::nan("");
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);

  const UniformCurrent still(Vec2::Zero(), kSquare);
  FlightContext context;
  context.field = &still;
  options.relative_tolerance = -1;
  const std::vector<PathPoint> path = {{Vec2(1, 1), 0.0}, {Vec2(2, 2), 0.0}};
  const Result<RefinedPath> refined = RefinePath(path, context, options);
  EXPECT_EQ(refined.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refined.status().message().find("relative_tolerance"), std::string::npos);
  EXPECT_EQ(RefinePath({{Vec2(1, 1), 0.0}}, context, {}).status().code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace zermelo::core
