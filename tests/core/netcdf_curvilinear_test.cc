#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/forecast/curvilinear_reader.h"
#include "core/forecast/grid_projection.h"
#include "core/forecast/nc_file.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

using test_util::kOceanDir;
using test_util::kTestNcDir;
constexpr double kDeg = std::numbers::pi / 180.0;
// The reader stores float32; expected values come from doubles printed by ncdump.
constexpr double kFloatTolerance = 1e-6;

std::optional<Result<CurvilinearForecastData>> ReadOceanFile(const std::string& name) {
  return test_util::ReadOceanFile(
      name, [](const std::string& path) { return ReadCurvilinearForecast(path); });
}

// Grid-relative (u, v) rotated to (east, north) for a grid x axis `beta_rad` counter-clockwise
// from east: the README's convention, written out here independently of the reader.
std::pair<double, double> ToEastNorth(double u, double v, double beta_rad) {
  return {u * std::cos(beta_rad) - v * std::sin(beta_rad),
          u * std::sin(beta_rad) + v * std::cos(beta_rad)};
}

// Direction (radians counter-clockwise from east) of the step from cell (y, x) to (y, x + 1)
// on the loaded cell positions, with an equirectangular metric at the mid latitude.
double GridXDirection(const CurvilinearForecastData& data, std::size_t y, std::size_t x) {
  const std::size_t a = data.CellIndex(y, x);
  const std::size_t b = data.CellIndex(y, x + 1);
  const double mid_lat = 0.5 * (data.lat_deg[a] + data.lat_deg[b]) * kDeg;
  const double east = (data.lon_deg[b] - data.lon_deg[a]) * std::cos(mid_lat);
  const double north = data.lat_deg[b] - data.lat_deg[a];
  return std::atan2(north, east);
}

std::size_t CountWater(const CurvilinearForecastData& data, std::size_t k) {
  std::size_t water = 0;
  for (std::size_t y = 0; y < data.n_y; ++y) {
    for (std::size_t x = 0; x < data.n_x; ++x) water += data.IsWater(k, y, x) ? 1 : 0;
  }
  return water;
}

void ExpectVelocity(const CurvilinearForecastData& data, std::size_t t, std::size_t k,
                    std::size_t y, std::size_t x, std::pair<double, double> east_north) {
  ASSERT_TRUE(data.IsWater(k, y, x)) << "(" << y << ", " << x << ")";
  EXPECT_NEAR(data.u_mps[data.Index(t, k, y, x)], east_north.first, kFloatTolerance);
  EXPECT_NEAR(data.v_mps[data.Index(t, k, y, x)], east_north.second, kFloatTolerance);
}

void ExpectLand(const CurvilinearForecastData& data, std::size_t k, std::size_t y, std::size_t x) {
  EXPECT_FALSE(data.IsWater(k, y, x)) << "(" << y << ", " << x << ")";
  EXPECT_TRUE(std::isnan(data.u_mps[data.Index(0, k, y, x)]));
  EXPECT_TRUE(std::isnan(data.v_mps[data.Index(0, k, y, x)]));
}

// Expected values: `ncdump -v u_sur -f c WCOFS_subset.nc` (and v_sur, angle, lon_rho, lat_rho,
// mask_rho, mask_u, ocean_time), which label every value with its (t, eta, xi) index.
// Rotation verified twice: the expected east/north values are rotated here from the raw
// grid-relative ncdump values by the file's angle, and that angle agrees within 1 degree with
// the direction of the lon_rho/lat_rho step along xi (the README's geometric check).
TEST(NetcdfCurvilinearTest, ReadsWcofsCGridRotatedToEastNorth) {
  const auto loaded = ReadOceanFile("WCOFS_subset.nc");
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const CurvilinearForecastData& data = **loaded;
  EXPECT_EQ(data.u_variable, "u_sur");  // by standard_name sea_water_surface_x_velocity
  EXPECT_EQ(data.v_variable, "v_sur");
  ASSERT_EQ(data.n_y, 68U);  // eta_rho
  ASSERT_EQ(data.n_x, 37U);  // xi_rho
  ASSERT_EQ(data.n_depth(), 1U);
  ASSERT_EQ(data.n_time(), 4U);
  EXPECT_DOUBLE_EQ(data.depth_m[0], 0.0);
  EXPECT_DOUBLE_EQ(data.time_unix_s[0], 1729126800.0);  // 277520400 s after 2016: 2024-10-17 01Z
  EXPECT_DOUBLE_EQ(data.time_unix_s[3], 1729137600.0);  // 2024-10-17T04:00:00Z
  EXPECT_NEAR(data.lon_deg[data.CellIndex(20, 5)], -124.869303983807, 1e-9);
  EXPECT_NEAR(data.lat_deg[data.CellIndex(20, 5)], 44.2366771835866, 1e-9);

  // Interior cell: u_sur(0,20,4), u_sur(0,20,5) averaged along xi, v_sur(0,19,5), v_sur(0,20,5)
  // along eta, rotated by angle(20,5) = 0.2930 rad (16.8 deg).
  ExpectVelocity(data, 0, 0, 20, 5,
                 ToEastNorth(0.5 * (0.182826429605484 + 0.198211506009102),
                             0.5 * (-0.0551823861896992 + -0.0981828644871712), 0.292964795734722));
  // Coastal cell at t 3: its east u point (7,16) is land (mask_u 0, u_sur fill): a closed wall.
  ExpectVelocity(
      data, 3, 0, 7, 16,
      ToEastNorth(0.5 * (-0.0925827920436859 + 0.0),
                  0.5 * (-0.00516730872914195 + -0.00524547649547458), 0.291280508123617));
  ExpectLand(data, 0, 5, 20);  // mask_rho(5,20) = 0
  ExpectLand(data, 0, 1, 0);   // water in mask_rho, but xi 0 has no western u point
  ExpectLand(data, 0, 67, 3);  // eta 67 has no northern v point
  // mask_rho water (1849) minus the edge rows/columns: counted from the ncdump output.
  EXPECT_EQ(CountWater(data, 0), 1726U);

  // Geometry: angle(y, x) from ncdump against the xi step of lon_rho/lat_rho.
  EXPECT_NEAR(GridXDirection(data, 20, 5), 0.292964795734722, 1.0 * kDeg);
  EXPECT_NEAR(GridXDirection(data, 50, 30), 0.268431312190255, 1.0 * kDeg);
  EXPECT_NEAR(GridXDirection(data, 60, 2), 0.281323988907725, 1.0 * kDeg);
}

