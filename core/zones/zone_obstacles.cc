#include "core/zones/zone_obstacles.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "core/common/format.h"
#include "core/common/safe_text.h"

namespace zermelo::core {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BoxPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using EdgeBox = bg::model::box<BoxPoint>;
using Entry = std::pair<EdgeBox, std::uint32_t>;  // an edge's bounding box and its index

constexpr double kTouchRelative = 1e-9;

EdgeBox BoxOf(const Vec2& a, const Vec2& b) {
  return {BoxPoint(std::min(a.x(), b.x()), std::min(a.y(), b.y())),
          BoxPoint(std::max(a.x(), b.x()), std::max(a.y(), b.y()))};
}

double Orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Closed segments [p1, p2] and [q1, q2] cross, or come within `tolerance` of each other (then
// the nearest approach is at an end point of one of them).
bool SegmentsTouch(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2,
                   double tolerance) {
  const double d1 = Orient(q1, q2, p1);
  const double d2 = Orient(q1, q2, p2);
  const double d3 = Orient(p1, p2, q1);
  const double d4 = Orient(p1, p2, q2);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
      ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
    return true;
  }
  return DistanceToSegment(p1, q1, q2) <= tolerance || DistanceToSegment(p2, q1, q2) <= tolerance ||
         DistanceToSegment(q1, p1, p2) <= tolerance || DistanceToSegment(q2, p1, p2) <= tolerance;
}

EdgeBox Inflated(EdgeBox box, double by) {
  box.min_corner().set<0>(box.min_corner().get<0>() - by);
  box.min_corner().set<1>(box.min_corner().get<1>() - by);
  box.max_corner().set<0>(box.max_corner().get<0>() + by);
  box.max_corner().set<1>(box.max_corner().get<1>() + by);
  return box;
}

struct Edge {
  Vec2 a;
  Vec2 b;
  std::uint32_t ring;  // into Index::rings
};

struct RingInfo {
  std::uint32_t zone;
  std::uint32_t outer;  // the polygon's outer ring (itself for an outer ring)
  std::uint32_t holes;  // for an outer ring: how many holes follow it
};

}  // namespace

struct ZoneObstacles::Index {
  std::vector<Edge> edges;
  std::vector<RingInfo> rings;
  bgi::rtree<Entry, bgi::rstar<16>> tree;
  double max_x = 0.0;  // of every edge: where a point's rightward ray may stop
  // Closer than this to a boundary is on it: kTouchRelative of the coordinates' magnitude, so
  // that rounding in the last bits (a grid vertex computed as 14 x 0.4 against a corner at
  // 5.0 + 0.6) cannot let a leg graze a zone that an exact test would call touched.
  double tolerance = 0.0;
};

ZoneObstacles::ZoneObstacles(std::vector<KeepOutZone> zones) : zones_(std::move(zones)) {
  auto index = std::make_unique<Index>();
  std::vector<Entry> entries;
  index->max_x = -HUGE_VAL;
  double magnitude = 1.0;
  for (std::size_t z = 0; z < zones_.size(); ++z) {
    for (const ZonePolygon& polygon : zones_[z].polygons) {
      const auto outer = static_cast<std::uint32_t>(index->rings.size());
      for (std::size_t r = 0; r < polygon.rings.size(); ++r) {
        const auto ring = static_cast<std::uint32_t>(index->rings.size());
        index->rings.push_back({static_cast<std::uint32_t>(z), outer,
                                r == 0 ? static_cast<std::uint32_t>(polygon.rings.size() - 1) : 0});
        const ZoneRing& points = polygon.rings[r];
        for (std::size_t k = 0; k + 1 < points.size(); ++k) {
          if (points[k] == points[k + 1]) continue;  // a repeated position adds no edge
          entries.emplace_back(BoxOf(points[k], points[k + 1]),
                               static_cast<std::uint32_t>(index->edges.size()));
          index->edges.push_back({points[k], points[k + 1], ring});
          index->max_x = std::max({index->max_x, points[k].x(), points[k + 1].x()});
          magnitude = std::max({magnitude, points[k].cwiseAbs().maxCoeff()});
        }
      }
    }
  }
  index->tolerance = kTouchRelative * magnitude;
  index->tree = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());  // packed
  index_ = std::move(index);
}

ZoneObstacles::~ZoneObstacles() = default;

std::vector<std::size_t> ZoneObstacles::ZonesHolding(const Vec2& p, bool first_only) const {
  std::vector<std::size_t> holding;
  const double tolerance = index_->tolerance;
  if (!(p.x() <= index_->max_x + tolerance)) return holding;
  // Crossing numbers along the ray from p toward +x: a ring holds p when the ray crosses it an
  // odd number of times (half-open in y, so a vertex on the ray counts once). A point on a ring
  // is in the ring's zone, the boundary being the zone's.
  std::vector<std::uint32_t> crossed;
  std::vector<std::uint32_t> on_boundary;
  const EdgeBox ray = Inflated(
      EdgeBox(BoxPoint(p.x(), p.y()), BoxPoint(std::max(p.x(), index_->max_x), p.y())), tolerance);
  for (auto it = index_->tree.qbegin(bgi::intersects(ray)); it != index_->tree.qend(); ++it) {
    const Edge& e = index_->edges[it->second];
    if (DistanceToSegment(p, e.a, e.b) <= tolerance) {
      on_boundary.push_back(index_->rings[e.ring].zone);
      continue;
    }
    if ((e.a.y() > p.y()) != (e.b.y() > p.y())) {
      const double x = e.a.x() + (p.y() - e.a.y()) / (e.b.y() - e.a.y()) * (e.b.x() - e.a.x());
      if (x > p.x()) crossed.push_back(e.ring);
    }
  }
  std::sort(crossed.begin(), crossed.end());
  std::vector<std::uint32_t> odd;  // rings that hold p, ascending
  for (std::size_t k = 0; k < crossed.size();) {
    std::size_t end = k;
    while (end < crossed.size() && crossed[end] == crossed[k]) ++end;
    if ((end - k) % 2 == 1) odd.push_back(crossed[k]);
    k = end;
  }
  for (const std::uint32_t ring : odd) {
    const RingInfo& info = index_->rings[ring];
    if (info.outer != ring) continue;  // a hole: judged with its outer ring
    const auto first_hole = std::upper_bound(odd.begin(), odd.end(), ring);
    const bool in_hole = first_hole != odd.end() && *first_hole <= ring + info.holes;
    if (!in_hole) holding.push_back(info.zone);
  }
  holding.insert(holding.end(), on_boundary.begin(), on_boundary.end());
  std::sort(holding.begin(), holding.end());
  holding.erase(std::unique(holding.begin(), holding.end()), holding.end());
  if (first_only && holding.size() > 1) holding.resize(1);
  return holding;
}

