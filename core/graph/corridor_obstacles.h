// CorridorObstacles: everything farther than a width from a polyline, plus a base ObstacleMap.
//
// The corridor search (core/search/corridor_search.h) calls SegmentBlocked once per edge, so the
// corridor is rasterised once over the vertices of the graph it serves: a vertex is inside when
// its distance to the polyline is at most `width`. A segment is blocked when a point sampled along
// it every half spacing has its nearest vertex outside (or off the raster), or when the base map
// blocks it; a few table look-ups per edge. PointBlocked uses the exact distance. Immutable after
// construction and thread-safe; the base map must outlive it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/vec2.h"
#include "core/graph/grid_graph.h"
#include "core/graph/obstacles.h"

namespace zermelo::core {

class CorridorObstacles final : public ObstacleMap {
 public:
  // `polyline` needs at least one point; `base` may be null.
  CorridorObstacles(const GridGraph& graph, std::vector<Vec2> polyline, double width,
                    const ObstacleMap* base);

  bool PointBlocked(const Vec2& p) const override;
  bool SegmentBlocked(const Vec2& a, const Vec2& b) const override;

  // Whether the vertex (i, j) of the graph lies in the corridor.
  bool Inside(int i, int j) const;
  std::int64_t inside_count() const { return inside_count_; }
  // Distance from p to the polyline.
  double DistanceToPolyline(const Vec2& p) const;

 private:
  // Whether the vertex nearest to p lies in the corridor (false off the raster).
  bool NearestInside(const Vec2& p) const;

  Vec2 origin_;
  double spacing_;
  int nx_;
  int ny_;
  std::vector<Vec2> polyline_;
  double width_;
  const ObstacleMap* base_;
  std::vector<std::uint8_t> inside_;  // row-major like GridGraph::Id
  std::int64_t inside_count_ = 0;
};

}  // namespace zermelo::core
