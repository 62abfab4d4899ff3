// A separate bathymetry file (core/forecast/bathymetry.h, bathymetry_floor.h) through the reader
// and PlanMission: tests/data's bathy_ridge (GEBCO-style int16 elevation over forecast_ridge's
// area, with a bar 5 m deep between two forecast columns that the forecast does not show), files
// written here with netCDF-C (hostile ones, one that does not cover the mission), and a
// GEBCO-style file made from Nordic_subset.nc's own h, which must plan as the built-in h does.
#include "core/forecast/bathymetry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netcdf.h>

#include "core/field/analytic_fields.h"
#include "core/forecast/bathymetry_floor.h"
#include "core/forecast/load_forecast.h"
#include "core/mission/mission.h"
#include "ocean_data.h"
#include "tests/support/leg_samples.h"
#include "tests/support/sanitizers.h"

namespace zermelo::core {
namespace {

using test_util::kOceanDir;
using test_util::kTestNcDir;
using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

// A GEBCO-style file for netCDF-C to write; each field a way to break it.
struct Gebco {
  std::vector<double> lat;
  std::vector<double> lon;
  std::vector<double> values;  // [lat][lon]; empty: never written (a header only)
  std::string variable = "elevation";
  std::string standard_name;  // empty: none
  nc_type type = NC_SHORT;
  bool lon_first = false;  // elevation(lon, lat)
  std::optional<double> fill;
  std::optional<double> scale;
  bool netcdf4 = false;
};

bool Ok(int rc) {
  EXPECT_EQ(rc, NC_NOERR) << nc_strerror(rc);
  return rc == NC_NOERR;
}

void Write(const std::string& path, const Gebco& g) {
  int ncid = 0;
  if (!Ok(nc_create(path.c_str(), NC_CLOBBER | (g.netcdf4 ? NC_NETCDF4 : 0), &ncid))) return;
  int lat_dim = 0;
  int lon_dim = 0;
  Ok(nc_def_dim(ncid, "lat", g.lat.size(), &lat_dim));
  Ok(nc_def_dim(ncid, "lon", g.lon.size(), &lon_dim));
  int lat_id = 0;
  int lon_id = 0;
  int var_id = 0;
  Ok(nc_def_var(ncid, "lat", NC_DOUBLE, 1, &lat_dim, &lat_id));
  Ok(nc_def_var(ncid, "lon", NC_DOUBLE, 1, &lon_dim, &lon_id));
  const std::array<int, 2> dims{g.lon_first ? lon_dim : lat_dim, g.lon_first ? lat_dim : lon_dim};
  Ok(nc_def_var(ncid, g.variable.c_str(), g.type, 2, dims.data(), &var_id));
  if (!g.standard_name.empty()) {
    Ok(nc_put_att_text(ncid, var_id, "standard_name", g.standard_name.size(),
                       g.standard_name.c_str()));
  }
  Ok(nc_put_att_text(ncid, var_id, "units", 1, "m"));
  if (g.fill) Ok(nc_put_att_double(ncid, var_id, "_FillValue", g.type, 1, &*g.fill));
  if (g.scale) Ok(nc_put_att_double(ncid, var_id, "scale_factor", NC_FLOAT, 1, &*g.scale));
  Ok(nc_enddef(ncid));
  Ok(nc_put_var_double(ncid, lat_id, g.lat.data()));
  Ok(nc_put_var_double(ncid, lon_id, g.lon.data()));
  if (!g.values.empty()) Ok(nc_put_var_double(ncid, var_id, g.values.data()));
  Ok(nc_close(ncid));
}

std::vector<double> Axis(double first, double step, std::size_t n) {
  std::vector<double> axis(n);
  for (std::size_t k = 0; k < n; ++k) axis[k] = first + step * static_cast<double>(k);
  return axis;
}

class BathymetryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("zermelo_bathymetry_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `g` as `name` in the test's folder and reads it back.
  Result<Bathymetry> WriteAndLoad(const std::string& name, const Gebco& g) {
    const std::string path = (dir_ / name).string();
    Write(path, g);
    return LoadBathymetry(path, name);
  }

  fs::path dir_;
};

std::shared_ptr<const Bathymetry> RidgeBathymetry() {
  Result<Bathymetry> b = LoadBathymetry(kTestNcDir + "bathy_ridge.nc", "bathy_ridge.nc");
  EXPECT_TRUE(b.ok()) << b.status().ToString();
  if (!b.ok()) return nullptr;
  return std::make_shared<const Bathymetry>(std::move(b).value());
}

MissionRequest RidgeMission(const Vec2& start, const Vec2& goal, double min_depth_m) {
  MissionRequest request;
  Result<ForecastGrid> grid = LoadForecast(kTestNcDir + "forecast_ridge.nc");
  EXPECT_TRUE(grid.ok()) << grid.status().ToString();
  if (grid.ok()) request.source = ForecastSource{"forecast_ridge.nc", *grid, {}};
  request.start = start;
  request.goals = {goal};
  request.speed = 0.3;
  request.grid_spacing = test_support::SanitizerSpacing(2000.0);
  request.water.min_depth_m = min_depth_m;
  return request;
}

// The lowest latitude at which the route passes within `half_width` degrees of longitude `lon`;
// +inf when it never comes that near.
double LowestCrossing(const MissionResult& result, double lon, double half_width) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < result.plan.waypoints.size(); ++k) {
    for (const Vec2& p : test_support::LegSamples(result, k)) {
      if (std::abs(p.x() - lon) <= half_width) lowest = std::min(lowest, p.y());
    }
  }
  return lowest;
}

