#include "api/field_paths.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::api {
namespace {

v1::PlanMissionRequest TwoGoals() {
  v1::PlanMissionRequest request;
  request.mutable_mission()->add_goals();
  request.mutable_mission()->add_goals();
  return request;
}

TEST(FieldPathsTest, ConversionNamesArePathsBelowTheMission) {
  const v1::PlanMissionRequest request = TwoGoals();
  EXPECT_EQ(RequestFieldPath("start.geo.lon_deg: must be within -180..180 (got 200)", request),
            "mission.start.geo.lon_deg");
  EXPECT_EQ(RequestFieldPath("goals[1].geo.lat_deg: must be finite (got nan)", request),
            "mission.goals[1].geo.lat_deg");
  EXPECT_EQ(RequestFieldPath("depart.utc.seconds: must be within years 0001 to 9999", request),
            "mission.depart.utc.seconds");
  EXPECT_EQ(RequestFieldPath("exports[0]: unknown format 99", request), std::nullopt)
      << "no exports in this request: index 0 does not exist, nor does a shorter path name it";
  EXPECT_EQ(RequestFieldPath("forecast_id: missing (ListForecasts lists the forecasts)", request),
            "mission.forecast_id");
}

TEST(FieldPathsTest, RequestLevelNamesStayAsTheyAre) {
  v1::OptimizeDepartureRequest departure;
  EXPECT_EQ(RequestFieldPath("window.step: must be positive (got -60)", departure), "window.step");
  EXPECT_EQ(RequestFieldPath("window: missing", departure), "window");
  v1::SampleCurrentsRequest sample;
  sample.add_points();
  sample.add_points();
  sample.add_points();
  EXPECT_EQ(RequestFieldPath("points[2].geo.lat_deg: must be inside (-90, 90)", sample),
            "points[2].geo.lat_deg");
  EXPECT_EQ(RequestFieldPath("forecast_id: missing", sample), "forecast_id");
  v1::CompareForecastsRequest compare;
  compare.add_forecast_ids("a");
  compare.add_forecast_ids("b");
  EXPECT_EQ(RequestFieldPath("forecast_ids[1]: no forecast 'b'", compare), "forecast_ids[1]");
}

TEST(FieldPathsTest, CoreNamesMapThroughTheTable) {
  const v1::PlanMissionRequest request = TwoGoals();
  EXPECT_EQ(RequestFieldPath("speed: must be positive (got 0)", request), "mission.speed_mps");
  EXPECT_EQ(RequestFieldPath("grid_spacing: 1 gives 9e+09 vertices", request),
            "mission.grid_spacing_m");
  EXPECT_EQ(RequestFieldPath("goals[1]: (50, 2) is outside the field's domain", request),
            "mission.goals[1]");
  EXPECT_EQ(RequestFieldPath("goals[3]: (5, 2) is on land", request), "mission.goals_goto")
      << "core counts the goto list's goals after the request's own two";
  EXPECT_EQ(RequestFieldPath("depart_time: 2030-01-01 is outside the forecast's span", request),
            "mission.depart");
  EXPECT_EQ(RequestFieldPath("dive: climb_to_m must be above dive_to_m", request), "mission.dive");
  v1::OptimizeDepartureRequest departure;
  EXPECT_EQ(RequestFieldPath("departure_window.step: must be positive (got 0)", departure),
            "window.step");
  EXPECT_EQ(RequestFieldPath("departure_window: 0 to 1 is outside the span", departure), "window");
}

TEST(FieldPathsTest, NoPathWithoutARequestField) {
  const v1::PlanMissionRequest request = TwoGoals();
  EXPECT_EQ(RequestFieldPath("max_vertices: must be positive (got 0)", request), std::nullopt)
      << "the server's own limit";
  EXPECT_EQ(RequestFieldPath("the mission area lies outside the grid", request), std::nullopt);
  EXPECT_EQ(RequestFieldPath("no_such_field: bad", request), std::nullopt);
  EXPECT_EQ(RequestFieldPath("Speed: bad", request), std::nullopt);
  EXPECT_EQ(RequestFieldPath("speed", request), std::nullopt) << "no ': '";
  EXPECT_EQ(RequestFieldPath("dive.not_a_field: bad", request), "mission.dive")
      << "the deepest field that exists";
}

// The names core/mission (and what it validates with: navigable water, the departure search) put
// before ": " in its errors, read from its sources: every one must be in the table.
// core/mission/sample_currents.cc answers SampleCurrents, whose request fields it names.
std::set<std::string> CoreEmittedNames(const std::vector<std::filesystem::path>& files) {
  // A status message's first literal: InvalidArgument("speed: ...", OutOfRange("goals[", a
  // helper's field argument (Positive("speed", ...), NotFinite("window_end", ...)), or a prefix
  // added to another status ({s.code(), "eta_spread." + ...}).
  const std::regex literal(
      R"re((?:InvalidArgument|OutOfRange|Positive|NotFinite)\(\s*"([a-z_][a-z0-9_]*(?:\.[a-z_][a-z0-9_]*)*)(?:[:\[]|\.?"))re");
  const std::regex prefix(R"re(s\.code\(\),\s*"([a-z_][a-z0-9_]*)\.")re");
  const std::regex analytic_time(R"re(WithinAnalyticTime\([^,]+,\s*"([a-z_.]+)")re");
  std::set<std::string> names;
  for (const auto& file : files) {
    std::ifstream in(file);
    EXPECT_TRUE(in.good()) << file;
    std::stringstream text;
    text << in.rdbuf();
    const std::string source = text.str();
    for (const std::regex* pattern : {&literal, &prefix, &analytic_time}) {
      for (std::sregex_iterator it(source.begin(), source.end(), *pattern), end; it != end; ++it) {
        names.insert((*it)[1]);
      }
    }
  }
  return names;
}

const std::filesystem::path kSampleCurrents = "core/mission/sample_currents.cc";

TEST(FieldPathsTest, TheTableCoversEveryNameCoreEmits) {
  std::set<std::string> table;
  for (const CoreFieldPath& entry : CoreFieldPaths()) table.insert(std::string(entry.core));
  const std::filesystem::path root = test_paths::SourceDir();
  std::vector<std::filesystem::path> files = {root / "core/field/navigable_water.cc",
                                              root / "core/departure/departure_search.cc"};
  for (const auto& entry : std::filesystem::directory_iterator(root / "core/mission")) {
    if (entry.path().extension() == ".cc" && entry.path() != root / kSampleCurrents) {
      files.push_back(entry.path());
    }
  }
  std::set<std::string> emitted = CoreEmittedNames(files);
  emitted.insert({"start", "goals"});  // PointName(k) in mission_world.cc
  EXPECT_GE(emitted.size(), 20U) << "the scan finds core's names";
  for (const char* known : {"speed", "grid_spacing", "departure_window.step", "eta_spread",
                            "min_depth_m", "window_end"}) {
    EXPECT_TRUE(emitted.contains(known)) << known << ": the scan missed a name core emits";
  }
  for (const std::string& name : emitted) {
    EXPECT_TRUE(table.contains(name))
        << "core emits \"" << name << ": ...\" but api/field_paths.cc has no row for it";
  }
}

TEST(FieldPathsTest, SampleCurrentsNamesItsRequestsFields) {
  const std::set<std::string> emitted =
      CoreEmittedNames({std::filesystem::path(test_paths::SourceDir()) / kSampleCurrents});
  EXPECT_TRUE(emitted.contains("points")) << "the scan finds its names";
  v1::SampleCurrentsRequest request;
  for (const std::string& name : emitted) {
    if (name == "source") continue;  // the server's: the resolved forecast
    EXPECT_EQ(RequestFieldPath(name + ": bad", request), name);
  }
}

TEST(FieldPathsTest, EveryTablePathExistsInAMissionRequest) {
  const v1::OptimizeDepartureRequest request;  // mission and window: every path of the table
  for (const CoreFieldPath& entry : CoreFieldPaths()) {
    for (const std::string_view path : {entry.proto, entry.beyond}) {
      if (path.empty()) continue;
      EXPECT_EQ(ExistingFieldPath(path, request), path) << entry.core;
    }
  }
}

}  // namespace
}  // namespace zermelo::api