// Nordic_subset.nc unpacking, with the scale_factor/add_offset of `ncdump -h Nordic_subset.nc`.
double NordicU(double raw) {
  return raw * -2.378769e-05 + 0.3410598;
}
double NordicV(double raw) {
  return raw * -2.352055e-05 + 0.1586902;
}
double NordicAngle(double raw) {
  return raw * -4.42241597130484e-06 + 0.77288618683815;
}
double NordicH(double raw) {
  return raw * -0.0478392235854239 + 1577.5;
}
double NordicZeta(double raw) {
  return raw * -1.768878e-05 + -0.1219174;
}
double NordicCsR(double raw) {
  return raw * -1.41243098925812e-05 + -0.463226376171926;
}
constexpr double kNordicHc = 30.0;  // hc: raw 0, add_offset 30

// Depth below the surface of a Vtransform 2 rho point, written out from the README's
// z = zeta + (zeta + h) (hc s + h C) / (hc + h), independently of roms_vertical.
double NordicDepth(double s, double cs, double h, double zeta) {
  const double z = zeta + (zeta + h) * (kNordicHc * s + h * cs) / (kNordicHc + h);
  return zeta - z;
}

// Expected values: `ncdump -v u -f c Nordic_subset.nc` (and v, angle, lon_rho, lat_rho, h, zeta,
// Cs_r, s_rho, mask_rho, mask_u, mask_v, ocean_time), which prints the raw packed shorts and
// labels each with its index; they are unpacked here with the attributes of `ncdump -h`. The
// 35 s_rho levels (Vtransform 2, hc 30 m) are resampled onto fixed depths 0..300 m (max h is
// 319 m). Rotation verified as for WCOFS: expected values rotated here by the file's angle, and
// the angle checked against the lon_rho/lat_rho step along xi.
TEST(NetcdfCurvilinearTest, ReadsNordicSigmaLevelsAsDepthsWithPackedMasks) {
  const auto loaded = ReadOceanFile("Nordic_subset.nc");
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const CurvilinearForecastData& data = **loaded;
  EXPECT_EQ(data.u_variable, "u");
  EXPECT_EQ(data.v_variable, "v");
  ASSERT_EQ(data.n_y, 21U);
  ASSERT_EQ(data.n_x, 31U);
  ASSERT_EQ(data.n_depth(), 13U);
  ASSERT_EQ(data.n_time(), 3U);
  EXPECT_EQ(data.depth_m,
            (std::vector<double>{0, 5, 10, 20, 30, 50, 75, 100, 125, 150, 200, 250, 300}));
  EXPECT_DOUBLE_EQ(data.time_unix_s[0], 1454414400.0);  // 2016-02-02T12:00:00Z
  EXPECT_DOUBLE_EQ(data.time_unix_s[2], 1454587200.0);  // 2016-02-04T12:00:00Z
  EXPECT_NEAR(data.lon_deg[data.CellIndex(10, 10)], 156 * -0.000253385780917516 + 13.7168829441071,
              1e-9);
  EXPECT_NEAR(data.lat_deg[data.CellIndex(10, 10)],
              15623 * -9.21654656119219e-05 + 68.6641273498535, 1e-9);

  // Surface (0 m): above the top rho point (s_rho index 34, 0.45 m down here), so its value:
  // u(1,34,10,9), u(1,34,10,10) along xi (xi_u = xi_rho here: u(j,i) is east of rho(j,i)),
  // v(1,34,9,10), v(1,34,10,10) along eta, angle(10,10) = 0.7736 rad (44.3 deg).
  ExpectVelocity(data, 1, 0, 10, 10,
                 ToEastNorth(0.5 * (NordicU(15961) + NordicU(13730)),
                             0.5 * (NordicV(2902) + NordicV(-131)), NordicAngle(-156)));

  // 50 m at (10,10), t 1: h(10,10) = raw 28877 (196.05 m), zeta(1,10,10) = raw -20469
  // (0.240 m). s_rho index 11 (s -0.671428571428571, Cs_r raw -17634) lies at 53.95 m and
  // index 12 (s -0.642857142857143, Cs_r raw -19312) at 49.17 m: interpolate linearly between
  // them. Raw u(1,11,10,9) 15250, u(1,11,10,10) 16885, u(1,12,10,9) 15248, u(1,12,10,10) 16785;
  // v(1,11,9,10) 5720, v(1,11,10,10) 3906, v(1,12,9,10) 5564, v(1,12,10,10) 3314.
  {
    const double h = NordicH(28877);
    const double zeta = NordicZeta(-20469);
    const double deep = NordicDepth(-0.671428571428571, NordicCsR(-17634), h, zeta);
    const double shallow = NordicDepth(-0.642857142857143, NordicCsR(-19312), h, zeta);
    ASSERT_GT(deep, 50.0);
    ASSERT_LT(shallow, 50.0);
    const double w = (50.0 - shallow) / (deep - shallow);  // weight of the deeper level
    const auto [deep_east, deep_north] =
        ToEastNorth(0.5 * (NordicU(15250) + NordicU(16885)), 0.5 * (NordicV(5720) + NordicV(3906)),
                    NordicAngle(-156));
    const auto [shallow_east, shallow_north] =
        ToEastNorth(0.5 * (NordicU(15248) + NordicU(16785)), 0.5 * (NordicV(5564) + NordicV(3314)),
                    NordicAngle(-156));
    ASSERT_DOUBLE_EQ(data.depth_m[5], 50.0);
    ExpectVelocity(
        data, 1, 5, 10, 10,
        {w * deep_east + (1.0 - w) * shallow_east, w * deep_north + (1.0 - w) * shallow_north});
  }

  // A shallow column: h(3,2) = raw 32138 (40.05 m), water in mask_rho; its deepest rho point
  // is about 38 m down, so 30 m is water and 50 m and below are land.
  EXPECT_NEAR(NordicH(32138), 40.05, 0.01);
  ASSERT_DOUBLE_EQ(data.depth_m[4], 30.0);
  EXPECT_TRUE(data.IsWater(4, 3, 2));
  EXPECT_TRUE(std::isfinite(data.u_mps[data.Index(2, 4, 3, 2)]));
  for (std::size_t k = 5; k < data.n_depth(); ++k) ExpectLand(data, k, 3, 2);
  // h(3,1) = raw 31992 (47.0 m): its deepest rho point is about 44.7 m down, so 50 m is land.
  EXPECT_TRUE(data.IsWater(4, 3, 1));
  ExpectLand(data, 5, 3, 1);

  // Land: mask_rho(5,20) is raw 32766 (0 once unpacked and rounded) while u(1,34,5,20) is raw 0,
  // a fake 0.341 m/s that must not survive at any depth.
  for (std::size_t k = 0; k < data.n_depth(); ++k) ExpectLand(data, k, 5, 20);
  ExpectLand(data, 0, 0, 10);  // eta 0 has no southern v point
  // 466 mask_rho water points, 446 of them with eta >= 1 and xi >= 1 (from the ncdump output).
  EXPECT_EQ(CountWater(data, 0), 446U);
  // The sea floor closes in with depth. At 300 m no column is water: the deepest rho point of
  // the deepest column (h 319 m) is about 297 m down, beyond the 1 m tolerance.
  for (std::size_t k = 1; k < data.n_depth(); ++k) {
    EXPECT_LE(CountWater(data, k), CountWater(data, k - 1)) << data.depth_m[k] << " m";
  }
  EXPECT_LT(CountWater(data, 5), CountWater(data, 0));
  EXPECT_EQ(CountWater(data, 12), 0U);

  EXPECT_NEAR(GridXDirection(data, 10, 10), NordicAngle(-156), 1.0 * kDeg);
  EXPECT_NEAR(GridXDirection(data, 3, 25), NordicAngle(5801), 1.0 * kDeg);
}

