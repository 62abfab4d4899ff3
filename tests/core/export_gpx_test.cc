#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/utc_time.h"
#include "core/formats/gpx.h"
#include "tests/core/export_test_plans.h"
#include "tests/core/export_xml_util.h"

namespace zermelo::core {
namespace {

constexpr const char* kGpxNs = "http://www.topografix.com/GPX/1/1";
constexpr double kSevenDecimalsTolDeg = 0.5e-7 + 1e-12;

TEST(ExportGpxTest, IsWellFormedGpx11AndReadsBackTheRoutePoints) {
  const Plan plan = export_test::EquatorPlan();
  const Result<std::string> text = WriteGpx(plan);
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  const export_test::XmlDoc doc = export_test::ParseXml(*text);
  ASSERT_NE(doc, nullptr) << *text;
  EXPECT_EQ(export_test::XPathStrings(doc.get(), kGpxNs, "/p:gpx/@version"),
            std::vector<std::string>{"1.1"});
  EXPECT_EQ(export_test::XPathStrings(doc.get(), kGpxNs, "/p:gpx/p:metadata/p:name"),
            std::vector<std::string>{"Zermelo plan over " + plan.field});
  const std::vector<std::string> desc =
      export_test::XPathStrings(doc.get(), kGpxNs, "/p:gpx/p:metadata/p:desc");
  ASSERT_EQ(desc.size(), 1U);
  EXPECT_NE(desc[0].find(FormatRfc3339(plan.arrival_time())), std::string::npos) << desc[0];

  const std::string rtept = "/p:gpx/p:rte/p:rtept";
  const std::vector<std::string> lats =
      export_test::XPathStrings(doc.get(), kGpxNs, rtept + "/@lat");
  const std::vector<std::string> lons =
      export_test::XPathStrings(doc.get(), kGpxNs, rtept + "/@lon");
  const std::vector<std::string> times =
      export_test::XPathStrings(doc.get(), kGpxNs, rtept + "/p:time");
  const std::vector<std::string> names =
      export_test::XPathStrings(doc.get(), kGpxNs, rtept + "/p:name");
  ASSERT_EQ(lats.size(), plan.waypoints.size());
  ASSERT_EQ(lons.size(), plan.waypoints.size());
  ASSERT_EQ(times.size(), plan.waypoints.size());
  ASSERT_EQ(names.size(), plan.waypoints.size());
  for (std::size_t k = 0; k < lats.size(); ++k) {
    EXPECT_NEAR(std::stod(lats[k]), plan.waypoints[k].lon_lat.lat_deg, kSevenDecimalsTolDeg) << k;
    EXPECT_NEAR(std::stod(lons[k]), plan.waypoints[k].lon_lat.lon_deg, kSevenDecimalsTolDeg) << k;
    EXPECT_NEAR(*ParseRfc3339(times[k]), plan.waypoints[k].time, 5e-4) << times[k];
    EXPECT_EQ(names[k], "WP0" + std::to_string(k));
  }
}

TEST(ExportGpxTest, WritesLongitude180AsMinus180AndEscapesText) {
  Plan plan = export_test::NewportPlan(3);
  plan.waypoints[1].lon_lat.lon_deg = 180.0;
  plan.field = "<&>";
  const Result<std::string> text = WriteGpx(plan);
  ASSERT_TRUE(text.ok());
  const export_test::XmlDoc doc = export_test::ParseXml(*text);
  ASSERT_NE(doc, nullptr) << *text;
  const std::vector<std::string> lons =
      export_test::XPathStrings(doc.get(), kGpxNs, "/p:gpx/p:rte/p:rtept/@lon");
  ASSERT_EQ(lons.size(), 3U);
  EXPECT_EQ(std::stod(lons[1]), -180.0);
  EXPECT_EQ(export_test::XPathStrings(doc.get(), kGpxNs, "/p:gpx/p:rte/p:name"),
            std::vector<std::string>{"Zermelo plan over <&>"});
}

}  // namespace
}  // namespace zermelo::core
