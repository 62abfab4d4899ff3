// The refinement seeded by optimal control (core/route/refinement.h) against T*, on the jet.
#include <algorithm>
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
#include "tests/support/jet_hard_cases.h"
#include "tests/support/sanitizers.h"

namespace zermelo::core {
namespace {

// DESIGN.md's P1 to P3 and the generated hard-case set of issue 15 (tests/support/
// jet_hard_cases.h: 42 cases, T* from the global shooting). Under the sanitizers, 10 to 30 times
// slower, P1 to P3 and one generated case (drawn alone, without building the whole set).
std::vector<test_support::JetHardCase> Cases() {
  std::vector<test_support::JetHardCase> cases;
  for (const test_util::RouteCase& c : test_util::kJetCases) {
    test_support::JetHardCase p;
    p.id = -1;
    p.start = c.start;
    p.goal = c.goal;
    p.depart_time = c.depart_time;
    p.t_star = c.t_star;
    cases.push_back(p);
  }
  if (test_support::kSanitized) {
    const Result<test_support::JetHardCase> one =
        test_support::GenerateJetHardCase(test_support::kJetHardCaseSeed, 2);
    EXPECT_TRUE(one.ok()) << one.status().ToString();
    if (one.ok()) cases.push_back(*one);
  } else {
    const std::vector<test_support::JetHardCase>& set = test_support::JetHardCases();
    cases.insert(cases.end(), set.begin(), set.end());
  }
  return cases;
}

// Every case: the refined route, re-flown by refly.h's own integrator, is never slower than the
// graph route (nor the smoothed one) and never faster than T*; the optimal-control time it reports
// is T* (never below it). Where the seed is used, the route is within 0.5 % of T*. It is not used
// where no polyline of at most 16 legs along the optimal trajectory can be held (the optimal
// heading nearly square to the track in current twice the glider's speed): 10 of the set's 42
// cases today; the count may only fall.
TEST(RefineWithControlTest, JetCasesReflyWithinHalfAPercentOfTStar) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  const RefinementOptions options;
  int unflyable = 0;
  for (const test_support::JetHardCase& c : Cases()) {
    const std::string name = c.id < 0 ? "P" : "J" + std::to_string(c.id);
    const test_util::RouteCase route{name, c.start, c.goal, c.depart_time, c.t_star, 0.0};
    const std::vector<PathPoint> graph_path = test_util::JetGraphPath(jet, route);
    if (graph_path.empty()) continue;  // the graph finds no route (J34): nothing to refine
    const Result<SmoothedPath> smoothed = SmoothPath(graph_path, context);
    ASSERT_TRUE(smoothed.ok()) << smoothed.status().ToString();
    const Result<RefinedPath> refined = RefinePath(smoothed->path, context, options);
    ASSERT_TRUE(refined.ok()) << refined.status().ToString();
    const std::vector<PathPoint>& path = refined->path;
    // At most the cap, or the input's count when that is larger (RefinePath's contract).
    EXPECT_LE(path.size(),
              std::max(static_cast<std::size_t>(options.max_waypoints), smoothed->path.size()))
        << name;
    EXPECT_EQ(path.front().position, c.start);
    EXPECT_EQ(path.back().position, c.goal);
    const double refly = bench::ReflyArrivalTime(jet, path, 0.5) - c.depart_time;
    const double graph_refly = bench::ReflyArrivalTime(jet, graph_path, 0.5) - c.depart_time;
    EXPECT_GT(refly, c.t_star * (1 - 1e-9)) << name;
    EXPECT_LE(refly, graph_refly * (1 + 1e-9)) << name;
    EXPECT_LE(path.back().time, smoothed->path.back().time) << name;
    ASSERT_TRUE(refined->stats.control_travel_time.has_value()) << name;
    EXPECT_NEAR(*refined->stats.control_travel_time, c.t_star, 1e-7 * c.t_star) << name;
    EXPECT_GT(*refined->stats.control_travel_time, c.t_star * (1 - 1e-9)) << name;
    EXPECT_LE(*refined->stats.control_travel_time, path.back().time - c.depart_time) << name;
    if (refined->stats.control == ControlSeed::kUnflyable) {
      ++unflyable;
      continue;
    }
    EXPECT_LT(refly, 1.005 * c.t_star)
        << name << " (" << ControlSeedName(refined->stats.control) << ")";
  }
  EXPECT_LE(unflyable, 10);
}

// Without the seed the BFGS alone stays further from T* on a route across the core: the seed is
// what brings it within 0.5 %.
TEST(RefineWithControlTest, TheSeedBeatsTheBfgsAloneAcrossTheCore) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  const test_util::RouteCase c{"across the core", {3.0, -3.0}, {4.0, 3.0}, 0.0, 0.0, 0.0};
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
