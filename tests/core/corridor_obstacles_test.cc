#include "core/graph/corridor_obstacles.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/graph/grid_graph.h"
#include "core/graph/obstacles.h"

namespace zermelo::core {
namespace {

const Box kArea{Vec2(0, 0), Vec2(10, 6)};

TEST(CorridorObstaclesTest, RasterHoldsExactlyTheVerticesWithinTheWidth) {
  const GridGraph graph = *GridGraph::Create(kArea, 0.25, 2);
  const std::vector<Vec2> line = {Vec2(1, 1), Vec2(5, 4), Vec2(9, 2)};
  const CorridorObstacles corridor(graph, line, 0.8, nullptr);
  std::int64_t inside = 0;
  for (int j = 0; j < graph.ny(); ++j) {
    for (int i = 0; i < graph.nx(); ++i) {
      const Vec2 p = graph.Position(graph.Id(i, j));
      const double d =
          std::min(DistanceToSegment(p, line[0], line[1]), DistanceToSegment(p, line[1], line[2]));
      EXPECT_EQ(corridor.Inside(i, j), d <= 0.8) << i << ", " << j;
      inside += d <= 0.8 ? 1 : 0;
    }
  }
  EXPECT_EQ(corridor.inside_count(), inside);
  EXPECT_GT(inside, 0);
  EXPECT_FALSE(corridor.Inside(-1, 0));
  EXPECT_FALSE(corridor.Inside(0, graph.ny()));
}

TEST(CorridorObstaclesTest, SegmentsLeavingTheCorridorAreBlocked) {
  const GridGraph graph = *GridGraph::Create(kArea, 0.5, 3);
  const CorridorObstacles corridor(graph, {Vec2(1, 3), Vec2(9, 3)}, 1.0, nullptr);
  EXPECT_FALSE(corridor.SegmentBlocked(Vec2(2, 3), Vec2(3.5, 3.5)));
  EXPECT_FALSE(corridor.SegmentBlocked(Vec2(2, 2), Vec2(3.5, 2.5)));  // at the width, inside
  EXPECT_TRUE(corridor.SegmentBlocked(Vec2(2, 3), Vec2(3.5, 4.5)));   // ends outside
  // Both ends inside a bent corridor, the middle outside it.
  const CorridorObstacles bent(graph, {Vec2(1, 1), Vec2(5, 5), Vec2(9, 1)}, 0.6, nullptr);
  EXPECT_TRUE(bent.Inside(2, 2) && bent.Inside(18, 2));
  EXPECT_TRUE(bent.SegmentBlocked(Vec2(1, 1), Vec2(9, 1)));
  EXPECT_TRUE(corridor.SegmentBlocked(Vec2(2, 3), Vec2(12, 3)));  // off the raster
  EXPECT_TRUE(corridor.PointBlocked(Vec2(5, 4.1)));
  EXPECT_FALSE(corridor.PointBlocked(Vec2(5, 3.9)));
}

TEST(CorridorObstaclesTest, BaseObstaclesStillBlock) {
  const GridGraph graph = *GridGraph::Create(kArea, 0.5, 3);
  const DiscObstacles island({{Vec2(5, 3), 0.2}});
  const CorridorObstacles corridor(graph, {Vec2(1, 3), Vec2(9, 3)}, 1.0, &island);
  EXPECT_TRUE(corridor.SegmentBlocked(Vec2(4, 3), Vec2(6, 3)));
  EXPECT_FALSE(corridor.SegmentBlocked(Vec2(4, 3.5), Vec2(6, 3.5)));
  EXPECT_TRUE(corridor.PointBlocked(Vec2(5, 3.1)));
  EXPECT_DOUBLE_EQ(corridor.DistanceToPolyline(Vec2(5, 3.5)), 0.5);
}

}  // namespace
}  // namespace zermelo::core
