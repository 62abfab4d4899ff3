// Planar vectors: positions in the local frame (x east, y north) and velocities.
#pragma once

#include <Eigen/Core>

namespace zermelo::core {

using Vec2 = Eigen::Vector2d;

// An axis-aligned rectangle in the local frame.
struct Box {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();

  bool Contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
};

// A closed time interval in seconds (or dimensionless time for analytic fields).
struct TimeWindow {
  double begin = 0.0;
  double end = 0.0;

  bool Contains(double t) const { return t >= begin && t <= end; }
};

}  // namespace zermelo::core