TEST_F(BathymetryTest, ReadsTheGebcoStyleRidgeFile) {
  const auto b = RidgeBathymetry();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->n_lat(), 23U);
  EXPECT_EQ(b->n_lon(), 43U);
  EXPECT_EQ(b->variable, "elevation");
  EXPECT_TRUE(b->positive_up);
  const auto at = [&](std::size_t j, std::size_t i) { return b->depth_m[j * b->n_lon() + i]; };
  EXPECT_FLOAT_EQ(at(1, 1), 60.0F);    // (0.0, 45.0): elevation -60
  EXPECT_FLOAT_EQ(at(2, 32), 5.0F);    // the bar at lon 1.55
  EXPECT_FLOAT_EQ(at(13, 37), -3.0F);  // the islet at (1.8, 45.6): land, 3 m up
  EXPECT_TRUE(std::isnan(at(0, 0)));   // the fill value
  EXPECT_EQ(b->Extent(), "lon -0.05..2.05, lat 44.95..46.05");
}

TEST_F(BathymetryTest, PackedAndPositiveDownFilesAreRead) {
  Gebco packed;
  packed.lat = Axis(45.0, 0.5, 3);
  packed.lon = Axis(0.0, 0.5, 2);
  packed.values = {-1200, -1000, -800, -600, 20, -32768};  // raw; x 0.5 below
  packed.scale = 0.5;
  packed.fill = -32768;
  Result<Bathymetry> b = WriteAndLoad("packed.nc", packed);
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  EXPECT_FLOAT_EQ(b->depth_m[0], 600.0F);
  EXPECT_FLOAT_EQ(b->depth_m[4], -10.0F);
  EXPECT_TRUE(std::isnan(b->depth_m[5]));

  Gebco down;
  down.lat = Axis(45.0, 0.5, 2);
  down.lon = Axis(0.0, 0.5, 2);
  down.values = {30, 40, 50, 60};
  down.variable = "depth";
  down.standard_name = "sea_floor_depth_below_sea_level";
  down.type = NC_FLOAT;
  b = WriteAndLoad("down.nc", down);
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  EXPECT_FALSE(b->positive_up);
  EXPECT_FLOAT_EQ(b->depth_m[3], 60.0F);
}

