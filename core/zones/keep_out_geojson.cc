#include "core/zones/keep_out_geojson.h"

#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/common/format.h"
#include "core/common/safe_text.h"
#include "core/common/status_macros.h"

namespace zermelo::core {
namespace {

using nlohmann::json;

std::string Point(const Vec2& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ")";
}

std::string Indexed(const std::string& path, std::size_t k) {
  return path + "[" + std::to_string(k) + "]";
}

class ZoneReader {
 public:
  ZoneReader(std::string_view source, std::vector<KeepOutZone>& zones)
      : source_(QuoteText(source)), zones_(zones), vertices_(CountZoneVertices(zones)) {}

  Status Error(const std::string& path, const std::string& reason) const {
    return InvalidArgument(source_ + (path.empty() ? "" : ": " + path) + ": " + reason);
  }

  Status Document(const json& doc) {
    if (!doc.is_object()) return Error("", "the GeoJSON must be an object");
    ASSIGN_OR_RETURN(const std::string type, Type(doc, ""));
    if (type == "FeatureCollection") {
      const auto it = doc.find("features");
      if (it == doc.end() || !it->is_array()) return Error("features", "must be an array");
      if (it->empty()) return Error("features", "holds no feature (no zone)");
      for (std::size_t k = 0; k < it->size(); ++k) {
        RETURN_IF_ERROR(Feature((*it)[k], Indexed("features", k)));
      }
      return OkStatus();
    }
    if (type == "Feature") return Feature(doc, "");
    return Geometry(doc, "", "");
  }

 private:
  Result<std::string> Type(const json& object, const std::string& path) const {
    const auto it = object.find("type");
    if (it == object.end() || !it->is_string()) {
      return Error(path, "needs a \"type\" string");
    }
    return it->get<std::string>();
  }

  static std::string Join(const std::string& path, const std::string& child) {
    return path.empty() ? child : path + "." + child;
  }

  Status Feature(const json& feature, const std::string& path) {
    if (!feature.is_object()) return Error(path, "a Feature must be an object");
    ASSIGN_OR_RETURN(const std::string type, Type(feature, path));
    if (type != "Feature") {
      return Error(path, "type " + QuoteText(type) + " where a Feature was expected");
    }
    std::string name;
    if (const auto props = feature.find("properties");
        props != feature.end() && props->is_object()) {
      if (const auto n = props->find("name"); n != props->end() && !n->is_null()) {
        if (!n->is_string()) return Error(Join(path, "properties.name"), "must be a string");
        name = n->get<std::string>();
        if (name.size() > kMaxZoneNameBytes) {
          return Error(Join(path, "properties.name"),
                       "at most " + std::to_string(kMaxZoneNameBytes) + " bytes (got " +
                           std::to_string(name.size()) + ")");
        }
      }
    }
    const auto geometry = feature.find("geometry");
    const std::string geometry_path = Join(path, "geometry");
    if (geometry == feature.end() || geometry->is_null()) {
      return Error(geometry_path, "missing (a keep-out Feature needs a Polygon or MultiPolygon)");
    }
    return Geometry(*geometry, geometry_path, name);
  }

  Status Geometry(const json& geometry, const std::string& path, std::string name) {
    if (!geometry.is_object()) return Error(path, "a geometry must be an object");
    ASSIGN_OR_RETURN(const std::string type, Type(geometry, path));
    const auto coordinates = geometry.find("coordinates");
    const std::string coordinates_path = Join(path, "coordinates");
    KeepOutZone zone;
    if (type == "Polygon") {
      if (coordinates == geometry.end()) return Error(coordinates_path, "missing");
      ASSIGN_OR_RETURN(ZonePolygon polygon, Polygon(*coordinates, coordinates_path));
      zone.polygons.push_back(std::move(polygon));
    } else if (type == "MultiPolygon") {
      if (coordinates == geometry.end()) return Error(coordinates_path, "missing");
      if (!coordinates->is_array() || coordinates->empty()) {
        return Error(coordinates_path, "a MultiPolygon needs an array of at least one polygon");
      }
      for (std::size_t k = 0; k < coordinates->size(); ++k) {
        ASSIGN_OR_RETURN(ZonePolygon polygon,
                         Polygon((*coordinates)[k], Indexed(coordinates_path, k)));
        zone.polygons.push_back(std::move(polygon));
      }
    } else {
      return Error(path, "type " + QuoteText(type) +
                             " is not Polygon or MultiPolygon (a keep-out zone is an area)");
    }
    zone.name = name.empty() ? "zone " + std::to_string(zones_.size() + 1) : std::move(name);
    zones_.push_back(std::move(zone));
    return OkStatus();
  }

