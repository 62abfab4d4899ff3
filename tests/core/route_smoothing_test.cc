#include <chrono>
#include <cmath>
#include <stop_token>
#include <vector>

#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/graph/obstacles.h"
#include "core/route/smoothing.h"
#include "tests/core/route_test_util.h"
#include "tests/core/search_test_util.h"

namespace zermelo::core {
namespace {

using test_util::kJetCases;

const Box kSquare{Vec2(0, 0), Vec2(10, 10)};

// P1..P3: never slower than the graph path re-flown, never below T*, and fewer waypoints. The
// graph paths of P2 and P3 ride the jet so closely that no merge of their waypoints arrives any
// sooner (not even ignoring check IV or looking past the first refused merge, both tried): only
// collinear runs merge, and the time stays the graph's (1.0247 and 1.0056 x T*). P1 gains 0.9 %
// and keeps fewer than half the waypoints (the paper's "usually less than half").
TEST(SmoothPathTest, JetCasesAreNoSlowerWithFewerWaypoints) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  for (const test_util::RouteCase& c : kJetCases) {
    const std::vector<PathPoint> graph_path = test_util::JetGraphPath(jet, c);
    ASSERT_GE(graph_path.size(), 3U) << c.name;
    const std::vector<double> graph_times =
        *FlyPolyline(test_util::Positions(graph_path), c.depart_time, context);
    const Result<SmoothedPath> smoothed = SmoothPath(graph_path, context);
    ASSERT_TRUE(smoothed.ok()) << smoothed.status().ToString();
    const std::vector<PathPoint>& path = smoothed->path;
    const double t = path.back().time - c.depart_time;
    const double graph_t = graph_times.back() - c.depart_time;
    EXPECT_LE(t, graph_t * (1 + 1e-7)) << c.name;
    EXPECT_GT(t, c.t_star * (1 - 1e-6)) << c.name;
    EXPECT_LT(t, 1.025 * c.t_star) << c.name;
    EXPECT_LT(path.size(), graph_path.size()) << c.name;
    if (c.name == "P1") {
      EXPECT_LT(t, 1.02 * c.t_star);
      EXPECT_LT(t, graph_t * (1 - 5e-3));
      EXPECT_LT(2 * path.size(), graph_path.size());
    }
    EXPECT_EQ(path.front().position, c.start);
    EXPECT_EQ(path.back().position, c.goal);
    EXPECT_GE(smoothed->stats.passes, 2) << c.name;  // the last pass changes nothing
    // The times are the honest re-flight of the returned waypoints.
    const std::vector<double> times =
        *FlyPolyline(test_util::Positions(path), c.depart_time, context);
    for (std::size_t i = 0; i < path.size(); ++i) EXPECT_EQ(path[i].time, times[i]);
  }
}

TEST(SmoothPathTest, StraightLineInAUniformCurrentCollapsesToTwoPoints) {
  const Vec2 w(0.12, 0.05);
  const UniformCurrent current(w, kSquare);
  const GridGraph graph = *GridGraph::Create(kSquare, 0.5, 2);
  const test_util::Mission m{&current, &graph, nullptr, Vec2(0.7, 1.1), Vec2(9.3, 5.2)};
  const SearchResult found = test_util::RunSearch(m, SearchMethod::kAStarTve);
  ASSERT_GT(found.path.size(), 4U);  // a staircase on the 2-sector stencil
  FlightContext context;
  context.field = &current;
  const Result<SmoothedPath> smoothed = SmoothPath(found.path, context);
  ASSERT_TRUE(smoothed.ok());
  ASSERT_EQ(smoothed->path.size(), 2U);
  const Vec2 e = (m.goal - m.start).normalized();
  const double along = e.dot(w);
  const double ground = along + std::sqrt(along * along + 0.25 - w.squaredNorm());
  EXPECT_NEAR(smoothed->path.back().time, (m.goal - m.start).norm() / ground, 1e-12);
}

TEST(SmoothPathTest, MergedLegsNeverTouchAnObstacle) {
  const UniformCurrent current(Vec2(0.1, 0.0), kSquare);
  const DiscObstacles island({{Vec2(5, 5), 1.3}});
  const GridGraph graph = *GridGraph::Create(kSquare, 0.5, 3);
  const test_util::Mission m{&current, &graph, &island, Vec2(1, 4.5), Vec2(9, 5.5)};
  const SearchResult found = test_util::RunSearch(m, SearchMethod::kAStarTve);
  ASSERT_EQ(found.outcome, SearchOutcome::kReached);
  ASSERT_TRUE(island.SegmentBlocked(m.start, m.goal));  // the straight line is not an option
  FlightContext context;
  context.field = &current;
  context.obstacles = &island;
  const Result<SmoothedPath> smoothed = SmoothPath(found.path, context);
  ASSERT_TRUE(smoothed.ok());
  const std::vector<PathPoint>& path = smoothed->path;
  EXPECT_GE(path.size(), 3U);
  EXPECT_LT(path.size(), found.path.size());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_FALSE(island.SegmentBlocked(path[i].position, path[i + 1].position)) << "leg " << i;
  }
  EXPECT_LE(path.back().time, found.path.back().time * (1 + 1e-7));
  // Without the obstacle the same graph path collapses to the straight line.
  context.obstacles = nullptr;
  EXPECT_EQ(SmoothPath(found.path, context)->path.size(), 2U);
}