TEST_F(BathymetryTest, HostileFilesGiveClearErrors) {
  Gebco good;
  good.lat = Axis(45.0, 0.5, 3);
  good.lon = Axis(0.0, 0.5, 2);
  good.values = {-10, -20, -30, -40, -50, -60};
  good.type = NC_FLOAT;
  struct Case {
    const char* name;
    Gebco file;
    StatusCode code;
    std::vector<std::string> says;
  };
  std::vector<Case> cases;
  Gebco g = good;
  g.lat = {46.0, 45.5, 45.0};
  cases.push_back({"descending.nc",
                   g,
                   StatusCode::kInvalidArgument,
                   {"descending.nc", "'lat'", "strictly increasing (south to north)"}});
  g = good;
  g.values[3] = std::numeric_limits<double>::quiet_NaN();
  cases.push_back({"nan.nc",
                   g,
                   StatusCode::kInvalidArgument,
                   {"nan.nc", "'elevation'", "nan at lat 45.5, lon 0.5", "not a depth"}});
  g = good;
  g.values[2] = -20000.0;
  cases.push_back({"huge.nc",
                   g,
                   StatusCode::kInvalidArgument,
                   {"huge.nc", "'elevation'", "-20000 m at lat 45.5, lon 0", "beyond +-12000"}});
  g = good;
  g.lon_first = true;
  g.values.assign(6, -10.0);
  cases.push_back({"swapped.nc",
                   g,
                   StatusCode::kInvalidArgument,
                   {"swapped.nc", "'elevation'", "2-D array on (lat, lon)"}});
  g = good;
  g.lon = {0.0, std::numeric_limits<double>::quiet_NaN()};
  cases.push_back(
      {"nan_lon.nc", g, StatusCode::kInvalidArgument, {"'lon'", "not finite at index 1"}});
  g = good;
  g.lat = Axis(89.0, 1.0, 3);
  cases.push_back({"pole.nc", g, StatusCode::kInvalidArgument, {"'lat'", "outside -90..90"}});
  g = good;
  g.variable = "topo";
  cases.push_back({"no_variable.nc",
                   g,
                   StatusCode::kInvalidArgument,
                   {"no_variable.nc", "no bathymetry variable", "'elevation'"}});
  g = good;
  g.lat = Axis(0.0, 0.001, 10000);
  g.lon = Axis(0.0, 0.001, 10000);
  g.values.clear();
  g.netcdf4 = true;
  cases.push_back({"too_big.nc",
                   g,
                   StatusCode::kResourceExhausted,
                   {"too_big.nc", "10000 x 10000 values", "above the limit"}});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Result<Bathymetry> b = WriteAndLoad(c.name, c.file);
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.status().code(), c.code) << b.status().ToString();
    for (const std::string& s : c.says) EXPECT_THAT(b.status().message(), HasSubstr(s));
  }
  const Result<Bathymetry> garbage = LoadBathymetryFromMemory("garbage.nc", "CDF\x01 not really");
  ASSERT_FALSE(garbage.ok());
  EXPECT_THAT(garbage.status().message(), HasSubstr("garbage.nc"));
  const Result<Bathymetry> missing = LoadBathymetry((dir_ / "none.nc").string(), "none.nc");
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
}