// Expected values: `ncdump -v u,v,longitude -f c Arctic20_1to5Feb_2016.nc` (and latitude, time,
// depth), whose comments label each raw short, e.g. "1306,   // u(0,0,0,0)"; unpacked here with
// scale_factor 0.0003052223 (-32767 is fill).
// Rotation verified three ways: the reader takes beta from PROJ (the x axis of the proj4 string at
// each cell), while the expected values here are rotated by the independent closed form for a
// north polar stereographic grid, beta = 58 deg - longitude (the proj4 lon_0); PROJ's beta is
// checked against that closed form in ArcticProjectionBetaMatchesClosedForm; and beta is checked
// against the direction of the longitude/latitude step along X below.
TEST(NetcdfCurvilinearTest, ReadsArcticPolarStereographicZLevels) {
  const auto loaded = ReadOceanFile("Arctic20_1to5Feb_2016.nc");
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const CurvilinearForecastData& data = **loaded;
  EXPECT_EQ(data.u_variable, "u");  // by standard_name x_sea_water_velocity
  EXPECT_EQ(data.v_variable, "v");
  ASSERT_EQ(data.n_y, 51U);
  ASSERT_EQ(data.n_x, 91U);
  ASSERT_EQ(data.n_depth(), 17U);
  ASSERT_EQ(data.n_time(), 5U);
  EXPECT_DOUBLE_EQ(data.depth_m[0], 0.0);
  EXPECT_DOUBLE_EQ(data.depth_m[3], 15.0);
  EXPECT_DOUBLE_EQ(data.depth_m[16], 3000.0);
  EXPECT_DOUBLE_EQ(data.time_unix_s[0], 1454328000.0);  // 2016-02-01T12:00:00Z
  EXPECT_DOUBLE_EQ(data.time_unix_s[4], 1454673600.0);  // 2016-02-05T12:00:00Z

  constexpr double kScale = 0.0003052223;
  const auto beta = [](double lon_deg) { return (58.0 - lon_deg) * kDeg; };
  // u(2,0,34,53) = -1339, v(2,0,34,53) = -1640 at longitude(34,53) = 17.83441 (beta 40.2 deg).
  ExpectVelocity(data, 2, 0, 34, 53, ToEastNorth(-1339 * kScale, -1640 * kScale, beta(17.83441)));
  // u(2,3,20,30) = -60, v(2,3,20,30) = 61 at 15 m, longitude(20,30) = 12.79165.
  ExpectVelocity(data, 2, 3, 20, 30, ToEastNorth(-60 * kScale, 61 * kScale, beta(12.79165)));
  // Corners at t 0, surface: u(0,0,0,0) = 1306, v(0,0,0,0) = -219, longitude(0,0) = 9.794785
  // (beta 48.2 deg); u(0,0,50,90) = -114, v(0,0,50,90) = 207, longitude(50,90) = 44.84246.
  ExpectVelocity(data, 0, 0, 0, 0, ToEastNorth(1306 * kScale, -219 * kScale, beta(9.794785)));
  ExpectVelocity(data, 0, 0, 50, 90, ToEastNorth(-114 * kScale, 207 * kScale, beta(44.84246)));
  ExpectLand(data, 0, 5, 20);  // u(0,0,5,20) is fill, mask(5,20) = 0
  // (0, 0) has data at the surface but is fill at 1000 m at every time: the coast moves.
  EXPECT_TRUE(data.IsWater(0, 0, 0));
  ExpectLand(data, 14, 0, 0);
  EXPECT_EQ(CountWater(data, 0), 4278U);  // 363 of 4641 surface cells are fill (7.8 %)

  EXPECT_NEAR(GridXDirection(data, 34, 53), beta(17.83441), 1.0 * kDeg);
  EXPECT_NEAR(GridXDirection(data, 8, 22), beta(14.27303), 1.0 * kDeg);
  EXPECT_NEAR(GridXDirection(data, 40, 70), beta(27.12319), 1.0 * kDeg);
  EXPECT_NEAR(GridXDirection(data, 5, 1), beta(8.43235), 1.0 * kDeg);
}

