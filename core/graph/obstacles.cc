#include "core/graph/obstacles.h"

#include <algorithm>

namespace zermelo::core {

double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

bool DiscObstacles::PointBlocked(const Vec2& p) const {
  return std::any_of(discs_.begin(), discs_.end(),
                     [&](const Disc& d) { return (p - d.centre).norm() <= d.radius; });
}

bool DiscObstacles::SegmentBlocked(const Vec2& a, const Vec2& b) const {
  return std::any_of(discs_.begin(), discs_.end(),
                     [&](const Disc& d) { return DistanceToSegment(d.centre, a, b) <= d.radius; });
}

bool UnionObstacles::PointBlocked(const Vec2& p) const {
  return (first_ && first_->PointBlocked(p)) || (second_ && second_->PointBlocked(p));
}

bool UnionObstacles::SegmentBlocked(const Vec2& a, const Vec2& b) const {
  return (first_ && first_->SegmentBlocked(a, b)) || (second_ && second_->SegmentBlocked(a, b));
}

}  // namespace zermelo::core
