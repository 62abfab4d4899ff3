#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/utc_time.h"
#include "core/formats/csv.h"
#include "core/formats/webb_ddmm.h"
#include "tests/core/export_test_plans.h"

namespace zermelo::core {
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

TEST(ExportCsvTest, HasTheHeaderAndOneRowPerWaypointWithItsLeg) {
  const Plan plan = export_test::EquatorPlan();
  const Result<std::string> text = WriteCsv(plan);
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  std::istringstream in(*text);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = SplitCells(line);
  const std::vector<std::string> expected_header = {
      "index",      "lon_deg",          "lat_deg",          "lon_ddmm",       "lat_ddmm",
      "time",       "is_goal",          "leg_duration_s",   "leg_distance_m", "heading_deg",
      "course_deg", "current_east_mps", "current_north_mps"};
  ASSERT_EQ(header, expected_header);

  std::size_t k = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(k, plan.waypoints.size());
    const std::vector<std::string> cells = SplitCells(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    const PlanWaypoint& w = plan.waypoints[k];
    EXPECT_EQ(cells[0], std::to_string(k));
    EXPECT_NEAR(std::stod(cells[1]), w.lon_lat.lon_deg, 0.5e-7 + 1e-12);
    EXPECT_NEAR(std::stod(cells[2]), w.lon_lat.lat_deg, 0.5e-7 + 1e-12);
    // The DDMM columns decode to the same point, to the encoding's 0.5e-4 minute.
    EXPECT_NEAR(*ParseWebbDdmm(cells[3], WebbAxis::kLongitude, "lon_ddmm"), w.lon_lat.lon_deg,
                0.5e-4 / 60.0 + 1e-12);
    EXPECT_NEAR(*ParseWebbDdmm(cells[4], WebbAxis::kLatitude, "lat_ddmm"), w.lon_lat.lat_deg,
                0.5e-4 / 60.0 + 1e-12);
    EXPECT_EQ(cells[3].front() == '-', w.lon_lat.lon_deg < 0.0) << cells[3];
    EXPECT_NEAR(*ParseRfc3339(cells[5]), w.time, 5e-4);
    EXPECT_EQ(cells[6], w.is_goal ? "1" : "0");
    if (k == 0) {
      for (std::size_t c = 7; c < cells.size(); ++c) EXPECT_EQ(cells[c], "") << c;
    } else {
      const PlanLeg& leg = plan.legs[k - 1];
      EXPECT_NEAR(std::stod(cells[7]), leg.duration, 5e-4);
      EXPECT_NEAR(std::stod(cells[8]), leg.distance, 0.05);
      EXPECT_NEAR(std::stod(cells[9]), leg.heading_deg, 5e-4);
      EXPECT_NEAR(std::stod(cells[10]), leg.course_deg, 5e-4);
      EXPECT_NEAR(std::stod(cells[11]), leg.mean_current.x(), 5e-5);
      EXPECT_NEAR(std::stod(cells[12]), leg.mean_current.y(), 5e-5);
      // The leg's own duration is the difference of the arrival times.
      EXPECT_NEAR(std::stod(cells[7]), w.time - plan.waypoints[k - 1].time, 1e-3);
    }
    ++k;
  }
  EXPECT_EQ(k, plan.waypoints.size());
}

}  // namespace
}  // namespace zermelo::core