// The bar at lon 1.55 (5 m) lies between the forecast's columns 1.5 and 1.6, which the
// forecast's own bathymetry shows 60 m deep: with the file the route goes round its north end
// (lat 45.7), without it the route crosses it.
TEST_F(BathymetryTest, AShoalBetweenForecastNodesIsAvoidedWithTheFileOnly) {
  const Vec2 start(0.2, 45.2);
  const Vec2 goal(1.8, 45.3);
  MissionRequest without = RidgeMission(start, goal, 6.0);
  const Result<MissionResult> plain = PlanMission(without);
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
  ASSERT_EQ(plain->outcome, MissionOutcome::kReached) << plain->reason;
  EXPECT_LT(LowestCrossing(*plain, 1.55, 0.01), 45.7);  // over the bar

  MissionRequest with = RidgeMission(start, goal, 6.0);
  with.bathymetry = RidgeBathymetry();
  const Result<MissionResult> avoided = PlanMission(with);
  ASSERT_TRUE(avoided.ok()) << avoided.status().ToString();
  ASSERT_EQ(avoided->outcome, MissionOutcome::kReached) << avoided->reason;
  // Every point within the bar's own bathymetry cell (lon 1.525..1.575) is north of the bar's
  // last shallow sample (45.7), and, by the nearest-node land model, north of its node's cell.
  EXPECT_GT(LowestCrossing(*avoided, 1.55, 0.025), 45.7);
  EXPECT_THAT(avoided->plan.warnings, Contains(AllOf(HasSubstr("the bathymetry 'bathy_ridge.nc'"),
                                                     HasSubstr("not the forecast's own"))));
}

// The forecast's ridge (8 m by its own bathymetry) is 60 m deep in the file: the file wins.
TEST_F(BathymetryTest, TheFileTakesPrecedenceOverTheForecastsBathymetry) {
  const Vec2 start(0.2, 45.2);
  const Vec2 goal(1.8, 45.8);
  MissionRequest own = RidgeMission(start, goal, 10.0);
  const Result<MissionResult> cut = PlanMission(own);
  ASSERT_TRUE(cut.ok()) << cut.status().ToString();
  EXPECT_EQ(cut->outcome, MissionOutcome::kUnreachable);

  MissionRequest with = RidgeMission(start, goal, 10.0);
  with.bathymetry = RidgeBathymetry();
  const Result<MissionResult> open = PlanMission(with);
  ASSERT_TRUE(open.ok()) << open.status().ToString();
  EXPECT_EQ(open->outcome, MissionOutcome::kReached) << open->reason;
  EXPECT_GT(LowestCrossing(*open, 1.55, 0.025), 45.7);  // still round the bar
}

TEST_F(BathymetryTest, LandInTheFileWhereTheForecastHasWaterRefusesTheStart) {
  MissionRequest request = RidgeMission({1.8, 45.6}, {0.2, 45.2}, 1.0);
  request.bathymetry = RidgeBathymetry();
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(result.status().message(),
              AllOf(HasSubstr("start: (1.8, 45.6) is refused by the mission's water limits"),
                    HasSubstr("-3 m deep (the bathymetry 'bathy_ridge.nc')")));
  request.bathymetry = nullptr;  // the forecast alone: 60 m of water there
  const Result<MissionResult> plain = PlanMission(request);
  ASSERT_TRUE(plain.ok()) << plain.status().ToString();
}

TEST_F(BathymetryTest, ADiveBandTurnsAtTheFilesFloorSayingSo) {
  MissionRequest request = RidgeMission({0.2, 45.2}, {1.8, 45.8}, 0.0);
  request.bathymetry = RidgeBathymetry();
  request.dive = DiveProfile{.climb_to_m = 0.0, .dive_to_m = 40.0};
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  // Only the bar (5 m) and the islet are shallower than 40 m in the file; the forecast's ridge
  // (8 m) is not, so the warning counts the bar's nodes and names the file.
  EXPECT_THAT(
      result->plan.warnings,
      Contains(AllOf(HasSubstr("the dive to 40 m meets the sea floor"),
                     HasSubstr("the shallowest -3 m, by the bathymetry 'bathy_ridge.nc'"))));
}