// The Arctic20 projection as the reader builds it (proj4_string, X/Y in km).
std::optional<ProjectedGrid> ReadArcticGrid() {
  auto file = NcFile::Open(kOceanDir + "Arctic20_1to5Feb_2016.nc");
  if (!file.ok()) return std::nullopt;
  const auto mapping = file->FindVariable("polar_stereographic");
  const auto x = file->FindVariable("X");
  const auto y = file->FindVariable("Y");
  if (!mapping || !x || !y) return std::nullopt;
  auto grid = ReadProjectedGrid(*file, *mapping, *x, *y);
  if (!grid.ok()) {
    ADD_FAILURE() << grid.status().ToString();
    return std::nullopt;
  }
  return std::move(grid).value();
}

struct Cell {
  std::size_t y;
  std::size_t x;
};
// Four corners, the centre and two interior cells of the 51 x 91 Arctic20 grid.
const std::vector<Cell> kArcticCells = {{0, 0},   {0, 90},  {50, 0}, {50, 90},
                                        {25, 45}, {34, 53}, {8, 22}};

// PROJ's x-axis angle (a geodesic azimuth between points PROJ unprojects either side of the cell
// along X) against the independent closed form for a north polar stereographic projection on a
// sphere, beta = lon_0 - lon, at PROJ's longitude of the cell. Measured agreement: 2.4e-10 rad.
TEST(NetcdfCurvilinearTest, ArcticProjectionBetaMatchesClosedForm) {
  if (!std::filesystem::exists(kOceanDir + "Arctic20_1to5Feb_2016.nc")) {
    GTEST_SKIP() << "no Arctic20_1to5Feb_2016.nc in " << kOceanDir;
  }
  const auto grid = ReadArcticGrid();
  ASSERT_TRUE(grid.has_value());
  EXPECT_EQ(grid->definition, "+proj=stere +a=6371000 +b=6371000 +lat_0=90 +lat_ts=60 +lon_0=58");
  ASSERT_EQ(grid->x_m.size(), 91U);
  ASSERT_EQ(grid->y_m.size(), 51U);
  EXPECT_DOUBLE_EQ(grid->x_m[0], -1971000.0);  // X is in km
  EXPECT_DOUBLE_EQ(grid->y_m[50], -757000.0);
  for (const Cell c : kArcticCells) {
    const ProjectedXyM xy{grid->x_m[c.x], grid->y_m[c.y]};
    const auto lon_lat = grid->projection.ToLonLat(xy);
    const auto beta = grid->projection.XAxisAngleRad(xy);
    ASSERT_TRUE(lon_lat.ok() && beta.ok());
    const double closed_form =
        std::remainder((58.0 - lon_lat->lon_deg) * kDeg, 2.0 * std::numbers::pi);
    EXPECT_NEAR(*beta, closed_form, 1e-8) << "(" << c.y << ", " << c.x << ")";
  }
}

