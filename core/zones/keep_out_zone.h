// KeepOutZone: an area no leg of a plan may enter (a shipping lane, a protected area), as read
// from GeoJSON (core/zones/keep_out_geojson.h), and the limits on what a request may hold.
//
// A zone is one or more polygons, each an outer ring and any holes (water the glider may use
// again). Rings are closed (the first position repeats as the last). Coordinates are in the
// request's terms: (lon_deg, lat_deg) over a forecast, the field's own (x, y) over an analytic
// field. A zone is closed: its boundary belongs to it, so a leg that touches a boundary (of the
// outer ring or of a hole) enters the zone.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/common/vec2.h"

namespace zermelo::core {

using ZoneRing = std::vector<Vec2>;  // closed: front() == back(), at least 4 positions

struct ZonePolygon {
  std::vector<ZoneRing> rings;  // rings[0] the outer ring, then the holes
};

struct KeepOutZone {
  std::string name;  // the feature's properties.name, else "zone N" (N from 1 in the request)
  std::vector<ZonePolygon> polygons;
};

// The positions of all a request's zones together, closing ones included. Zones are tested per
// graph edge through an R-tree, so the cost grows with the log of this; the bound keeps the
// parse and the tree small next to a plan (a coastline-quality zone of 1 km detail around a
// 100 km protected area is about 1000 positions).
inline constexpr std::size_t kMaxKeepOutVertices = 20000;
// One zone text (a GeoJSON file), bytes: 20000 positions at 40 bytes each, with room.
inline constexpr std::size_t kMaxKeepOutTextBytes = std::size_t{1} << 20;
// Zone texts (files) per request.
inline constexpr std::size_t kMaxKeepOutTexts = 64;

}  // namespace zermelo::core
