// LandObstacles: a forecast's land mask as the planner's obstacles.
//
// Land model: a point is water when the grid node nearest to it (in the grid's index space) is
// water at the chosen level; so the coastline runs halfway between a water node and a land node,
// and every water point has at least one water corner for the interpolation. Off the grid counts
// as land. A segment is blocked when any of the nearest-node cells it passes through is land:
// an exact cell walk (Amanatides-Woo) of the segment's image in index space, which is split in
// halves until each piece is straight there to 1e-3 of a cell (local metres map to grid indices
// almost, but not exactly, linearly). With NavigableWater, the water nodes it refuses (too
// shallow, too near the coast) are land to this map too. Immutable; safe to share between
// threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "core/field/gridded_field.h"
#include "core/field/navigable_water.h"
#include "core/graph/obstacles.h"

namespace zermelo::core {

class LandObstacles final : public ObstacleMap {
 public:
  // Land at the level of `field` nearest to depth_m. `field` must outlive this map.
  // `limits` (may be null) is over the same field.
  LandObstacles(const GriddedCurrentField& field, double depth_m,
                std::shared_ptr<const NavigableWater> limits = nullptr);

  bool PointBlocked(const Vec2& p) const override;
  bool SegmentBlocked(const Vec2& a, const Vec2& b) const override;
  // Why the limits refuse p's node (NavigableWater::Reason); empty when they do not, when it is
  // land or off the grid, or without limits.
  std::string LimitReason(const Vec2& p) const;

 private:
  bool IndexSegmentBlocked(const Vec2& a, const Vec2& b, const Vec2& ia, const Vec2& ib,
                           int depth) const;
  bool CellIsLand(std::int64_t x, std::int64_t y) const;

  const GriddedCurrentField* field_;
  std::size_t level_;
  std::shared_ptr<const NavigableWater> limits_;
};

}  // namespace zermelo::core
