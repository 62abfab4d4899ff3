#include "core/graph/grid_graph.h"

#include <cmath>
#include <numeric>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "core/graph/obstacles.h"

namespace zermelo::core {
namespace {

TEST(SectorOffsetsTest, NeighbourCountsAre8And16And32) {
  EXPECT_EQ(SectorOffsets(1).size(), 8U);
  EXPECT_EQ(SectorOffsets(2).size(), 16U);
  EXPECT_EQ(SectorOffsets(3).size(), 32U);
}

TEST(SectorOffsetsTest, OffsetsArePrimitiveDistinctAndSortedByAngle) {
  const std::vector<GridOffset> offsets = SectorOffsets(3);
  std::set<std::pair<int, int>> seen;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const GridOffset& o = offsets[k];
    EXPECT_LE(std::max(std::abs(o.di), std::abs(o.dj)), 3);
    EXPECT_EQ(std::gcd(std::abs(o.di), std::abs(o.dj)), 1);
    EXPECT_TRUE(seen.insert({o.di, o.dj}).second);
    EXPECT_DOUBLE_EQ(o.angle_rad, std::atan2(o.dj, o.di));
    if (k > 0) {
      EXPECT_LT(offsets[k - 1].angle_rad, o.angle_rad);
    }
  }
  // Every direction has its reverse, so the graph is symmetric.
  for (const GridOffset& o : offsets) EXPECT_TRUE(seen.count({-o.di, -o.dj}));
}

TEST(GridGraphTest, CoversTheAreaAnchoredAtItsCorner) {
  const Result<GridGraph> graph = GridGraph::Create({Vec2(0, -4), Vec2(10, 4)}, 0.4, 3);
  ASSERT_TRUE(graph.ok());
  EXPECT_EQ(graph->nx(), 26);
  EXPECT_EQ(graph->ny(), 21);
  EXPECT_TRUE(graph->Position(graph->Id(3, 5)).isApprox(Vec2(1.2, -2.0), 1e-15));
  EXPECT_EQ(graph->Nearest(Vec2(1.25, -1.9)), graph->Id(3, 5));
  EXPECT_EQ(graph->Nearest(Vec2(-5, 50)), graph->Id(0, 20));
}

TEST(GridGraphTest, EdgeCountMatchesEnumeration) {
  const GridGraph graph = *GridGraph::Create({Vec2(0, 0), Vec2(3, 2)}, 0.25, 3);
  std::int64_t enumerated = 0;
  for (VertexId v = 0; v < graph.vertex_count(); ++v) {
    for (int k = 0; k < static_cast<int>(graph.offsets().size()); ++k) {
      if (graph.Neighbour(v, k) >= 0) ++enumerated;
    }
  }
  EXPECT_EQ(graph.EdgeCount(), enumerated);
}

TEST(GridGraphTest, JetReferenceGridAt002HasAboutSixMillionEdges) {
  const GridGraph graph = *GridGraph::Create({Vec2(0, -4), Vec2(10, 4)}, 0.02, 3);
  EXPECT_EQ(graph.vertex_count(), 501 * 401);
  EXPECT_GT(graph.EdgeCount(), 6'000'000);
  EXPECT_LT(graph.EdgeCount(), 6'500'000);
}

TEST(GridGraphTest, RejectsBadSpacingAndSectors) {
  EXPECT_EQ(GridGraph::Create({Vec2(0, 0), Vec2(1, 1)}, 0.0, 3).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(GridGraph::Create({Vec2(0, 0), Vec2(1, 1)}, std::nan(""), 3).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(GridGraph::Create({Vec2(0, 0), Vec2(1, 1)}, 0.1, 0).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(GridGraph::Create({Vec2(0, 0), Vec2(1, 1)}, 1e-9, 3).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(DiscObstaclesTest, BlocksSegmentsThatCrossButNotThoseThatPass) {
  const DiscObstacles discs({{Vec2(1, 1), 0.3}});
  EXPECT_TRUE(discs.PointBlocked(Vec2(1.1, 1.1)));
  EXPECT_FALSE(discs.PointBlocked(Vec2(1.5, 1.0)));
  // Both ends are clear but the middle crosses the disc.
  EXPECT_TRUE(discs.SegmentBlocked(Vec2(0, 1), Vec2(2, 1)));
  EXPECT_TRUE(discs.SegmentBlocked(Vec2(0, 0.75), Vec2(2, 0.75)));
  EXPECT_FALSE(discs.SegmentBlocked(Vec2(0, 0.6), Vec2(2, 0.6)));
  EXPECT_FALSE(discs.SegmentBlocked(Vec2(0, 0), Vec2(0.5, 0.5)));
}

}  // namespace
}  // namespace zermelo::core
