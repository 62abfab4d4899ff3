// ZoneObstacles: keep-out zones in a planar frame as the planner's obstacles.
//
// A segment is blocked when it touches a zone (its boundary included, holes' boundaries too) or
// lies inside one; a point when it is in a zone's closed area and not strictly inside one of its
// holes. Within 1e-9 of the coordinates' magnitude (1 mm at 1000 km, 1e-8 over the jet) counts
// as touching, so rounding cannot let a leg graze a corner. Every graph edge, smoothing shortcut
// and refined leg goes through SegmentBlocked, so no leg of a plan can enter a zone. The ring edges
// sit in an R-tree (Boost.Geometry): a segment costs the edges near its bounding box, a point the
// edges its rightward ray crosses. Immutable after construction and thread-safe.
//
// Zones of a forecast mission come in lon/lat and a leg is straight in the mission's local frame
// (core/geo/local_frame.h, azimuthal equidistant). ToPlanarZones maps them: RFC 7946 makes a
// GeoJSON edge a straight line in lon/lat, which is not straight in that frame (at 67 N a 50 km
// east-west edge bows 117 m from the chord, 467 m at 100 km), so every edge is cut into pieces of
// at most kZoneEdgePieceM before projection (bow under 0.05 m at 67 N). A leg itself, straight in
// the frame, departs from the geodesic between its ends by about L^2 r / (12 R^2) for a leg of
// length L at distance r from the frame's centre (R the Earth's radius), measured with
// GeographicLib at 67.3 N: 0.26 m for L = 50 km at r = 50 km, 1.0 m at r = 200 km, 2.0 m for
// L = 100 km at r = 100 km. Those metres, not the frame, bound how close a leg may pass a zone
// and still touch it on the sphere; against zones tens of km across they are nothing.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/geo/local_frame.h"
#include "core/graph/obstacles.h"
#include "core/zones/keep_out_zone.h"

namespace zermelo::core {

// The longest piece, metres, a lon/lat zone edge is cut into before projection.
inline constexpr double kZoneEdgePieceM = 1000.0;
// Ring positions after cutting, over all zones: a memory bound (a zone's perimeter / 1 km).
inline constexpr std::size_t kMaxPlanarZoneVertices = 500000;

// `zones` from (lon_deg, lat_deg) into `frame`, each edge cut as said above. INVALID_ARGUMENT
// naming the zone for a latitude outside [-90, 90] or a longitude outside [-360, 360], or
// when cutting passes kMaxPlanarZoneVertices.
Result<std::vector<KeepOutZone>> ToPlanarZones(const std::vector<KeepOutZone>& zones,
                                               const LocalFrame& frame);

class ZoneObstacles final : public ObstacleMap {
 public:
  // `zones` in the planar frame, rings closed (keep_out_geojson.h checks that).
  explicit ZoneObstacles(std::vector<KeepOutZone> zones);
  ~ZoneObstacles() override;
  ZoneObstacles(const ZoneObstacles&) = delete;
  ZoneObstacles& operator=(const ZoneObstacles&) = delete;

  bool PointBlocked(const Vec2& p) const override;
  bool SegmentBlocked(const Vec2& a, const Vec2& b) const override;

  // The first zone (by index) whose closed area holds p.
  std::optional<std::size_t> ZoneAt(const Vec2& p) const;
  // Every zone the segment touches or lies in, by index, ascending.
  std::vector<std::size_t> ZonesTouched(const Vec2& a, const Vec2& b) const;
  const std::vector<KeepOutZone>& zones() const { return zones_; }

 private:
  struct Index;
  // Every zone whose closed area holds p, ascending; at most the first when `first_only`.
  std::vector<std::size_t> ZonesHolding(const Vec2& p, bool first_only) const;

  std::vector<KeepOutZone> zones_;
  std::unique_ptr<const Index> index_;  // the R-tree, whose type stays out of this header
};

// "'A'", "'A' and 'B'", "'A', 'B' and 'C'": zones as messages name them.
std::string ZoneNames(const std::vector<KeepOutZone>& zones, const std::vector<std::size_t>& which);

}  // namespace zermelo::core
