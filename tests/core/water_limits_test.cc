// Minimum depth and coast margin (core/field/navigable_water.h) through PlanMission, checked
// independently of the planner's land model: every leg sampled every 100 m in lon/lat
// (GeographicLib), each sample's nearest grid node found from the file's axes, its sea floor
// worked out in the test from the bathymetry or the water levels, its distance to land measured
// on the ellipsoid. On tests/data's forecast_ridge (a ridge 8 m deep by its bathymetry, its
// deepest water level 5 m, across the grid; an island) and on the real files: the French coast
// (floor from its 22 levels), Nordic and Arctic20 (ROMS h, sea_floor_depth_below_sea_level, read
// here with netCDF-C itself).
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <GeographicLib/Geodesic.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netcdf.h>

#include "core/common/format.h"
#include "core/field/analytic_fields.h"
#include "core/forecast/load_forecast.h"
#include "core/mission/mission.h"
#include "ocean_data.h"
#include "tests/support/leg_samples.h"
#include "tests/support/sanitizers.h"

namespace zermelo::core {
namespace {

using test_util::kOceanDir;
using test_util::kTestNcDir;
using ::testing::Contains;
using ::testing::HasSubstr;

std::shared_ptr<const ForecastData> Regular(const std::string& path) {
  Result<ForecastGrid> grid = LoadForecast(path);
  EXPECT_TRUE(grid.ok()) << grid.status().ToString();
  if (!grid.ok()) return nullptr;
  return std::get<std::shared_ptr<const ForecastData>>(*grid);
}

MissionRequest RidgeMission(const std::string& file, const Vec2& start, const Vec2& goal) {
  MissionRequest request;
  Result<ForecastGrid> grid = LoadForecast(kTestNcDir + file);
  EXPECT_TRUE(grid.ok()) << grid.status().ToString();
  if (grid.ok()) request.source = ForecastSource{file, *grid, {}};
  request.start = start;
  request.goals = {goal};
  request.speed = 0.3;
  request.grid_spacing = test_support::SanitizerSpacing(2000.0);
  request.smooth = true;
  return request;
}

// The index of the axis value nearest to x; nullopt within 1e-3 of a cell of halfway, where
// rounding cannot tell which node the planner's land model picks.
std::optional<std::size_t> NearestIndex(const std::vector<double>& axis, double x) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < axis.size(); ++i) {
    if (std::abs(axis[i] - x) < std::abs(axis[best] - x)) best = i;
  }
  const std::size_t other = x > axis[best] ? best + 1 : (best > 0 ? best - 1 : best);
  if (other < axis.size() && other != best) {
    const double gap = std::abs(axis[other] - axis[best]);
    if (std::abs(std::abs(axis[other] - x) - std::abs(axis[best] - x)) < 1e-3 * gap) {
      return std::nullopt;
    }
  }
  return best;
}

// The sea floor the test reads for node (j, i): the bathymetry where it has a value, else the
// deepest level of the run of water levels from the top; NaN on land.
double TestFloor(const ForecastData& data, std::size_t j, std::size_t i) {
  const std::size_t cell = j * data.n_lon() + i;
  std::size_t k = 0;
  while (k < data.n_depth() && data.IsWater(k, j, i)) ++k;
  if (k == 0) return std::numeric_limits<double>::quiet_NaN();
  if (!data.floor_depth_m.empty() && std::isfinite(data.floor_depth_m[cell])) {
    return data.floor_depth_m[cell];
  }
  return data.depth_m[k - 1];
}

struct NodeCheck {
  std::size_t samples = 0;
  double shallowest_m = std::numeric_limits<double>::infinity();  // over the samples' nodes
  double nearest_land_node_m = std::numeric_limits<double>::infinity();
  double nearest_land_sample_m = std::numeric_limits<double>::infinity();
};

