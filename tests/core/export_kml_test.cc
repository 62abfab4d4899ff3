#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/utc_time.h"
#include "core/formats/kml.h"
#include "tests/core/export_test_plans.h"
#include "tests/core/export_xml_util.h"

namespace zermelo::core {
namespace {

constexpr const char* kKmlNs = "http://www.opengis.net/kml/2.2";
constexpr double kSevenDecimalsTolDeg = 0.5e-7 + 1e-12;

// "lon,lat,alt" tuples separated by whitespace, as KML writes coordinates.
std::vector<std::vector<double>> Tuples(const std::string& text) {
  std::vector<std::vector<double>> out;
  std::istringstream in(text);
  std::string tuple;
  while (in >> tuple) {
    std::vector<double> values;
    std::istringstream parts(tuple);
    std::string part;
    while (std::getline(parts, part, ',')) values.push_back(std::stod(part));
    out.push_back(values);
  }
  return out;
}

TEST(ExportKmlTest, IsWellFormedAndReadsBackTheRouteAndPlacemarks) {
  const Plan plan = export_test::EquatorPlan();
  const Result<std::string> text = WriteKml(plan);
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  const export_test::XmlDoc doc = export_test::ParseXml(*text);
  ASSERT_NE(doc, nullptr) << *text;

  const std::vector<std::string> lines = export_test::XPathStrings(
      doc.get(), kKmlNs, "/p:kml/p:Document/p:Placemark/p:LineString/p:coordinates");
  ASSERT_EQ(lines.size(), 1U);
  const std::vector<std::vector<double>> route = Tuples(lines[0]);
  ASSERT_EQ(route.size(), plan.waypoints.size());
  for (std::size_t k = 0; k < route.size(); ++k) {
    ASSERT_EQ(route[k].size(), 3U);
    EXPECT_NEAR(route[k][0], plan.waypoints[k].lon_lat.lon_deg, kSevenDecimalsTolDeg) << k;
    EXPECT_NEAR(route[k][1], plan.waypoints[k].lon_lat.lat_deg, kSevenDecimalsTolDeg) << k;
    EXPECT_EQ(route[k][2], 0.0);
  }

  const std::vector<std::string> points =
      export_test::XPathStrings(doc.get(), kKmlNs, "//p:Placemark/p:Point/p:coordinates");
  const std::vector<std::string> whens =
      export_test::XPathStrings(doc.get(), kKmlNs, "//p:Placemark[p:Point]/p:TimeStamp/p:when");
  const std::vector<std::string> names =
      export_test::XPathStrings(doc.get(), kKmlNs, "//p:Placemark[p:Point]/p:name");
  ASSERT_EQ(points.size(), plan.waypoints.size());
  ASSERT_EQ(whens.size(), plan.waypoints.size());
  ASSERT_EQ(names.size(), plan.waypoints.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::vector<std::vector<double>> p = Tuples(points[k]);
    ASSERT_EQ(p.size(), 1U);
    EXPECT_NEAR(p[0][0], plan.waypoints[k].lon_lat.lon_deg, kSevenDecimalsTolDeg) << k;
    EXPECT_NEAR(p[0][1], plan.waypoints[k].lon_lat.lat_deg, kSevenDecimalsTolDeg) << k;
    EXPECT_NEAR(*ParseRfc3339(whens[k]), plan.waypoints[k].time, 5e-4) << whens[k];
    EXPECT_EQ(names[k].rfind(k < 10 ? "WP0" + std::to_string(k) : "WP" + std::to_string(k), 0), 0U)
        << names[k];
    EXPECT_EQ(names[k].find("(goal)") != std::string::npos, plan.waypoints[k].is_goal) << names[k];
  }
}

TEST(ExportKmlTest, EscapesMarkupAndControlCharactersInText) {
  Plan plan = export_test::NewportPlan(3);
  plan.field = "a<b>&\"c'\x01</name>";
  plan.warnings = {"]]> <!-- & -->"};
  const Result<std::string> text = WriteKml(plan);
  ASSERT_TRUE(text.ok());
  const export_test::XmlDoc doc = export_test::ParseXml(*text);
  ASSERT_NE(doc, nullptr) << *text;
  const std::vector<std::string> name =
      export_test::XPathStrings(doc.get(), kKmlNs, "/p:kml/p:Document/p:name");
  ASSERT_EQ(name.size(), 1U);
  EXPECT_EQ(name[0], "Zermelo plan over a<b>&\"c'?</name>");
  const std::vector<std::string> about =
      export_test::XPathStrings(doc.get(), kKmlNs, "/p:kml/p:Document/p:description");
  ASSERT_EQ(about.size(), 1U);
  EXPECT_NE(about[0].find("Warning: ]]> <!-- & -->"), std::string::npos) << about[0];
}

}  // namespace
}  // namespace zermelo::core