// The file's longitude/latitude against PROJ's inverse of its X/Y. They disagree by far more than
// float rounding: up to 17.8 km (0.89 grid cells; 0.16 deg in latitude, 0.43 deg in longitude),
// because the arrays were made with R = 6367 km and X/Y shifted by (-9, -13) km, not with the
// proj4_string's R = 6371 km. The reader accepts up to one grid spacing (20 km) and keeps the
// file's lon/lat; this test pins the measured offset and its explanation.
TEST(NetcdfCurvilinearTest, ArcticFileLonLatAgainstProjection) {
  const auto loaded = ReadOceanFile("Arctic20_1to5Feb_2016.nc");
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const CurvilinearForecastData& data = **loaded;
  const auto grid = ReadArcticGrid();
  ASSERT_TRUE(grid.has_value());
  auto explained = GridProjection::Create(
      "+proj=stere +R=6367000 +lat_0=90 +lat_ts=60 +lon_0=58 +x_0=9000 +y_0=13000");
  ASSERT_TRUE(explained.ok()) << explained.status().ToString();
  double max_distance_m = 0.0;
  double max_explained_m = 0.0;
  for (std::size_t y = 0; y < data.n_y; ++y) {
    for (std::size_t x = 0; x < data.n_x; ++x) {
      const LonLatDeg in_file{data.lon_deg[data.CellIndex(y, x)],
                              data.lat_deg[data.CellIndex(y, x)]};
      const auto proj = grid->projection.ToLonLat({grid->x_m[x], grid->y_m[y]});
      const auto other = explained->ToLonLat({grid->x_m[x], grid->y_m[y]});
      ASSERT_TRUE(proj.ok() && other.ok());
      max_distance_m = std::max(max_distance_m, grid->projection.DistanceM(in_file, *proj));
      max_explained_m = std::max(max_explained_m, explained->DistanceM(in_file, *other));
    }
  }
  std::cout << "Arctic20 file lon/lat vs PROJ(X, Y): max " << max_distance_m
            << " m; vs R = 6367 km shifted: max " << max_explained_m << " m\n";
  EXPECT_GT(max_distance_m, 17700.0);  // measured 17827 m
  EXPECT_LT(max_distance_m, 17900.0);
  EXPECT_LT(max_explained_m, 1.5);  // measured 0.90 m: float32 rounding of the arrays
  // The corner (0, 0): PROJ puts it at (9.7146, 64.9556), the file at (9.794785, 64.79916).
  const auto corner = grid->projection.ToLonLat({grid->x_m[0], grid->y_m[0]});
  ASSERT_TRUE(corner.ok());
  EXPECT_NEAR(corner->lon_deg, 9.7146, 1e-4);
  EXPECT_NEAR(corner->lat_deg, 64.9556, 1e-4);
}

