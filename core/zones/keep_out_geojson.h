// Keep-out zones from GeoJSON text (RFC 7946): what `zermelo plan --keep-out FILE.geojson` and
// the request's keep_out field carry.
//
// Accepted: a Polygon or MultiPolygon geometry, a Feature whose geometry is one, or a
// FeatureCollection of such Features. Every Polygon or MultiPolygon (each Feature's, or the bare
// geometry) becomes one zone named by the Feature's properties.name (a string of at most
// kMaxZoneNameBytes) or else "zone N", N counting the zones of the request from 1. Positions are
// [x, y] or [x, y, z] (z ignored), finite; each ring has at least 4 positions and ends where it
// starts; holes follow the outer ring. Winding order is not checked (RFC 7946 says parsers should
// not reject by it). Pure functions, safe from many threads.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "core/common/status.h"
#include "core/zones/keep_out_zone.h"

namespace zermelo::core {

inline constexpr std::size_t kMaxZoneNameBytes = 200;

// Appends the zones of `text` to `zones`. `source` names the text in errors (a file name).
// INVALID_ARGUMENT naming the source (quoted), the place in the document and the reason:
// "'lanes.geojson': features[1].geometry.coordinates[0]: the ring is not closed (it starts at
// (14, 67) and ends at (14.2, 67))", "...: type 'LineString' is not Polygon or MultiPolygon",
// "...: 20001 positions in the request's zones, above the limit of 20000", a text over
// kMaxKeepOutTextBytes, or JSON that does not parse (with the byte where it fails).
Status ParseKeepOutGeoJson(std::string_view text, std::string_view source,
                           std::vector<KeepOutZone>& zones);

// The positions of `zones` together (closing positions included), as kMaxKeepOutVertices counts.
std::size_t CountZoneVertices(const std::vector<KeepOutZone>& zones);

}  // namespace zermelo::core
