#include <cstddef>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/common/utc_time.h"
#include "core/formats/geojson.h"
#include "tests/core/export_test_plans.h"

namespace zermelo::core {
namespace {

using nlohmann::json;

TEST(ExportGeoJsonTest, ParsesBackAsAFeatureCollectionInLonLatOrder) {
  // West of -90, so a [lat, lon] mix-up cannot pass: |lat| <= 90.
  const Plan plan = export_test::NewportPlan(6);
  const Result<std::string> text = WriteGeoJson(plan);
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  const json doc = json::parse(*text);
  EXPECT_EQ(doc.at("type"), "FeatureCollection");
  const json& features = doc.at("features");
  ASSERT_EQ(features.size(), plan.waypoints.size() + 1);

  const json& route = features[0];
  EXPECT_EQ(route.at("type"), "Feature");
  EXPECT_EQ(route.at("geometry").at("type"), "LineString");
  const json& line = route.at("geometry").at("coordinates");
  ASSERT_EQ(line.size(), plan.waypoints.size());
  for (std::size_t k = 0; k < line.size(); ++k) {
    ASSERT_EQ(line[k].size(), 2U);
    EXPECT_DOUBLE_EQ(line[k][0].get<double>(), plan.waypoints[k].lon_lat.lon_deg);
    EXPECT_DOUBLE_EQ(line[k][1].get<double>(), plan.waypoints[k].lon_lat.lat_deg);
    EXPECT_LT(line[k][0].get<double>(), -90.0);
  }
  const json& props = route.at("properties");
  EXPECT_EQ(props.at("field"), plan.field);
  EXPECT_DOUBLE_EQ(props.at("speed_mps").get<double>(), plan.speed);
  EXPECT_EQ(props.at("depart"), FormatRfc3339(plan.depart_time));
  EXPECT_EQ(props.at("arrival"), FormatRfc3339(plan.arrival_time()));
  EXPECT_NEAR(*ParseRfc3339(props.at("arrival").get<std::string>()), plan.arrival_time(), 5e-4);
  EXPECT_DOUBLE_EQ(props.at("travel_time_s").get<double>(), plan.travel_time);
  ASSERT_EQ(props.at("warnings").size(), plan.warnings.size());
  EXPECT_EQ(props.at("warnings")[0], plan.warnings[0]);

  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    const json& point = features[k + 1];
    const PlanWaypoint& w = plan.waypoints[k];
    EXPECT_EQ(point.at("geometry").at("type"), "Point");
    EXPECT_DOUBLE_EQ(point.at("geometry").at("coordinates")[0].get<double>(), w.lon_lat.lon_deg);
    EXPECT_DOUBLE_EQ(point.at("geometry").at("coordinates")[1].get<double>(), w.lon_lat.lat_deg);
    const json& p = point.at("properties");
    EXPECT_EQ(p.at("index").get<std::size_t>(), k);
    EXPECT_EQ(p.at("is_goal").get<bool>(), w.is_goal);
    EXPECT_NEAR(*ParseRfc3339(p.at("time").get<std::string>()), w.time, 5e-4);
    EXPECT_DOUBLE_EQ(p.at("time_unix_s").get<double>(), w.time);
    EXPECT_EQ(p.contains("leg_duration_s"), k > 0);
    if (k > 0) {
      EXPECT_DOUBLE_EQ(p.at("leg_duration_s").get<double>(), plan.legs[k - 1].duration);
      EXPECT_DOUBLE_EQ(p.at("heading_deg").get<double>(), plan.legs[k - 1].heading_deg);
      EXPECT_DOUBLE_EQ(p.at("current_east_mps").get<double>(), plan.legs[k - 1].mean_current.x());
    }
  }
}

TEST(ExportGeoJsonTest, TextThatIsNotUtf8IsReplacedNotThrown) {
  Plan plan = export_test::NewportPlan(3);
  plan.field = "bad\xff byte";
  const Result<std::string> text = WriteGeoJson(plan);
  ASSERT_TRUE(text.ok());
  const json doc = json::parse(*text);
  EXPECT_EQ(doc.at("features")[0].at("properties").at("field"), "bad\xEF\xBF\xBD byte");
}

}  // namespace
}  // namespace zermelo::core