// North polar stereographic on a sphere, true scale at the pole (k0 = 1): rho = 2 R tan(45 -
// lat/2), x = rho sin(lon - lon_0), y = -rho cos(lon - lon_0).
TEST(GridProjectionTest, PolarStereographicKnownPointsAndRoundTrip) {
  constexpr double kR = 6371000.0;
  auto projection = GridProjection::Create("+proj=stere +R=6371000 +lat_0=90 +lat_ts=90 +lon_0=0");
  ASSERT_TRUE(projection.ok()) << projection.status().ToString();
  EXPECT_DOUBLE_EQ(projection->semi_major_axis_m(), kR);
  EXPECT_DOUBLE_EQ(projection->flattening(), 0.0);
  const auto equator = projection->ToProjected({90.0, 0.0});
  ASSERT_TRUE(equator.ok());
  EXPECT_NEAR(equator->x_m, 2.0 * kR, 1e-6);
  EXPECT_NEAR(equator->y_m, 0.0, 1e-6);
  const auto lat60 = projection->ToProjected({0.0, 60.0});
  ASSERT_TRUE(lat60.ok());
  EXPECT_NEAR(lat60->x_m, 0.0, 1e-6);
  EXPECT_NEAR(lat60->y_m, -2.0 * kR * std::tan(15.0 * kDeg), 1e-6);
  const auto pole = projection->ToLonLat({0.0, 0.0});
  ASSERT_TRUE(pole.ok());
  EXPECT_NEAR(pole->lat_deg, 90.0, 1e-12);
  for (int i = -5; i <= 5; ++i) {
    const double lon = 34.0 * i;
    for (const double lat : {30.0, 50.0, 70.0, 85.0, 89.9}) {
      const auto xy = projection->ToProjected({lon, lat});
      ASSERT_TRUE(xy.ok());
      const auto back = projection->ToLonLat(*xy);
      ASSERT_TRUE(back.ok());
      EXPECT_NEAR(back->lon_deg, lon, 1e-9);
      EXPECT_NEAR(back->lat_deg, lat, 1e-9);
    }
  }
}

// On an ellipsoid too, polar stereographic meridians are straight lines through the pole and the
// projection is conformal, so the x axis is at lon_0 - lon (north) or lon - lon_0 (south) from
// east: a closed form independent of PROJ's ellipsoidal formulas.
TEST(GridProjectionTest, XAxisAngleMatchesClosedFormOnEllipsoid) {
  auto north = GridProjection::Create("+proj=stere +lat_0=90 +lat_ts=70 +lon_0=-45 +ellps=WGS84");
  auto south = GridProjection::Create("+proj=stere +lat_0=-90 +lat_ts=-71 +lon_0=0 +ellps=WGS84");
  ASSERT_TRUE(north.ok()) << north.status().ToString();
  ASSERT_TRUE(south.ok()) << south.status().ToString();
  EXPECT_NEAR(north->flattening(), 1.0 / 298.257223563, 1e-12);
  const auto wrap = [](double a) { return std::remainder(a, 2.0 * std::numbers::pi); };
  for (int i = -7; i <= 7; ++i) {
    const double lon = 25.0 * i;
    for (const double lat : {50.0, 65.0, 80.0, 89.0}) {
      const auto beta_north = north->XAxisAngleRad(LonLatDeg{lon, lat});
      const auto beta_south = south->XAxisAngleRad(LonLatDeg{lon, -lat});
      ASSERT_TRUE(beta_north.ok() && beta_south.ok());
      EXPECT_NEAR(wrap(*beta_north - (-45.0 - lon) * kDeg), 0.0, 1e-8) << lon << " " << lat;
      EXPECT_NEAR(wrap(*beta_south - lon * kDeg), 0.0, 1e-8) << lon << " " << -lat;
    }
  }
}

TEST(GridProjectionTest, RejectsBadDefinitions) {
  const auto unknown = GridProjection::Create("+proj=sterre +R=6371000 +lat_0=90");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(unknown.status().message().find("'+proj=sterre +R=6371000 +lat_0=90' is rejected"),
            std::string::npos)
      << unknown.status().ToString();
  const auto geographic = GridProjection::Create("+proj=longlat +ellps=WGS84");
  ASSERT_FALSE(geographic.ok());
  EXPECT_EQ(geographic.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(geographic.status().message().find("not a projected CRS"), std::string::npos)
      << geographic.status().ToString();
}

// forecast_polar_cf.cdl (CF attributes only, metres) and forecast_polar_km.cdl (proj4_string,
// km): the same grid, whose lon/lat come from the closed form; grid-relative (1, 0) turns into
// (cos beta, sin beta) and (0, 1) into (-sin beta, cos beta), beta = 58 deg - longitude.
TEST(NetcdfCurvilinearTest, RotatesProjectedGridFromCfAttributesOrProj4InKm) {
  for (const char* name : {"forecast_polar_cf.nc", "forecast_polar_km.nc"}) {
    const auto data = ReadCurvilinearForecast(kTestNcDir + name);
    ASSERT_TRUE(data.ok()) << data.status().ToString();
    ASSERT_EQ(data->n_y, 2U);
    ASSERT_EQ(data->n_x, 3U);
    EXPECT_DOUBLE_EQ(data->lon_deg[data->CellIndex(1, 2)], 25.03059609653787) << name;
    for (std::size_t y = 0; y < 2; ++y) {
      const double beta_0 = (58.0 - data->lon_deg[data->CellIndex(y, 0)]) * kDeg;
      const double beta_1 = (58.0 - data->lon_deg[data->CellIndex(y, 1)]) * kDeg;
      const double beta_2 = (58.0 - data->lon_deg[data->CellIndex(y, 2)]) * kDeg;
      ExpectVelocity(*data, 0, 0, y, 0, ToEastNorth(1.0, 0.0, beta_0));
      ExpectVelocity(*data, 0, 0, y, 1, ToEastNorth(0.0, 1.0, beta_1));
      ExpectVelocity(*data, 0, 0, y, 2, ToEastNorth(0.5, 0.5, beta_2));
    }
    // The rotation is large here (beta about 33 deg), so an unrotated read would fail above.
    EXPECT_NEAR(data->u_mps[data->Index(0, 0, 0, 0)], std::cos(33.69 * kDeg), 1e-3) << name;
  }
}

TEST(NetcdfCurvilinearTest, RejectsProj4StringThatProjRejects) {
  const std::string path = kTestNcDir + "forecast_polar_bad_proj.nc";
  const auto data = ReadCurvilinearForecast(path);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.status().code(), StatusCode::kInvalidArgument);
  const std::string& message = data.status().message();
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("grid mapping 'polar_stereographic'"), std::string::npos) << message;
  EXPECT_NE(message.find("+proj=sterre"), std::string::npos) << message;
  EXPECT_NE(message.find("rejected by PROJ"), std::string::npos) << message;
}

