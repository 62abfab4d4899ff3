#include "core/graph/corridor_obstacles.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace zermelo::core {
namespace {

// The vertex index range [first, last] whose coordinates lie within [low, high], clipped to
// [0, n - 1]; empty (first > last) when none does.
std::pair<int, int> IndexRange(double low, double high, double origin, double spacing, int n) {
  const double first = std::ceil((low - origin) / spacing);
  const double last = std::floor((high - origin) / spacing);
  return {static_cast<int>(std::clamp(first, 0.0, static_cast<double>(n))),
          static_cast<int>(std::clamp(last, -1.0, static_cast<double>(n - 1)))};
}

}  // namespace

CorridorObstacles::CorridorObstacles(const GridGraph& graph, std::vector<Vec2> polyline,
                                     double width, const ObstacleMap* base)
    : origin_(graph.origin()),
      spacing_(graph.spacing()),
      nx_(graph.nx()),
      ny_(graph.ny()),
      polyline_(std::move(polyline)),
      width_(width),
      base_(base),
      inside_(static_cast<std::size_t>(graph.vertex_count()), 0) {
  assert(!polyline_.empty());
  // Each segment marks the vertices of its bounding box grown by the width; a lone point is a
  // segment of length zero.
  const std::size_t segments = polyline_.size() > 1 ? polyline_.size() - 1 : 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2& a = polyline_[s];
    const Vec2& b = polyline_[std::min(s + 1, polyline_.size() - 1)];
    const auto [i0, i1] = IndexRange(std::min(a.x(), b.x()) - width_,
                                     std::max(a.x(), b.x()) + width_, origin_.x(), spacing_, nx_);
    const auto [j0, j1] = IndexRange(std::min(a.y(), b.y()) - width_,
                                     std::max(a.y(), b.y()) + width_, origin_.y(), spacing_, ny_);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        auto& cell = inside_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                             static_cast<std::size_t>(i)];
        if (cell != 0) continue;
        const Vec2 p(origin_.x() + i * spacing_, origin_.y() + j * spacing_);
        if (DistanceToSegment(p, a, b) <= width_) {
          cell = 1;
          ++inside_count_;
        }
      }
    }
  }
}

double CorridorObstacles::DistanceToPolyline(const Vec2& p) const {
  if (polyline_.size() == 1) return (p - polyline_.front()).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s + 1 < polyline_.size(); ++s) {
    best = std::min(best, DistanceToSegment(p, polyline_[s], polyline_[s + 1]));
  }
  return best;
}

bool CorridorObstacles::Inside(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return false;
  return inside_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                 static_cast<std::size_t>(i)] != 0;
}

bool CorridorObstacles::NearestInside(const Vec2& p) const {
  const Vec2 cell = (p - origin_) / spacing_;
  // Off the raster by more than half a spacing is outside; lround needs a finite, small value.
  if (!(cell.x() > -0.5 && cell.y() > -0.5 && cell.x() < nx_ - 0.5 && cell.y() < ny_ - 0.5)) {
    return false;
  }
  return Inside(static_cast<int>(std::lround(cell.x())), static_cast<int>(std::lround(cell.y())));
}

bool CorridorObstacles::PointBlocked(const Vec2& p) const {
  if (!(DistanceToPolyline(p) <= width_)) return true;
  return base_ != nullptr && base_->PointBlocked(p);
}

bool CorridorObstacles::SegmentBlocked(const Vec2& a, const Vec2& b) const {
  // Samples at most half a spacing apart: every point of the segment is within a quarter
  // spacing of a sample whose nearest vertex is inside.
  const double steps = std::ceil((b - a).norm() / (0.5 * spacing_));
  const int n = std::max(1, static_cast<int>(std::min(steps, 1.0e6)));
  for (int s = 0; s <= n; ++s) {
    if (!NearestInside(a + (b - a) * (static_cast<double>(s) / n))) return true;
  }
  return base_ != nullptr && base_->SegmentBlocked(a, b);
}

}  // namespace zermelo::core
