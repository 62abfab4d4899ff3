#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/formats/csv.h"
#include "core/formats/geojson.h"
#include "core/formats/gpx.h"
#include "core/formats/kml.h"
#include "core/formats/seaglider_targets.h"
#include "core/formats/slocum_goto.h"
#include "core/plan/plan_check.h"
#include "tests/core/export_test_plans.h"

namespace zermelo::core {
namespace {

// Every lon/lat writer, as a function returning its status.
std::vector<std::pair<std::string, std::function<Status(const Plan&)>>> Writers() {
  return {
      {"goto_list", [](const Plan& p) { return WriteGotoLists(p, GotoListOptions()).status(); }},
      {"GeoJSON", [](const Plan& p) { return WriteGeoJson(p).status(); }},
      {"KML", [](const Plan& p) { return WriteKml(p).status(); }},
      {"GPX", [](const Plan& p) { return WriteGpx(p).status(); }},
      {"CSV", [](const Plan& p) { return WriteCsv(p).status(); }},
      {"Seaglider targets",
       [](const Plan& p) { return WriteSeagliderTargets(p, SeagliderTargetsOptions()).status(); }},
  };
}

TEST(ExportPlanCheckTest, EveryLonLatWriterRefusesAPlanThatIsNotGeographic) {
  const Plan analytic = export_test::AnalyticPlan();
  const Plan geographic = export_test::NewportPlan(4);
  for (const auto& [name, write] : Writers()) {
    EXPECT_TRUE(write(geographic).ok()) << name << ": " << write(geographic).ToString();
    const Status s = write(analytic);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << name;
    EXPECT_EQ(s.message().rfind(name + " writer: plan.geographic: ", 0), 0U) << s.message();
  }
}

TEST(ExportPlanCheckTest, NamesTheFieldOfAnInconsistentPlan) {
  Plan plan = export_test::NewportPlan(4);
  EXPECT_TRUE(CheckExportablePlan(plan, "X").ok());
  Plan short_legs = plan;
  short_legs.legs.pop_back();
  EXPECT_EQ(CheckExportablePlan(short_legs, "X").message().rfind("X writer: plan.legs: ", 0), 0U);
  Plan bad_lat = plan;
  bad_lat.waypoints[2].lon_lat.lat_deg = 91.0;
  EXPECT_EQ(CheckExportablePlan(bad_lat, "X").message().rfind("X writer: plan.waypoints[2]: ", 0),
            0U);
  Plan nan_time = plan;
  nan_time.waypoints[1].time = std::nan("");
  EXPECT_EQ(
      CheckExportablePlan(nan_time, "X").message().rfind("X writer: plan.waypoints[1].time: ", 0),
      0U);
}

}  // namespace
}  // namespace zermelo::core