TEST_F(BathymetryTest, AFileThatDoesNotCoverTheMissionOrAnAnalyticFieldIsRefused) {
  Gebco half;
  half.lat = Axis(44.9, 0.05, 25);
  half.lon = Axis(-0.1, 0.05, 23);  // to lon 1.0: the mission goes on to 1.8
  half.values.assign(half.lat.size() * half.lon.size(), -60.0);
  Result<Bathymetry> b = WriteAndLoad("west.nc", half);
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  MissionRequest request = RidgeMission({0.2, 45.2}, {1.8, 45.3}, 6.0);
  request.bathymetry = std::make_shared<const Bathymetry>(std::move(b).value());
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(result.status().message(),
              AllOf(HasSubstr("bathymetry: the bathymetry 'west.nc' does not cover the mission's "
                              "area"),
                    HasSubstr("lies outside it")));

  MissionRequest jet;
  jet.source = AnalyticSource{"jet", std::make_shared<MeanderingJet>(), nullptr};
  jet.start = {0.5, 0.0};
  jet.goals = {{9.5, 0.0}};
  jet.bathymetry = request.bathymetry;
  const Result<MissionResult> analytic = PlanMission(jet);
  ASSERT_FALSE(analytic.ok());
  EXPECT_THAT(analytic.status().message(), HasSubstr("bathymetry: jet is an analytic field"));
}