// Every leg's samples: their nodes' floors and, `with_land`, the distances of nodes and samples
// to land.
NodeCheck CheckLegs(const MissionResult& result, const ForecastData& data, bool with_land = false) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  std::vector<Vec2> land;
  for (std::size_t j = 0; with_land && j < data.n_lat(); ++j) {
    for (std::size_t i = 0; i < data.n_lon(); ++i) {
      if (!data.IsWater(0, j, i)) land.emplace_back(data.lon_deg[i], data.lat_deg[j]);
    }
  }
  const auto to_land = [&](double lon, double lat) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& l : land) {
      double s12 = 0.0;
      wgs84.Inverse(lat, lon, l.y(), l.x(), s12);
      best = std::min(best, s12);
    }
    return best;
  };
  NodeCheck check;
  for (std::size_t k = 0; k + 1 < result.plan.waypoints.size(); ++k) {
    for (const Vec2& p : test_support::LegSamples(result, k)) {
      const std::optional<std::size_t> i = NearestIndex(data.lon_deg, p.x());
      const std::optional<std::size_t> j = NearestIndex(data.lat_deg, p.y());
      ++check.samples;
      if (!land.empty()) {
        check.nearest_land_sample_m = std::min(check.nearest_land_sample_m, to_land(p.x(), p.y()));
      }
      if (!i || !j) continue;
      check.shallowest_m = std::min(check.shallowest_m, TestFloor(data, *j, *i));
      if (!land.empty()) {
        check.nearest_land_node_m =
            std::min(check.nearest_land_node_m, to_land(data.lon_deg[*i], data.lat_deg[*j]));
      }
    }
  }
  return check;
}

TEST(WaterLimitsTest, TheSeaFloorIsReadFromTheFilesBathymetry) {
  const auto with = Regular(kTestNcDir + "forecast_ridge.nc");
  const auto without = Regular(kTestNcDir + "forecast_ridge_no_bathy.nc");
  ASSERT_TRUE(with && without);
  ASSERT_EQ(with->floor_depth_m.size(), with->n_lat() * with->n_lon());
  EXPECT_FLOAT_EQ(with->floor_depth_m[0], 60.0F);
  EXPECT_FLOAT_EQ(with->floor_depth_m[5 * with->n_lon() + 10], 8.0F);   // the ridge
  EXPECT_TRUE(std::isnan(with->floor_depth_m[5 * with->n_lon() + 4]));  // the island
  EXPECT_TRUE(without->floor_depth_m.empty());
}

TEST(WaterLimitsTest, ARidgeShallowerThanTheMinimumCutsOffTheGoalSayingWhy) {
  const Vec2 start(0.2, 45.2);
  const Vec2 goal(1.8, 45.8);
  struct Case {
    const char* file;
    double min_depth_m;
    bool reached;  // the ridge: 8 m by the bathymetry, 5 m by the levels alone
  };
  for (const Case& c :
       {Case{"forecast_ridge.nc", 10.0, false}, Case{"forecast_ridge.nc", 6.0, true},
        Case{"forecast_ridge_no_bathy.nc", 6.0, false},
        Case{"forecast_ridge_no_bathy.nc", 4.0, true}}) {
    SCOPED_TRACE(std::string(c.file) + " min_depth " + std::to_string(c.min_depth_m));
    MissionRequest request = RidgeMission(c.file, start, goal);
    request.water.min_depth_m = c.min_depth_m;
    const Result<MissionResult> result = PlanMission(request);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    if (c.reached) {
      EXPECT_EQ(result->outcome, MissionOutcome::kReached) << result->reason;
      const auto data = Regular(kTestNcDir + c.file);
      EXPECT_GE(CheckLegs(*result, *data).shallowest_m, c.min_depth_m);
    } else {
      EXPECT_EQ(result->outcome, MissionOutcome::kUnreachable);
      EXPECT_THAT(result->reason,
                  HasSubstr("through water at least " + FormatNumber(c.min_depth_m) + " m deep"));
      EXPECT_THAT(result->reason, HasSubstr("without them a route exists"));
    }
  }
}

