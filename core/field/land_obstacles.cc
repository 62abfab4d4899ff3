#include "core/field/land_obstacles.h"

#include <cmath>
#include <limits>
#include <utility>

namespace zermelo::core {
namespace {

constexpr double kStraightness = 1e-3;  // cells
constexpr int kMaxSplits = 12;

}  // namespace

LandObstacles::LandObstacles(const GriddedCurrentField& field, double depth_m,
                             std::shared_ptr<const NavigableWater> limits)
    : field_(&field), level_(field.NearestLevel(depth_m)), limits_(std::move(limits)) {}

bool LandObstacles::CellIsLand(std::int64_t x, std::int64_t y) const {
  if (x < 0 || y < 0 || x >= static_cast<std::int64_t>(field_->n_x()) ||
      y >= static_cast<std::int64_t>(field_->n_y())) {
    return true;
  }
  const auto ux = static_cast<std::size_t>(x);
  const auto uy = static_cast<std::size_t>(y);
  return !field_->IsWaterNode(level_, ux, uy) || (limits_ && limits_->Blocked(ux, uy));
}

bool LandObstacles::PointBlocked(const Vec2& p) const {
  double fx = 0.0;
  double fy = 0.0;
  if (!field_->LocateIndex(p, fx, fy)) return true;
  return CellIsLand(std::lround(fx), std::lround(fy));
}

std::string LandObstacles::LimitReason(const Vec2& p) const {
  double fx = 0.0;
  double fy = 0.0;
  if (!limits_ || !field_->LocateIndex(p, fx, fy)) return {};
  const std::int64_t x = std::lround(fx);
  const std::int64_t y = std::lround(fy);
  if (x < 0 || y < 0) return {};
  return limits_->Reason(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
}

bool LandObstacles::SegmentBlocked(const Vec2& a, const Vec2& b) const {
  Vec2 ia;
  Vec2 ib;
  if (!field_->LocateIndex(a, ia.x(), ia.y()) || !field_->LocateIndex(b, ib.x(), ib.y())) {
    return true;
  }
  return IndexSegmentBlocked(a, b, ia, ib, 0);
}

bool LandObstacles::IndexSegmentBlocked(const Vec2& a, const Vec2& b, const Vec2& ia,
                                        const Vec2& ib, int depth) const {
  const Vec2 mid = 0.5 * (a + b);
  Vec2 imid;
  if (!field_->LocateIndex(mid, imid.x(), imid.y())) return true;
  if (depth < kMaxSplits && (imid - 0.5 * (ia + ib)).norm() > kStraightness) {
    return IndexSegmentBlocked(a, mid, ia, imid, depth + 1) ||
           IndexSegmentBlocked(mid, b, imid, ib, depth + 1);
  }
  // Nearest-node cells are the unit squares around integer nodes: shift by half a cell so that
  // they become [X, X + 1) x [Y, Y + 1) and walk them.
  const Vec2 p0 = ia + Vec2(0.5, 0.5);
  const Vec2 p1 = ib + Vec2(0.5, 0.5);
  auto x = static_cast<std::int64_t>(std::floor(p0.x()));
  auto y = static_cast<std::int64_t>(std::floor(p0.y()));
  const auto x_end = static_cast<std::int64_t>(std::floor(p1.x()));
  const auto y_end = static_cast<std::int64_t>(std::floor(p1.y()));
  const Vec2 d = p1 - p0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::int64_t step_x = d.x() > 0.0 ? 1 : -1;
  const std::int64_t step_y = d.y() > 0.0 ? 1 : -1;
  // Parameter along the segment of the next vertical / horizontal cell boundary, and per cell.
  const double delta_x = d.x() != 0.0 ? std::abs(1.0 / d.x()) : kInf;
  const double delta_y = d.y() != 0.0 ? std::abs(1.0 / d.y()) : kInf;
  double next_x = d.x() > 0.0   ? (static_cast<double>(x + 1) - p0.x()) * delta_x
                  : d.x() < 0.0 ? (p0.x() - static_cast<double>(x)) * delta_x
                                : kInf;
  double next_y = d.y() > 0.0   ? (static_cast<double>(y + 1) - p0.y()) * delta_y
                  : d.y() < 0.0 ? (p0.y() - static_cast<double>(y)) * delta_y
                                : kInf;
  if (CellIsLand(x, y)) return true;
  const std::int64_t cells = std::abs(x_end - x) + std::abs(y_end - y);
  for (std::int64_t n = 0; n < cells; ++n) {
    // Through a cell corner both neighbours are tested, so the walk never slips diagonally
    // between two land cells.
    if (next_x < next_y) {
      x += step_x;
      next_x += delta_x;
    } else if (next_y < next_x) {
      y += step_y;
      next_y += delta_y;
    } else {
      if (CellIsLand(x + step_x, y) || CellIsLand(x, y + step_y)) return true;
      x += step_x;
      y += step_y;
      next_x += delta_x;
      next_y += delta_y;
      ++n;
    }
    if (CellIsLand(x, y)) return true;
  }
  return false;
}

}  // namespace zermelo::core
