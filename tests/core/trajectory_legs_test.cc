#include "core/control/trajectory_legs.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

// A half circle of radius 1 from (1, 0) to (-1, 0), one point per `step` of time.
std::vector<TrajectoryPoint> HalfCircle(int points) {
  std::vector<TrajectoryPoint> arc;
  for (int i = 0; i < points; ++i) {
    const double a = std::numbers::pi * i / (points - 1);
    arc.push_back({static_cast<double>(i), Vec2(std::cos(a), std::sin(a)), a});
  }
  return arc;
}

// The largest distance from a trajectory point to the polyline through `indices`.
double MaxDeviation(const std::vector<TrajectoryPoint>& arc, const std::vector<std::size_t>& idx) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < idx.size(); ++k) {
    const Vec2 a = arc[idx[k]].position;
    const Vec2 d = arc[idx[k + 1]].position - a;
    for (std::size_t i = idx[k]; i <= idx[k + 1]; ++i) {
      const double f = std::clamp((arc[i].position - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      worst = std::max(worst, (arc[i].position - (a + f * d)).norm());
    }
  }
  return worst;
}

TEST(TrajectoryWaypointsTest, AStraightTrajectoryIsOneLeg) {
  std::vector<TrajectoryPoint> line;
  for (int i = 0; i <= 10; ++i) line.push_back({0.1 * i, Vec2(i, 2.0 * i), 1.1});
  const std::vector<std::size_t> indices = TrajectoryWaypoints(line, 16, 1e-9);
  EXPECT_EQ(indices, (std::vector<std::size_t>{0, 10}));
}

TEST(TrajectoryWaypointsTest, KeepsTheEndsAndTheCap) {
  const std::vector<TrajectoryPoint> arc = HalfCircle(201);
  for (const int cap : {2, 3, 5, 16}) {
    const std::vector<std::size_t> indices = TrajectoryWaypoints(arc, cap, 0.0);
    ASSERT_EQ(indices.size(), static_cast<std::size_t>(cap)) << cap;
    EXPECT_EQ(indices.front(), 0U);
    EXPECT_EQ(indices.back(), 200U);
    EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end()));
  }
  // Three points on a half circle: the furthest from the chord is its top.
  EXPECT_EQ(TrajectoryWaypoints(arc, 3, 0.0)[1], 100U);
}

// A chord of angle a on the unit circle strays 1 - cos(a / 2) from it: within the tolerance the
// greedy split stops early, and the polyline keeps to it.
TEST(TrajectoryWaypointsTest, StopsOnceEveryPointIsWithinTheTolerance) {
  const std::vector<TrajectoryPoint> arc = HalfCircle(1025);
  const double tolerance = 1e-3;
  const std::vector<std::size_t> indices = TrajectoryWaypoints(arc, 1000, tolerance);
  EXPECT_LE(MaxDeviation(arc, indices), tolerance);
  // Legs of pi / 32 stray 1.2e-3 (too far), of pi / 64 3.0e-4: 65 points do, fewer cannot.
  EXPECT_GT(indices.size(), 33U);
  EXPECT_LE(indices.size(), 65U);
}

TEST(SplitTrajectoryLegTest, SplitsMidwayInTime) {
  std::vector<TrajectoryPoint> points;
  for (const double t : {0.0, 1.0, 2.0, 6.0, 7.0, 10.0}) points.push_back({t, Vec2(t, 0), 0});
  std::vector<std::size_t> indices = {0, 5};
  ASSERT_TRUE(SplitTrajectoryLeg(points, indices, 0));
  EXPECT_EQ(indices, (std::vector<std::size_t>{0, 3, 5}));  // t = 6 is nearest 5
  ASSERT_TRUE(SplitTrajectoryLeg(points, indices, 1));
  EXPECT_EQ(indices, (std::vector<std::size_t>{0, 3, 4, 5}));
  EXPECT_FALSE(SplitTrajectoryLeg(points, indices, 2));  // nothing between 4 and 5
  EXPECT_FALSE(SplitTrajectoryLeg(points, indices, 3));  // no such leg
}

}  // namespace
}  // namespace zermelo::core