TEST(WaterLimitsTest, AStartInShallowOrCoastalWaterIsRefusedSayingWhy) {
  MissionRequest request = RidgeMission("forecast_ridge.nc", {1.0, 45.5}, {1.8, 45.8});
  request.water.min_depth_m = 10.0;
  Result<MissionResult> result = PlanMission(request);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(result.status().message(), HasSubstr("start: (1, 45.5)"));
  EXPECT_THAT(result.status().message(),
              HasSubstr("8 m deep (the forecast's bathymetry), shallower than min_depth_m 10 m"));

  request = RidgeMission("forecast_ridge_no_bathy.nc", {0.2, 45.2}, {1.0, 45.5});
  request.water.min_depth_m = 10.0;
  result = PlanMission(request);
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.status().message(), HasSubstr("goals[0]: (1, 45.5)"));
  EXPECT_THAT(result.status().message(),
              HasSubstr("5 m deep (the forecast's deepest water level)"));

  request = RidgeMission("forecast_ridge.nc", {0.3, 45.5}, {1.8, 45.8});
  request.water.coast_margin_m = 10000.0;  // 0.1 degree of longitude is 7.9 km there
  result = PlanMission(request);
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.status().message(), HasSubstr("start: (0.3, 45.5)"));
  EXPECT_THAT(result.status().message(), HasSubstr("from land, within coast_margin_m 10000 m"));
}

TEST(WaterLimitsTest, TheCoastMarginKeepsEveryLegAwayFromTheIsland) {
  // Due east past the island's south-west corner: without a margin the route grazes it.
  MissionRequest request = RidgeMission("forecast_ridge.nc", {0.1, 45.45}, {0.9, 45.5});
  const auto data = Regular(kTestNcDir + "forecast_ridge.nc");
  const Result<MissionResult> free = PlanMission(request);
  ASSERT_TRUE(free.ok() && free->outcome == MissionOutcome::kReached);
  const NodeCheck near = CheckLegs(*free, *data, true);
  constexpr double kMarginM = 12000.0;
  ASSERT_LT(near.nearest_land_node_m, kMarginM) << "the margin would not bite";

  request.water.coast_margin_m = kMarginM;
  const Result<MissionResult> kept = PlanMission(request);
  ASSERT_TRUE(kept.ok()) << kept.status().ToString();
  ASSERT_EQ(kept->outcome, MissionOutcome::kReached) << kept->reason;
  const NodeCheck far = CheckLegs(*kept, *data, true);
  EXPECT_GE(far.nearest_land_node_m, kMarginM);
  // The promise for the points themselves: the margin less half a cell's diagonal.
  const double half_diagonal =
      0.5 * std::hypot(0.1 * 111320.0 * std::cos(45.5 * std::numbers::pi / 180.0), 0.1 * 111132.0);
  EXPECT_GE(far.nearest_land_sample_m, kMarginM - half_diagonal - 50.0);
  EXPECT_GT(kept->plan.travel_time, free->plan.travel_time);
  std::cout << far.samples << " samples; nearest land " << near.nearest_land_sample_m << " m -> "
            << far.nearest_land_sample_m << " m; travel " << free->plan.travel_time / 3600.0
            << " h -> " << kept->plan.travel_time / 3600.0 << " h\n";
}

// A dive band deeper than the ridge: the plan says where and how the glider turns. With the
// bathymetry the ridge is 8 m (turn 5 m above it); from the levels alone, its 5 m level.
TEST(WaterLimitsTest, ADiveBandMeetingTheSeaFloorIsAWarning) {
  for (const char* file : {"forecast_ridge.nc", "forecast_ridge_no_bathy.nc"}) {
    SCOPED_TRACE(file);
    MissionRequest request = RidgeMission(file, {0.2, 45.2}, {1.8, 45.8});
    request.dive = DiveProfile{.climb_to_m = 0.0, .dive_to_m = 40.0};
    const Result<MissionResult> result = PlanMission(request);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    ASSERT_EQ(result->outcome, MissionOutcome::kReached) << result->reason;
    const bool bathymetry = std::string(file) == "forecast_ridge.nc";
    // The ridge's 11 nodes of the grid's 225 water nodes (the mission's area holds them all).
    EXPECT_THAT(
        result->plan.warnings,
        Contains(HasSubstr("the dive to 40 m meets the sea floor in 11 of 225 water cells")));
    EXPECT_THAT(
        result->plan.warnings,
        Contains(HasSubstr(bathymetry ? "the shallowest 8 m, by the forecast's bathymetry): "
                                        "there the glider turns 5 m above the floor"
                                      : "the shallowest 5 m, its deepest water level")));
  }
}