TEST(NetcdfCurvilinearTest, RejectsCoordinatesThatDisagreeWithTheProjection) {
  const std::string path = kTestNcDir + "forecast_polar_mismatch.nc";
  const auto data = ReadCurvilinearForecast(path);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.status().code(), StatusCode::kInvalidArgument);
  const std::string& message = data.status().message();
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("cell (y 0, x 0)"), std::string::npos) << message;
  EXPECT_NE(message.find("the coordinates and the projection disagree"), std::string::npos)
      << message;
}

// forecast_roms_cgrid.cdl: averaging to rho points, walls, missing edge neighbours, rotation.
TEST(NetcdfCurvilinearTest, AveragesCGridToRhoPointsWithWallsAndEdges) {
  const auto data = ReadCurvilinearForecast(kTestNcDir + "forecast_roms_cgrid.nc");
  ASSERT_TRUE(data.ok()) << data.status().ToString();
  ASSERT_EQ(data->n_y, 3U);
  ASSERT_EQ(data->n_x, 4U);
  EXPECT_DOUBLE_EQ(data->time_unix_s[0], 1451610000.0);  // 2016-01-01T01:00:00Z
  EXPECT_DOUBLE_EQ(data->lon_deg[data->CellIndex(2, 1)], -0.2);
  EXPECT_DOUBLE_EQ(data->lat_deg[data->CellIndex(2, 1)], 0.1);
  // (1,1): u = (1 + 3) / 2 = 2 along xi, v = (0.5 + 1.5) / 2 = 1 along eta; xi points north.
  EXPECT_FLOAT_EQ(data->u_mps[data->Index(0, 0, 1, 1)], -1.0F);
  EXPECT_FLOAT_EQ(data->v_mps[data->Index(0, 0, 1, 1)], 2.0F);
  // (1,2): its east u point is land, a wall: u = (3 + 0) / 2.
  EXPECT_FLOAT_EQ(data->u_mps[data->Index(0, 0, 1, 2)], -1.0F);
  EXPECT_FLOAT_EQ(data->v_mps[data->Index(0, 0, 1, 2)], 1.5F);
  EXPECT_EQ(CountWater(*data, 0), 2U);
  ExpectLand(*data, 0, 1, 0);  // no u point to the west
  ExpectLand(*data, 0, 1, 3);  // no u point to the east (xi_u = 3)
  ExpectLand(*data, 0, 0, 1);  // no v point to the south
  ExpectLand(*data, 0, 2, 1);  // no v point to the north (eta_v = 2)
}

// forecast_roms_sigma.cdl: Vtransform 1 levels with zeta != 0 resampled through the reader.
TEST(NetcdfCurvilinearTest, ResamplesSigmaLevelsToDepthsWithVtransform1) {
  const auto data = ReadCurvilinearForecast(kTestNcDir + "forecast_roms_sigma.nc");
  ASSERT_TRUE(data.ok()) << data.status().ToString();
  ASSERT_EQ(data->depth_m, (std::vector<double>{0, 5, 10, 20, 30}));  // down to max h, 30 m
  // (1,1): levels at 4.59 m (2 m/s) and 17.85 m (1 m/s); the 1 m tolerance ends at 18.85 m.
  ExpectVelocity(*data, 0, 0, 1, 1, {2.0, 0.0});  // above the top level: its value
  ExpectVelocity(*data, 0, 1, 1, 1, {2.0 - (5.0 - 4.59) / 13.26, 0.0});
  ExpectVelocity(*data, 0, 2, 1, 1, {2.0 - (10.0 - 4.59) / 13.26, 0.0});
  ExpectLand(*data, 3, 1, 1);
  ExpectLand(*data, 4, 1, 1);
  // (1,2): levels at 2.7 m and 8.5 m; 10 m is below 8.5 + 1 m, so land.
  ExpectVelocity(*data, 0, 0, 1, 2, {2.0, 0.0});
  ExpectVelocity(*data, 0, 1, 1, 2, {2.0 - (5.0 - 2.7) / 5.8, 0.0});
  ExpectLand(*data, 2, 1, 2);
  EXPECT_EQ(CountWater(*data, 0), 2U);
  EXPECT_EQ(CountWater(*data, 2), 1U);
  EXPECT_EQ(CountWater(*data, 3), 0U);
}