TEST(SmoothPathTest, BadInputsAreErrorsThatNameTheField) {
  const UniformCurrent still(Vec2::Zero(), kSquare);
  FlightContext context;
  context.field = &still;
  const Result<SmoothedPath> one = SmoothPath({{Vec2(1, 1), 0.0}}, context);
  EXPECT_EQ(one.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(one.status().message().find("path"), std::string::npos);

  const std::vector<PathPoint> path = {{Vec2(1, 1), 0.0}, {Vec2(2, 2), 3.0}, {Vec2(3, 1), 6.0}};
  FlightContext no_field;
  const Result<SmoothedPath> missing = SmoothPath(path, no_field);
  EXPECT_EQ(missing.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(missing.status().message().find("field"), std::string::npos);

  context.cost.speed = -1;
  EXPECT_EQ(SmoothPath(path, context).status().code(), StatusCode::kInvalidArgument);
  context.cost.speed = 0.5;
  const std::vector<PathPoint> outside = {{Vec2(1, 1), 0.0}, {Vec2(20, 2), 3.0}};
  EXPECT_EQ(SmoothPath(outside, context).status().code(), StatusCode::kInvalidArgument);
}

// A stop keeps the work: the path merged so far, re-flown (here, stopped before the first
// merge, the input re-flown), and the termination says which stop it was.
TEST(SmoothPathTest, AStopReturnsThePathSoFar) {
  const UniformCurrent still(Vec2::Zero(), kSquare);
  FlightContext context;
  context.field = &still;
  context.cost.speed = 0.5;
  const std::vector<PathPoint> path = {{Vec2(1, 1), 0.0}, {Vec2(2, 2), 3.0}, {Vec2(3, 1), 6.0}};
  std::stop_source source;
  source.request_stop();
  const Result<SmoothedPath> cancelled =
      SmoothPath(path, context, StopCondition(source.get_token()));
  ASSERT_TRUE(cancelled.ok()) << cancelled.status().ToString();
  EXPECT_EQ(cancelled->stats.termination, Termination::kCancelled);
  ASSERT_EQ(cancelled->path.size(), 3U);
  // Still water at 0.5: each leg of length sqrt(2) takes 2 sqrt(2), whatever the input's times.
  EXPECT_NEAR(cancelled->path.back().time, 4.0 * std::sqrt(2.0), 1e-6);
  const auto past = StopCondition::Clock::now() - std::chrono::seconds(1);
  const Result<SmoothedPath> late = SmoothPath(path, context, StopCondition::WithDeadline(past));
  ASSERT_TRUE(late.ok());
  EXPECT_EQ(late->stats.termination, Termination::kDeadline);
  const Result<SmoothedPath> done = SmoothPath(path, context);
  ASSERT_TRUE(done.ok());
  EXPECT_EQ(done->stats.termination, Termination::kCompleted);
  EXPECT_EQ(done->path.size(), 2U);  // in still water the straight leg is the fastest
}

}  // namespace
}  // namespace zermelo::core