TEST(WaterLimitsTest, BadLimitsAreRefusedNamingTheField) {
  for (const double bad : {-1.0, std::nan(""), 13000.0}) {
    WaterLimits limits;
    limits.min_depth_m = bad;
    EXPECT_THAT(limits.Validate().message(), HasSubstr("min_depth_m"));
    limits = {};
    limits.coast_margin_m = bad == 13000.0 ? 6e5 : bad;
    EXPECT_THAT(limits.Validate().message(), HasSubstr("coast_margin_m"));
  }
  MissionRequest jet;
  jet.source = AnalyticSource{"jet", std::make_shared<MeanderingJet>(), nullptr};
  jet.start = {0.0, 0.0};
  jet.goals = {{5.0, 1.0}};
  jet.water.min_depth_m = 10.0;
  EXPECT_THAT(PlanMission(jet).status().message(), HasSubstr("min_depth_m: jet is an analytic"));
}

// Real files from here on.

TEST(WaterLimitsTest, FrenchCoastRoutesKeepTheMinimumDepthOfTheLevels) {
  const std::string path = kOceanDir + "dataset_french_coast.nc";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const auto data = Regular(path);
  ASSERT_TRUE(data);
  ASSERT_TRUE(data->floor_depth_m.empty());  // CMEMS ships no bathymetry here
  Result<ForecastGrid> grid = LoadForecast(path);
  ASSERT_TRUE(grid.ok());
  constexpr double kMinDepthM = 40.0;
  // Seeded pairs of deep nodes 30 to 80 km apart; kept are the pairs whose unrestricted route
  // passes shallower water (so the limit bites) and that stay reachable with it.
  std::mt19937 rng(20261222);
  std::vector<std::pair<std::size_t, std::size_t>> deep;
  for (std::size_t j = 0; j < data->n_lat(); ++j) {
    for (std::size_t i = 0; i < data->n_lon(); ++i) {
      if (TestFloor(*data, j, i) >= kMinDepthM) deep.emplace_back(j, i);
    }
  }
  ASSERT_GT(deep.size(), 50U);

  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  const auto distance_m = [&](std::pair<std::size_t, std::size_t> a,
                              std::pair<std::size_t, std::size_t> b) {
    double s12 = 0.0;
    wgs84.Inverse(data->lat_deg[a.first], data->lon_deg[a.second], data->lat_deg[b.first],
                  data->lon_deg[b.second], s12);
    return s12;
  };
  int bitten = 0;
  for (int attempt = 0; attempt < 30 && bitten < 2; ++attempt) {
    const auto from = deep[rng() % deep.size()];
    std::vector<std::pair<std::size_t, std::size_t>> goals;
    for (const auto& to : deep) {
      const double d = distance_m(from, to);
      if (d >= 30e3 && d <= 80e3) goals.push_back(to);
    }
    if (goals.empty()) continue;
    const auto to = goals[rng() % goals.size()];
    const auto [j0, i0] = from;
    const auto [j1, i1] = to;
    const double s12 = distance_m(from, to);
    MissionRequest request;
    request.source = ForecastSource{"dataset_french_coast.nc", *grid, {}};
    request.start = {data->lon_deg[i0], data->lat_deg[j0]};
    request.goals = {{data->lon_deg[i1], data->lat_deg[j1]}};
    request.speed = 0.5;
    request.grid_spacing = test_support::SanitizerSpacing(3000.0);
    request.beyond_forecast = BeyondForecast::kHoldLast;
    const Result<MissionResult> free = PlanMission(request);
    if (!free.ok() || free->outcome != MissionOutcome::kReached) continue;
    const double free_shallowest = CheckLegs(*free, *data).shallowest_m;

    if (!(free_shallowest < kMinDepthM)) continue;
    request.water.min_depth_m = kMinDepthM;
    const Result<MissionResult> kept = PlanMission(request);
    ASSERT_TRUE(kept.ok()) << kept.status().ToString();
    if (kept->outcome != MissionOutcome::kReached) continue;
    const NodeCheck check = CheckLegs(*kept, *data);
    EXPECT_GE(check.shallowest_m, kMinDepthM) << "pair " << attempt;
    ++bitten;
    std::cout << "pair " << attempt << ": " << s12 / 1e3 << " km, shallowest " << free_shallowest
              << " m -> " << check.shallowest_m << " m over " << check.samples << " samples\n";
  }
  EXPECT_EQ(bitten, 2) << "too few seeded pairs where the minimum depth changes the route";
}