// Nordic_subset.nc's own h written as a GEBCO-style file (int16 elevation on a 0.02 x 0.008
// degree grid, about 0.9 km, each sample the h of its nearest rho node, land nodes' samples 5 m
// up) must give the built-in h back (never deeper; at most 10 % of the nodes a neighbour's
// shallower h, from samples on their cell's edge), and the same refusals, reachability and
// travel time as the README's run at 200, 230 and 300 m.
TEST_F(BathymetryTest, NordicFromItsOwnHPlansAsTheBuiltInBathymetry) {
  const std::string path = kOceanDir + "Nordic_subset.nc";
  if (!fs::exists(path)) GTEST_SKIP() << "no " << path;
  Result<ForecastGrid> grid = LoadForecast(path);
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  const auto data = std::get<std::shared_ptr<const CurvilinearForecastData>>(*grid);
  ASSERT_EQ(data->floor_depth_m.size(), data->n_x * data->n_y);

  Gebco g;
  g.lon = Axis(11.2, 0.02, 171);   // to 14.6
  g.lat = Axis(66.7, 0.008, 163);  // to 67.996
  constexpr double kMPerDegLat = 111.2e3;
  const double m_per_deg_lon = kMPerDegLat * std::cos(67.3 * M_PI / 180.0);
  std::vector<std::size_t> near;  // rho nodes in the region (and 0.1 degree beyond)
  for (std::size_t c = 0; c < data->lon_deg.size(); ++c) {
    if (data->lon_deg[c] > 11.1 && data->lon_deg[c] < 14.7 && data->lat_deg[c] > 66.6 &&
        data->lat_deg[c] < 68.1) {
      near.push_back(c);
    }
  }
  ASSERT_GT(near.size(), 100U);
  for (const double lat : g.lat) {
    for (const double lon : g.lon) {
      std::size_t best = near.front();
      double best_d = std::numeric_limits<double>::infinity();
      for (const std::size_t c : near) {
        const double dx = (data->lon_deg[c] - lon) * m_per_deg_lon;
        const double dy = (data->lat_deg[c] - lat) * kMPerDegLat;
        if (dx * dx + dy * dy < best_d) {
          best_d = dx * dx + dy * dy;
          best = c;
        }
      }
      const float h = data->floor_depth_m[best];
      g.values.push_back(data->water_mask[best] == 0 || std::isnan(h) ? 5.0 : -std::round(h));
    }
  }
  Result<Bathymetry> loaded = WriteAndLoad("nordic_gebco.nc", g);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  const auto bathymetry = std::make_shared<const Bathymetry>(std::move(loaded).value());

  // Per water node well inside the region: the file's floor is no deeper than h (rounded) and
  // no shallower than the shallowest of h over the node and its 8 neighbours (land counts 5 m up).
  const ResampledFloor floor = ResampleFloor(*bathymetry, *data);
  std::size_t checked = 0;
  std::size_t equal = 0;
  for (std::size_t y = 1; y + 1 < data->n_y; ++y) {
    for (std::size_t x = 1; x + 1 < data->n_x; ++x) {
      const std::size_t c = data->CellIndex(y, x);
      if (data->water_mask[c] == 0 || !(data->lon_deg[c] > 11.7 && data->lon_deg[c] < 14.0 &&
                                        data->lat_deg[c] > 66.9 && data->lat_deg[c] < 67.8)) {
        continue;
      }
      double shallowest = std::numeric_limits<double>::infinity();
      for (std::size_t yy = y - 1; yy <= y + 1; ++yy) {
        for (std::size_t xx = x - 1; xx <= x + 1; ++xx) {
          const std::size_t n = data->CellIndex(yy, xx);
          const double h = data->water_mask[n] == 0 ? -5.0 : data->floor_depth_m[n];
          shallowest = std::min(shallowest, h);
        }
      }
      ASSERT_EQ(floor.from_file[c], 1) << c;
      const double own = data->floor_depth_m[c];
      EXPECT_LE(floor.depth_m[c], own + 0.5) << "node " << x << ", " << y;
      EXPECT_GE(floor.depth_m[c], shallowest - 0.5) << "node " << x << ", " << y;
      ++checked;
      if (std::abs(floor.depth_m[c] - own) <= 0.5) ++equal;
    }
  }
  std::cout << "Nordic from its own h: " << equal << " of " << checked
            << " water nodes get their own h back (the rest a shallower neighbour's)\n";
  EXPECT_GT(checked, 200U);
  // Samples on a cell's edge go to both cells, and the cells are lon/lat polygons, not the
  // generator's nearest-point regions: a few nodes take a neighbour's h, most their own.
  EXPECT_GE(equal * 10, checked * 9);

  // The README's mission (dive to 200 m) at 200, 230 and 300 m, with and without the file.
  double reference_s = 0.0;
  for (const double min_depth : {200.0, 230.0, 300.0}) {
    for (const bool with_file : {false, true}) {
      SCOPED_TRACE("min_depth " + std::to_string(min_depth) + (with_file ? " with" : " without"));
      MissionRequest request;
      request.source = ForecastSource{"Nordic_subset", *grid, {}};
      request.start = {12.6, 67.3};
      request.goals = {{13.0, 67.45}};
      request.depart_time = 1454414400.0;  // 2016-02-02T12:00:00Z
      request.dive = DiveProfile{.climb_to_m = 0.0, .dive_to_m = 200.0};
      request.grid_spacing = test_support::SanitizerSpacing(2000.0);
      request.water.min_depth_m = min_depth;
      if (with_file) request.bathymetry = bathymetry;
      const Result<MissionResult> result = PlanMission(request);
      if (min_depth == 300.0) {
        ASSERT_FALSE(result.ok());
        EXPECT_THAT(result.status().message(),
                    HasSubstr("start: (12.6, 67.3) is refused by the mission's water limits"));
        continue;
      }
      ASSERT_TRUE(result.ok()) << result.status().ToString();
      EXPECT_EQ(result->outcome,
                min_depth == 200.0 ? MissionOutcome::kReached : MissionOutcome::kUnreachable)
          << result->reason;
      if (result->outcome == MissionOutcome::kReached) {
        std::cout << "Nordic min_depth 200 " << (with_file ? "with" : "without")
                  << " the file: " << result->plan.travel_time << " s\n";
        if (!with_file) reference_s = result->plan.travel_time;
        if (with_file) {
          EXPECT_NEAR(result->plan.travel_time, reference_s, 1e-6 * reference_s);
        }
      }
    }
  }
}

}  // namespace
}  // namespace zermelo::core