TEST(NetcdfCurvilinearTest, RejectsSigmaFilesLackingOrContradictingAVerticalVariable) {
  for (const char* dropped : {"Cs_r", "hc", "Vtransform", "h"}) {
    const std::string path = kTestNcDir + "forecast_roms_sigma_no_" + dropped + ".nc";
    const auto data = ReadCurvilinearForecast(path);
    ASSERT_FALSE(data.ok()) << dropped;
    EXPECT_EQ(data.status().code(), StatusCode::kFailedPrecondition) << data.status().ToString();
    EXPECT_NE(data.status().message().find(path), std::string::npos) << data.status().ToString();
    EXPECT_NE(data.status().message().find(std::string("no '") + dropped + "' variable"),
              std::string::npos)
        << data.status().ToString();
  }
  const std::string path = kTestNcDir + "forecast_roms_sigma_vtransform3.nc";
  const auto data = ReadCurvilinearForecast(path);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(data.status().message().find(path), std::string::npos);
  EXPECT_NE(data.status().message().find("Vtransform 3 is not supported"), std::string::npos)
      << data.status().ToString();
  // standard_name ocean_s_coordinate_g2 on a Vtransform 1 file.
  const auto contradicts = ReadCurvilinearForecast(kTestNcDir + "forecast_roms_sigma_g2_name.nc");
  ASSERT_FALSE(contradicts.ok());
  EXPECT_EQ(contradicts.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(contradicts.status().message().find("contradicts Vtransform 1"), std::string::npos)
      << contradicts.status().ToString();
}

TEST(NetcdfCurvilinearTest, ReadForecastPointsCurvilinearFilesHere) {
  for (const char* name : {"Nordic_subset.nc", "WCOFS_subset.nc", "Arctic20_1to5Feb_2016.nc"}) {
    if (!std::filesystem::exists(kOceanDir + name)) GTEST_SKIP() << "no " << kOceanDir << name;
    const auto data = ReadForecast(kOceanDir + name);
    ASSERT_FALSE(data.ok()) << name;
    EXPECT_EQ(data.status().code(), StatusCode::kFailedPrecondition) << data.status().ToString();
    EXPECT_NE(data.status().message().find(name), std::string::npos);
    EXPECT_NE(data.status().message().find("ReadCurvilinearForecast"), std::string::npos)
        << data.status().ToString();
    const bool explained = data.status().message().find("curvilinear grid") != std::string::npos ||
                           data.status().message().find("projected grid") != std::string::npos;
    EXPECT_TRUE(explained) << data.status().ToString();
  }
}

TEST(NetcdfCurvilinearTest, RejectsRegularGridsNamingTheFile) {
  const std::string path = kTestNcDir + "forecast_packed.nc";
  const auto data = ReadCurvilinearForecast(path);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(data.status().message().find(path), std::string::npos);
  EXPECT_NE(data.status().message().find("use ReadForecast"), std::string::npos)
      << data.status().ToString();
}

// A fuzz finding (fuzz/corpus/netcdf_forecast/roms_lat_1e175.nc): a ROMS grid with latitudes of
// 1e175 loaded. Coordinates are held to the regular reader's bounds, the variable named.
TEST(NetcdfCurvilinearTest, RefusesCoordinatesOffTheGlobe) {
  for (const auto& [suffix, expected] :
       {std::pair<std::string, std::string>{"lat_beyond_pole",
                                            "latitude 'lat_rho' is outside -90..90"},
        {"lon_beyond_360", "longitude 'lon_rho' is outside -360..360"}}) {
    std::string path = kTestNcDir + "forecast_roms_cgrid_";
    path += suffix + ".nc";
    const auto data = ReadCurvilinearForecast(path);
    ASSERT_FALSE(data.ok()) << suffix;
    EXPECT_EQ(data.status().code(), StatusCode::kInvalidArgument) << data.status().ToString();
    EXPECT_NE(data.status().message().find(path), std::string::npos) << data.status().ToString();
    EXPECT_NE(data.status().message().find(expected), std::string::npos)
        << data.status().ToString();
  }
}

// Before, GliderDepthLevels made a level every 500 m down to 1e30 m: no end, no memory.
TEST(NetcdfCurvilinearTest, RefusesABathymetryDeeperThanAnyOcean) {
  const Status status =
      ReadCurvilinearForecast(kTestNcDir + "forecast_roms_sigma_h_1e30.nc").status();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("'h' (bathymetry) holds 1e+30 m"), std::string::npos)
      << status.message();
}

}  // namespace
}  // namespace zermelo::core