TEST(WaterLimitsTest, AMinimumBelowTheDeepestLevelOfAFileWithoutBathymetryIsRefused) {
  const std::string path = kOceanDir + "dataset_french_coast.nc";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  Result<ForecastGrid> grid = LoadForecast(path);
  ASSERT_TRUE(grid.ok());
  const auto& data = *std::get<std::shared_ptr<const ForecastData>>(*grid);
  std::size_t j = 0;
  std::size_t i = 0;
  while (!(TestFloor(data, j, i) > 90.0)) {
    if (++i == data.n_lon()) i = 0, ++j;
    ASSERT_LT(j, data.n_lat());
  }
  MissionRequest request;
  request.source = ForecastSource{"dataset_french_coast.nc", *grid, {}};
  request.start = {data.lon_deg[i], data.lat_deg[j]};
  request.goals = {{data.lon_deg[i] + 0.2, data.lat_deg[j]}};
  request.water.min_depth_m = 100.0;
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.status().message(),
              HasSubstr("min_depth_m: 100 m is below the deepest level of"));
  EXPECT_THAT(result.status().message(), HasSubstr("carries no bathymetry"));
}

// The file's bathymetry as netCDF-C reads it, unpacked here: NaN for the fill value.
std::vector<double> ReadWithNetcdf(const std::string& path, const char* name) {
  int ncid = 0;
  int varid = 0;
  EXPECT_EQ(nc_open(path.c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  EXPECT_EQ(nc_inq_varid(ncid, name, &varid), NC_NOERR);
  std::array<int, 2> dims{};
  EXPECT_EQ(nc_inq_vardimid(ncid, varid, dims.data()), NC_NOERR);
  std::size_t ny = 0;
  std::size_t nx = 0;
  nc_inq_dimlen(ncid, dims[0], &ny);
  nc_inq_dimlen(ncid, dims[1], &nx);
  std::vector<double> values(ny * nx);
  EXPECT_EQ(nc_get_var_double(ncid, varid, values.data()), NC_NOERR);  // raw: no unpacking
  double scale = 1.0;
  double offset = 0.0;
  double fill = std::numeric_limits<double>::quiet_NaN();
  nc_get_att_double(ncid, varid, "scale_factor", &scale);
  nc_get_att_double(ncid, varid, "add_offset", &offset);
  nc_get_att_double(ncid, varid, "_FillValue", &fill);
  for (double& v : values) {
    v = v == fill ? std::numeric_limits<double>::quiet_NaN() : v * scale + offset;
  }
  nc_close(ncid);
  return values;
}

TEST(WaterLimitsTest, RomsAndArcticBathymetryMatchesNetcdfs) {
  for (const char* file : {"Nordic_subset.nc", "Arctic20_1to5Feb_2016.nc"}) {
    SCOPED_TRACE(file);
    const std::string path = kOceanDir + file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
    Result<ForecastGrid> grid = LoadForecast(path);
    ASSERT_TRUE(grid.ok()) << grid.status().ToString();
    const auto& data = *std::get<std::shared_ptr<const CurvilinearForecastData>>(*grid);
    const std::vector<double> h = ReadWithNetcdf(path, "h");
    ASSERT_EQ(data.floor_depth_m.size(), h.size());
    std::size_t compared = 0;
    for (std::size_t c = 0; c < h.size(); ++c) {
      if (std::isnan(h[c])) {
        EXPECT_TRUE(std::isnan(data.floor_depth_m[c])) << c;
        continue;
      }
      EXPECT_NEAR(data.floor_depth_m[c], h[c], 1e-3 * std::max(1.0, h[c])) << c;
      ++compared;
    }
    EXPECT_GT(compared, h.size() / 4);
  }
}

}  // namespace
}  // namespace zermelo::core
