#include <cstddef>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/utc_time.h"
#include "core/formats/seaglider_targets.h"
#include "core/formats/webb_ddmm.h"
#include "tests/core/export_test_plans.h"

namespace zermelo::core {
namespace {

struct Target {
  std::string name;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double radius_m = 0.0;
  std::string next;
};

TEST(ExportSeagliderTargetsTest, EachTargetDecodesToItsWaypointAndGoesToTheNext) {
  const Plan plan = export_test::EquatorPlan();
  SeagliderTargetsOptions options;
  options.radius_m = 1500.0;
  const Result<std::string> text = WriteSeagliderTargets(plan, options);
  ASSERT_TRUE(text.ok()) << text.status().ToString();

  const std::regex target_line(
      R"(^(\S+) lat=(-?[0-9]+\.[0-9]+) lon=(-?[0-9]+\.[0-9]+) radius=([0-9.]+) goto=(\S+)$)");
  std::vector<Target> targets;
  std::istringstream in(*text);
  std::string line;
  bool comments_done = false;
  while (std::getline(in, line)) {
    if (line.rfind('/', 0) == 0) {
      EXPECT_FALSE(comments_done) << "a comment after the targets: " << line;
      continue;
    }
    comments_done = true;
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, target_line)) << line;
    targets.push_back({m[1], *ParseWebbDdmm(m[2].str(), WebbAxis::kLatitude, "lat"),
                       *ParseWebbDdmm(m[3].str(), WebbAxis::kLongitude, "lon"), std::stod(m[4]),
                       m[5]});
  }
  ASSERT_EQ(targets.size(), plan.waypoints.size() - 1);  // the start is where the glider is
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < targets.size(); ++k) index[targets[k].name] = k;
  ASSERT_EQ(index.size(), targets.size()) << "names must be unique";
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Target& t = targets[k];
    const LonLat& p = plan.waypoints[k + 1].lon_lat;
    EXPECT_NEAR(t.lat_deg, p.lat_deg, 0.5e-4 / 60.0 + 1e-12) << t.name;
    EXPECT_NEAR(t.lon_deg, p.lon_deg, 0.5e-4 / 60.0 + 1e-12) << t.name;
    EXPECT_EQ(t.radius_m, 1500.0);
    ASSERT_EQ(index.count(t.next), 1U) << t.next;
    EXPECT_EQ(index[t.next], k + 1 < targets.size() ? k + 1 : k) << t.name << " goto " << t.next;
  }
  for (std::size_t k = 1; k < plan.waypoints.size(); ++k) {
    EXPECT_NE(text->find("ETA " + FormatRfc3339(plan.waypoints[k].time)), std::string::npos) << k;
  }
}

TEST(ExportSeagliderTargetsTest, RejectsANonPositiveRadius) {
  SeagliderTargetsOptions options;
  options.radius_m = 0.0;
  const Result<std::string> text = WriteSeagliderTargets(export_test::NewportPlan(3), options);
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(text.status().message().rfind("radius_m: ", 0), 0U) << text.status().message();
}

}  // namespace
}  // namespace zermelo::core