bool ZoneObstacles::PointBlocked(const Vec2& p) const {
  return !ZonesHolding(p, true).empty();
}

bool ZoneObstacles::SegmentBlocked(const Vec2& a, const Vec2& b) const {
  const auto touches = [&](const Entry& entry) {
    const Edge& e = index_->edges[entry.second];
    return SegmentsTouch(a, b, e.a, e.b, index_->tolerance);
  };
  // A segment that meets no boundary lies wholly inside or wholly outside each zone.
  if (index_->tree.qbegin(bgi::intersects(Inflated(BoxOf(a, b), index_->tolerance)) &&
                          bgi::satisfies(touches)) != index_->tree.qend()) {
    return true;
  }
  return PointBlocked(a);
}

std::optional<std::size_t> ZoneObstacles::ZoneAt(const Vec2& p) const {
  const std::vector<std::size_t> holding = ZonesHolding(p, true);
  if (holding.empty()) return std::nullopt;
  return holding.front();
}

std::vector<std::size_t> ZoneObstacles::ZonesTouched(const Vec2& a, const Vec2& b) const {
  std::vector<std::size_t> touched = ZonesHolding(a, false);
  for (auto it = index_->tree.qbegin(bgi::intersects(Inflated(BoxOf(a, b), index_->tolerance)));
       it != index_->tree.qend(); ++it) {
    const Edge& e = index_->edges[it->second];
    if (SegmentsTouch(a, b, e.a, e.b, index_->tolerance)) {
      touched.push_back(index_->rings[e.ring].zone);
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  return touched;
}

Result<std::vector<KeepOutZone>> ToPlanarZones(const std::vector<KeepOutZone>& zones,
                                               const LocalFrame& frame) {
  std::vector<KeepOutZone> planar;
  std::size_t vertices = 0;
  for (const KeepOutZone& zone : zones) {
    KeepOutZone out{zone.name, {}};
    for (const ZonePolygon& polygon : zone.polygons) {
      ZonePolygon projected;
      for (const ZoneRing& ring : polygon.rings) {
        ZoneRing points;
        for (std::size_t k = 0; k < ring.size(); ++k) {
          const Vec2& p = ring[k];
          if (!(std::abs(p.y()) <= 90.0) || !(std::abs(p.x()) <= 360.0)) {
            return InvalidArgument("keep_out: zone " + QuoteText(zone.name) + ": position (" +
                                   FormatNumber(p.x()) + ", " + FormatNumber(p.y()) +
                                   ") is not a longitude within +-360 and a latitude within "
                                   "+-90");
          }
          if (k + 1 == ring.size()) {
            points.push_back(frame.ToLocal({p.x(), p.y()}));
            break;
          }
          // A GeoJSON edge is straight in lon/lat: cut where its bow in the frame is negligible.
          const Vec2& q = ring[k + 1];
          const double low_lat = std::min(std::abs(p.y()), std::abs(q.y()));
          const Vec2 metres = MetresPerDegree(std::min(low_lat, 89.0));
          const double length_m =
              std::hypot((q.x() - p.x()) * metres.x(), (q.y() - p.y()) * metres.y());
          const double pieces = std::max(1.0, std::ceil(length_m / kZoneEdgePieceM));
          vertices += static_cast<std::size_t>(std::min(pieces, 1e9));
          if (vertices > kMaxPlanarZoneVertices) {
            return InvalidArgument("keep_out: zone " + QuoteText(zone.name) +
                                   " is too large: cut into " + FormatNumber(kZoneEdgePieceM) +
                                   " m pieces its rings pass " +
                                   std::to_string(kMaxPlanarZoneVertices) + " positions");
          }
          const auto n = static_cast<int>(pieces);
          for (int i = 0; i < n; ++i) {
            const Vec2 at = p + (q - p) * (static_cast<double>(i) / n);
            points.push_back(frame.ToLocal({at.x(), at.y()}));
          }
        }
        projected.rings.push_back(std::move(points));
      }
      out.polygons.push_back(std::move(projected));
    }
    planar.push_back(std::move(out));
  }
  return planar;
}

std::string ZoneNames(const std::vector<KeepOutZone>& zones,
                      const std::vector<std::size_t>& which) {
  std::string names;
  for (std::size_t k = 0; k < which.size(); ++k) {
    if (k > 0) names += k + 1 == which.size() ? " and " : ", ";
    names += QuoteText(zones[which[k]].name);
  }
  return names;
}

}  // namespace zermelo::core
