// Keep-out zones from GeoJSON: the shapes accepted, the names given, and each bad text refused
// with the source, the place and the reason. Then ZoneObstacles on a zone with a hole.
#include "core/zones/keep_out_geojson.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/zones/zone_obstacles.h"

namespace zermelo::core {
namespace {

using ::testing::HasSubstr;

const char* const kSquareWithHole = R"({"type": "Polygon", "coordinates": [
  [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]],
  [[1, 1], [1, 3], [3, 3], [3, 1], [1, 1]]]})";

TEST(KeepOutGeoJsonTest, ReadsEveryAcceptedShapeAndNamesTheZones) {
  std::vector<KeepOutZone> zones;
  ASSERT_TRUE(ParseKeepOutGeoJson(kSquareWithHole, "a.geojson", zones).ok());
  const std::string collection = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "lane"}, "geometry": {"type": "MultiPolygon",
      "coordinates": [[[[10, 0], [11, 0], [11, 1], [10, 0]]], [[[20, 0], [21, 0], [21, 1, 5],
      [20, 0]]]]}},
    {"type": "Feature", "properties": null, "geometry": {"type": "Polygon",
      "coordinates": [[[30, 0], [31, 0], [31, 1], [30, 0]]]}}]})";
  ASSERT_TRUE(ParseKeepOutGeoJson(collection, "b.geojson", zones).ok());
  ASSERT_EQ(zones.size(), 3U);
  EXPECT_EQ(zones[0].name, "zone 1");
  ASSERT_EQ(zones[0].polygons.size(), 1U);
  EXPECT_EQ(zones[0].polygons[0].rings.size(), 2U);  // the hole kept
  EXPECT_EQ(zones[1].name, "lane");
  EXPECT_EQ(zones[1].polygons.size(), 2U);
  EXPECT_EQ(zones[2].name, "zone 3");  // counted across the request's texts
  EXPECT_EQ(CountZoneVertices(zones), 10U + 8U + 4U);
}

Status Parsed(const std::string& text) {
  std::vector<KeepOutZone> zones;
  return ParseKeepOutGeoJson(text, "bad.geojson", zones);
}

TEST(KeepOutGeoJsonTest, RefusesBadTextsNamingTheSourcePlaceAndReason) {
  const Status open_ring = Parsed(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Polygon",
     "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1]]]}}]})");
  EXPECT_EQ(open_ring.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(open_ring.message(), HasSubstr("'bad.geojson': features[0].geometry.coordinates[0]: "
                                             "the ring is not closed (it starts at (0, 0) and ends "
                                             "at (0, 1)"));

  const Status line = Parsed(R"({"type": "LineString", "coordinates": [[0, 0], [1, 1]]})");
  EXPECT_THAT(line.message(), HasSubstr("type 'LineString' is not Polygon or MultiPolygon"));
  const Status point_feature =
      Parsed(R"({"type": "Feature", "geometry": {"type": "Point", "coordinates": [0, 0]}})");
  EXPECT_THAT(point_feature.message(), HasSubstr("geometry: type 'Point' is not Polygon"));
  EXPECT_THAT(Parsed(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 0]]]})").message(),
              HasSubstr("coordinates[0]: a ring needs at least 4 positions"));
  EXPECT_THAT(Parsed(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, "x"], [1, 1], [0, 0]]]})")
                  .message(),
              HasSubstr("coordinates[0][1]: a position must be [x, y] or [x, y, z] numbers"));
  EXPECT_THAT(Parsed(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0]],)").message(),
              HasSubstr("'bad.geojson': not JSON ("));
  EXPECT_THAT(
      Parsed(R"({"type": "Feature", "properties": {"name": 7}, "geometry": null})").message(),
      HasSubstr("properties.name: must be a string"));
  EXPECT_THAT(Parsed(R"({"type": "FeatureCollection", "features": []})").message(),
              HasSubstr("features: holds no feature"));

  // Too many vertices: one ring just past the request's limit.
  std::string ring = "[[0, 0]";
  for (std::size_t k = 1; k + 1 < kMaxKeepOutVertices + 1; ++k) {
    ring += ", [" + std::to_string(k) + ", " + std::to_string(k % 2) + "]";
  }
  ring += ", [0, 0]]";
  const Status many = Parsed(R"({"type": "Polygon", "coordinates": [)" + ring + "]}");
  EXPECT_THAT(many.message(),
              HasSubstr("positions, above the limit of " + std::to_string(kMaxKeepOutVertices)));
  const Status huge = Parsed(std::string(kMaxKeepOutTextBytes + 1, ' '));
  EXPECT_THAT(huge.message(), HasSubstr("above the limit of"));

  // A failed text leaves the zones read before it.
  std::vector<KeepOutZone> zones;
  ASSERT_TRUE(ParseKeepOutGeoJson(kSquareWithHole, "a", zones).ok());
  EXPECT_FALSE(ParseKeepOutGeoJson("[]", "b", zones).ok());
  EXPECT_EQ(zones.size(), 1U);
}

TEST(ZoneObstaclesTest, HolesAreWaterAndBoundariesBelongToTheZone) {
  std::vector<KeepOutZone> zones;
  ASSERT_TRUE(ParseKeepOutGeoJson(kSquareWithHole, "a", zones).ok());
  const ZoneObstacles map(zones);
  EXPECT_TRUE(map.PointBlocked({0.5, 0.5}));
  EXPECT_FALSE(map.PointBlocked({2.0, 2.0}));  // in the hole
  EXPECT_TRUE(map.PointBlocked({1.0, 2.0}));   // on the hole's edge
  EXPECT_TRUE(map.PointBlocked({4.0, 0.0}));   // a corner
  EXPECT_FALSE(map.PointBlocked({5.0, 2.0}));
  EXPECT_FALSE(map.PointBlocked({-1.0, 0.0}));  // level with an edge, outside
  EXPECT_EQ(map.ZoneAt({0.5, 0.5}), 0U);
  EXPECT_FALSE(map.SegmentBlocked({1.5, 1.5}, {2.5, 2.5}));  // inside the hole
  EXPECT_TRUE(map.SegmentBlocked({2.0, 2.0}, {5.0, 2.0}));   // out of the hole, across the zone
  EXPECT_TRUE(map.SegmentBlocked({0.2, 0.2}, {0.8, 0.8}));   // wholly inside
  EXPECT_TRUE(map.SegmentBlocked({-1.0, 4.0}, {5.0, 4.0}));  // along the top edge
  EXPECT_TRUE(map.SegmentBlocked({-1.0, 5.0}, {4.0, 4.0}));  // touching a corner
  EXPECT_FALSE(map.SegmentBlocked({-1.0, 5.0}, {5.0, 5.0}));
  EXPECT_EQ(map.ZonesTouched({-1.0, 2.0}, {5.0, 2.0}), std::vector<std::size_t>{0});
  EXPECT_EQ(ZoneNames(zones, {0}), "'zone 1'");
}

}  // namespace
}  // namespace zermelo::core