  Result<ZonePolygon> Polygon(const json& rings, const std::string& path) {
    if (!rings.is_array() || rings.empty()) {
      return Error(path, "a polygon needs an array of rings (the outer ring first)");
    }
    ZonePolygon polygon;
    for (std::size_t k = 0; k < rings.size(); ++k) {
      ASSIGN_OR_RETURN(ZoneRing ring, Ring(rings[k], Indexed(path, k)));
      polygon.rings.push_back(std::move(ring));
    }
    return polygon;
  }

  Result<ZoneRing> Ring(const json& positions, const std::string& path) {
    if (!positions.is_array()) return Error(path, "a ring must be an array of positions");
    if (positions.size() < 4) {
      return Error(path, "a ring needs at least 4 positions, the last repeating the first (got " +
                             std::to_string(positions.size()) + ")");
    }
    vertices_ += positions.size();
    if (vertices_ > kMaxKeepOutVertices) {
      return Error(path, "the request's zones reach " + std::to_string(vertices_) +
                             " positions, above the limit of " +
                             std::to_string(kMaxKeepOutVertices));
    }
    ZoneRing ring;
    ring.reserve(positions.size());
    for (std::size_t k = 0; k < positions.size(); ++k) {
      const json& p = positions[k];
      if (!p.is_array() || p.size() < 2 || p.size() > 3 || !p[0].is_number() || !p[1].is_number() ||
          (p.size() == 3 && !p[2].is_number())) {
        return Error(Indexed(path, k), "a position must be [x, y] or [x, y, z] numbers");
      }
      const Vec2 v(p[0].get<double>(), p[1].get<double>());
      if (!v.allFinite()) return Error(Indexed(path, k), "must be finite numbers");
      ring.push_back(v);
    }
    if (ring.front() != ring.back()) {
      return Error(path, "the ring is not closed (it starts at " + Point(ring.front()) +
                             " and ends at " + Point(ring.back()) +
                             "; GeoJSON repeats the first position last)");
    }
    return ring;
  }

  std::string source_;
  std::vector<KeepOutZone>& zones_;
  std::size_t vertices_;
};

}  // namespace

std::size_t CountZoneVertices(const std::vector<KeepOutZone>& zones) {
  std::size_t count = 0;
  for (const KeepOutZone& zone : zones) {
    for (const ZonePolygon& polygon : zone.polygons) {
      for (const ZoneRing& ring : polygon.rings) count += ring.size();
    }
  }
  return count;
}

Status ParseKeepOutGeoJson(std::string_view text, std::string_view source,
                           std::vector<KeepOutZone>& zones) {
  if (text.size() > kMaxKeepOutTextBytes) {
    return InvalidArgument(QuoteText(source) + ": " + std::to_string(text.size()) +
                           " bytes, above the limit of " + std::to_string(kMaxKeepOutTextBytes) +
                           " for one keep-out text");
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const std::exception& e) {  // nlohmann reports the byte where parsing failed
    return InvalidArgument(QuoteText(source) + ": not JSON (" + EscapeText(e.what()) + ")");
  }
  // A failed text leaves `zones` as it was.
  std::vector<KeepOutZone> added = zones;
  ZoneReader reader(source, added);
  RETURN_IF_ERROR(reader.Document(doc));
  zones = std::move(added);
  return OkStatus();
}

}  // namespace zermelo::core
