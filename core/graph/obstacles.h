// ObstacleMap: what makes a graph edge impassable.
//
// An edge is blocked when any part of its straight segment touches an obstacle, not only its end
// points. Implementations are immutable and thread-safe. The land mask of a forecast is one
// (later); DiscObstacles serves analytic missions and tests.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core/common/vec2.h"

namespace zermelo::core {

class ObstacleMap {
 public:
  virtual ~ObstacleMap() = default;
  virtual bool PointBlocked(const Vec2& p) const = 0;
  virtual bool SegmentBlocked(const Vec2& a, const Vec2& b) const = 0;
};

struct Disc {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
};

// Closed discs: a segment that touches a disc is blocked.
class DiscObstacles final : public ObstacleMap {
 public:
  explicit DiscObstacles(std::vector<Disc> discs) : discs_(std::move(discs)) {}

  bool PointBlocked(const Vec2& p) const override;
  bool SegmentBlocked(const Vec2& a, const Vec2& b) const override;

 private:
  std::vector<Disc> discs_;
};

// Blocked where either map blocks (land and keep-out zones): the one map a search, the smoothing
// and the refinement consult. Either may be null.
class UnionObstacles final : public ObstacleMap {
 public:
  UnionObstacles(std::shared_ptr<const ObstacleMap> first,
                 std::shared_ptr<const ObstacleMap> second)
      : first_(std::move(first)), second_(std::move(second)) {}

  bool PointBlocked(const Vec2& p) const override;
  bool SegmentBlocked(const Vec2& a, const Vec2& b) const override;

 private:
  std::shared_ptr<const ObstacleMap> first_;
  std::shared_ptr<const ObstacleMap> second_;
};

// Distance from p to the segment [a, b].
double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace zermelo::core
