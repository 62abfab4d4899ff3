#include "core/field/gridded_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/forecast/netcdf_reader.h"
#include "tests/core/gridded_test_util.h"
#include "tests/support/test_paths.h"

namespace zermelo::core {
namespace {

const std::string kOceanDir = test_paths::SharedDataDir() + "/ocean/";
constexpr double kT0 = 1730084400.0;  // 2024-10-28T03:00:00Z

// u = a + b lon + c lat + d (t - t0) + e z, v likewise: bilinear/linear interpolation of a field
// linear in every coordinate is exact.
struct LinearField {
  std::array<double, 5> u = {0.1, 0.2, -0.3, 2e-5, 1e-3};
  std::array<double, 5> v = {-0.2, -0.1, 0.25, -1e-5, -2e-3};

  static double Eval(const std::array<double, 5>& c, double lon, double lat, double z, double t) {
    return c[0] + c[1] * (lon + 125.0) + c[2] * (lat - 47.5) + c[3] * (t - kT0) + c[4] * z;
  }
  Vec2 At(double lon, double lat, double z, double t) const {
    return {Eval(u, lon, lat, z, t), Eval(v, lon, lat, z, t)};
  }
};

// A 5 x 4 lon/lat grid (non-uniform in both), 2 depths, 3 times (non-uniform), all water.
std::shared_ptr<ForecastData> MakeLinearData(const LinearField& field) {
  auto data = std::make_shared<ForecastData>();
  data->path = "synthetic";
  data->lon_deg = {-126.0, -125.6, -125.0, -124.5, -124.0};
  data->lat_deg = {47.0, 47.3, 47.7, 48.0};
  data->depth_m = {0.0, 50.0};
  data->time_unix_s = {kT0, kT0 + 3600.0, kT0 + 10800.0};
  const std::size_t cells = data->n_lon() * data->n_lat() * data->n_depth();
  data->u_mps.resize(cells * data->n_time());
  data->v_mps.resize(cells * data->n_time());
  data->water_mask.assign(cells, 1);
  for (std::size_t n = 0; n < data->n_time(); ++n) {
    for (std::size_t k = 0; k < data->n_depth(); ++k) {
      for (std::size_t j = 0; j < data->n_lat(); ++j) {
        for (std::size_t i = 0; i < data->n_lon(); ++i) {
          const Vec2 uv =
              field.At(data->lon_deg[i], data->lat_deg[j], data->depth_m[k], data->time_unix_s[n]);
          data->u_mps[data->Index(n, k, j, i)] = static_cast<float>(uv.x());
          data->v_mps[data->Index(n, k, j, i)] = static_cast<float>(uv.y());
        }
      }
    }
  }
  return data;
}

const LocalFrame kFrame({-125.0, 47.5});

using test_util::LocalVelocity;
using test_util::MakeLand;
using test_util::NumericGradient;

GriddedCurrentField MakeField(const std::shared_ptr<const ForecastData>& data,
                              const LocalFrame& frame = kFrame) {
  Result<GriddedCurrentField> field = GriddedCurrentField::Create(data, frame);
  EXPECT_TRUE(field.ok()) << field.status().ToString();
  return std::move(field).value();
}

TEST(GriddedCurrentFieldTest, RejectsBadData) {
  EXPECT_FALSE(GriddedCurrentField::Create(std::shared_ptr<const ForecastData>(), kFrame).ok());
  auto data = MakeLinearData({});
  data->lon_deg[2] = data->lon_deg[1];
  const Result<GriddedCurrentField> flat_axis = GriddedCurrentField::Create(data, kFrame);
  ASSERT_FALSE(flat_axis.ok());
  EXPECT_EQ(flat_axis.status().code(), StatusCode::kInvalidArgument);
  auto short_data = MakeLinearData({});
  short_data->u_mps.pop_back();
  EXPECT_FALSE(GriddedCurrentField::Create(short_data, kFrame).ok());
}

TEST(GriddedCurrentFieldTest, ReproducesALinearFieldAndItsGradient) {
  const LinearField linear;
  const GriddedCurrentField field = MakeField(MakeLinearData(linear));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> lon(-126.0, -124.0);
  std::uniform_real_distribution<double> lat(47.0, 48.0);
  std::uniform_real_distribution<double> depth(0.0, 50.0);
  std::uniform_real_distribution<double> time(kT0, kT0 + 10800.0);
  double worst_gradient = 0.0;
  for (int s = 0; s < 2000; ++s) {
    const LonLat ll{lon(rng), lat(rng)};
    const double z = depth(rng);
    const double t = time(rng);
    const Vec2 p = kFrame.ToLocal(ll);
    const Vec2 expected = LocalVelocity(kFrame, ll, linear.At(ll.lon_deg, ll.lat_deg, z, t));
    const Vec2 got = field.Velocity(p, z, t);
    // The locator's index error (well under 1e-4 of a cell) times gradients of ~0.3 per cell.
    EXPECT_NEAR(got.x(), expected.x(), 1e-5);
    EXPECT_NEAR(got.y(), expected.y(), 1e-5);

    const CurrentSample sample = field.VelocityAndGradient(p, z, t);
    EXPECT_EQ(sample.velocity, got);
    const VelocityGradient numeric = NumericGradient(field, p, z, t, 1.0);
    const std::array<double, 4> difference = {
        sample.gradient.u_x - numeric.u_x, sample.gradient.u_y - numeric.u_y,
        sample.gradient.v_x - numeric.v_x, sample.gradient.v_y - numeric.v_y};
    for (double d : difference) worst_gradient = std::max(worst_gradient, std::abs(d));
  }
  // The gradients are about 2e-6 1/s; a central difference across a lattice or grid cell edge
  // sees a kink, of relative size step / cell.
  EXPECT_LT(worst_gradient, 1e-9);
}

TEST(GriddedCurrentFieldTest, GradientIsInLocalMetres) {
  // Near the centre the local axes are east and north: du/dx = b / (metres per degree of lon).
  const LinearField linear;
  const GriddedCurrentField field = MakeField(MakeLinearData(linear));
  const CurrentSample s = field.VelocityAndGradient(Vec2(10.0, -20.0), 0.0, kT0);
  const Vec2 metres_per_deg = MetresPerDegree(47.5);
  EXPECT_NEAR(s.gradient.u_x, linear.u[1] / metres_per_deg.x(), 1e-3 * std::abs(linear.u[1]));
  EXPECT_NEAR(s.gradient.u_y, linear.u[2] / metres_per_deg.y(), 1e-3 * std::abs(linear.u[2]));
}

TEST(GriddedCurrentFieldTest, InterpolatesTimeAndDepthLinearlyAndClampsDepth) {
  const LinearField linear;
  const GriddedCurrentField field = MakeField(MakeLinearData(linear));
  const LonLat ll{-125.3, 47.45};
  const Vec2 p = kFrame.ToLocal(ll);
  for (double t : {kT0, kT0 + 1800.0, kT0 + 3600.0, kT0 + 7000.0, kT0 + 10800.0}) {
    for (double z : {0.0, 12.5, 50.0}) {
      const Vec2 expected = LocalVelocity(kFrame, ll, linear.At(ll.lon_deg, ll.lat_deg, z, t));
      EXPECT_NEAR(field.Velocity(p, z, t).x(), expected.x(), 1e-5) << t << " " << z;
      EXPECT_NEAR(field.Velocity(p, z, t).y(), expected.y(), 1e-5) << t << " " << z;
    }
    EXPECT_EQ(field.Velocity(p, 120.0, t), field.Velocity(p, 50.0, t));
    EXPECT_EQ(field.Velocity(p, -3.0, t), field.Velocity(p, 0.0, t));
  }
  // Outside the span or the grid: NaN (the caller validates against Span() and Domain()).
  EXPECT_TRUE(std::isnan(field.Velocity(p, 0.0, kT0 - 1.0).x()));
  EXPECT_TRUE(std::isnan(field.Velocity(p, 0.0, kT0 + 10801.0).y()));
  EXPECT_TRUE(std::isnan(field.Velocity(kFrame.ToLocal({-127.0, 47.5}), 0.0, kT0).x()));
  EXPECT_TRUE(std::isnan(field.VelocityAndGradient(Vec2(0.0, 1e6), 0.0, kT0).gradient.u_x));
  EXPECT_EQ(field.Span().begin, kT0);
  EXPECT_EQ(field.Span().end, kT0 + 10800.0);
}

TEST(GriddedCurrentFieldTest, DomainBoundsTheGridAndItsInteriorHasData) {
  const auto data = MakeLinearData({});
  const GriddedCurrentField field = MakeField(data);
  const Box domain = field.Domain();
  for (double lon : data->lon_deg) {
    for (double lat : data->lat_deg) {
      const Vec2 p = kFrame.ToLocal({lon, lat});
      EXPECT_TRUE(domain.Contains(p)) << p.transpose();
      EXPECT_TRUE(field.IsWater(p, 0.0));
    }
  }
  // Every point strictly inside the grid has data; every point off it has none.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> lon(-126.0, -124.0);
  std::uniform_real_distribution<double> lat(47.0, 48.0);
  for (int s = 0; s < 500; ++s) {
    const LonLat ll{lon(rng), lat(rng)};
    EXPECT_FALSE(std::isnan(field.Velocity(kFrame.ToLocal(ll), 0.0, kT0).x()));
    const LonLat off{ll.lon_deg + 2.05, ll.lat_deg};
    EXPECT_TRUE(std::isnan(field.Velocity(kFrame.ToLocal(off), 0.0, kT0).x()));
    EXPECT_FALSE(field.IsWater(kFrame.ToLocal(off), 0.0));
  }
}

// The coast: node (k 0, j 1, i 1) is land. In each of the four cells around it the value is the
// bilinear average renormalised over the three water corners.
TEST(GriddedCurrentFieldTest, LandCornersGetNoWeight) {
  const LinearField linear;
  auto data = MakeLinearData(linear);
  MakeLand(*data, 0, 1, 1);
  const GriddedCurrentField field = MakeField(data);
  const double t = kT0 + 3600.0;  // a time step: no time interpolation
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.01, 0.99);
  for (std::size_t cj : {0U, 1U}) {
    for (std::size_t ci : {0U, 1U}) {
      for (int s = 0; s < 50; ++s) {
        const double fx = unit(rng);
        const double fy = unit(rng);
        const double lon = data->lon_deg[ci] + fx * (data->lon_deg[ci + 1] - data->lon_deg[ci]);
        const double lat = data->lat_deg[cj] + fy * (data->lat_deg[cj + 1] - data->lat_deg[cj]);
        double sum_w = 0.0;
        double sum_u = 0.0;
        double min_u = 1e9;
        double max_u = -1e9;
        for (std::size_t c = 0; c < 4; ++c) {
          const std::size_t i = ci + (c & 1U);
          const std::size_t j = cj + (c >> 1U);
          if (!data->IsWater(0, j, i)) continue;
          const double w = ((c & 1U) != 0 ? fx : 1.0 - fx) * ((c >> 1U) != 0 ? fy : 1.0 - fy);
          const double u = data->u_mps[data->Index(1, 0, j, i)];
          sum_w += w;
          sum_u += w * u;
          min_u = std::min(min_u, u);
          max_u = std::max(max_u, u);
        }
        // Only the east component: compare in east/north by undoing the frame's rotation.
        const Vec2 got = field.Velocity(kFrame.ToLocal({lon, lat}), 0.0, t);
        const Vec2 unit_east = LocalVelocity(kFrame, {lon, lat}, Vec2(1.0, 0.0));
        const Vec2 unit_north = LocalVelocity(kFrame, {lon, lat}, Vec2(0.0, 1.0));
        Eigen::Matrix2d to_local;
        to_local << unit_east, unit_north;
        const Vec2 east_north = to_local.inverse() * got;
        // The lattice's ~0.1 m position error times the renormalised form's steeper slope.
        EXPECT_NEAR(east_north.x(), sum_u / sum_w, 1e-5);
        EXPECT_GE(east_north.x(), min_u - 1e-5);
        EXPECT_LE(east_north.x(), max_u + 1e-5);
      }
    }
  }
}

TEST(GriddedCurrentFieldTest, ConstantCurrentIsNotPulledTowardZeroByLand) {
  LinearField constant;
  constant.u = {0.4, 0.0, 0.0, 0.0, 0.0};
  constant.v = {-0.3, 0.0, 0.0, 0.0, 0.0};
  auto data = MakeLinearData(constant);
  MakeLand(*data, 0, 1, 1);
  MakeLand(*data, 0, 1, 2);
  const GriddedCurrentField field = MakeField(data);
  // In every cell next to the land nodes, at a node-free point, the value stays (0.4, -0.3) and
  // the gradient stays 0.
  for (double lon : {-125.9, -125.3, -124.7}) {
    for (double lat : {47.1, 47.5}) {
      const CurrentSample s = field.VelocityAndGradient(kFrame.ToLocal({lon, lat}), 0.0, kT0);
      const Vec2 expected = LocalVelocity(kFrame, {lon, lat}, Vec2(0.4, -0.3));
      EXPECT_NEAR(s.velocity.x(), expected.x(), 5e-7) << lon << " " << lat;
      EXPECT_NEAR(s.velocity.y(), expected.y(), 5e-7) << lon << " " << lat;
      // What remains is the turn of the local axes against east/north (meridian convergence,
      // tan(lat) / R = 1.7e-7 per metre, times 0.5 m/s): the same as differencing the velocity.
      const VelocityGradient numeric =
          NumericGradient(field, kFrame.ToLocal({lon, lat}), 0.0, kT0, 1.0);
      EXPECT_NEAR(s.gradient.u_x, numeric.u_x, 1e-11);
      EXPECT_NEAR(s.gradient.u_y, numeric.u_y, 1e-11);
      EXPECT_NEAR(s.gradient.v_x, numeric.v_x, 1e-11);
      EXPECT_NEAR(s.gradient.v_y, numeric.v_y, 1e-11);
      EXPECT_LT(std::abs(s.gradient.u_y), 2e-7);
    }
  }
  EXPECT_FALSE(field.IsWater(kFrame.ToLocal({-125.6, 47.3}), 0.0));
  EXPECT_FALSE(field.IsWater(kFrame.ToLocal({-125.55, 47.32}), 10.0));  // nearest level is 0
  EXPECT_TRUE(
      field.IsWater(kFrame.ToLocal({-125.55, 47.32}), 40.0));  // nearest level is 50, all water
  EXPECT_TRUE(field.IsWater(kFrame.ToLocal({-125.9, 47.1}), 0.0));
  EXPECT_FALSE(field.IsWater(kFrame.ToLocal({-127.0, 47.5}), 0.0));  // outside the grid
}

TEST(GriddedCurrentFieldTest, CellWithOnlyLandCornersIsNaN) {
  auto data = MakeLinearData({});
  for (std::size_t j = 1; j < 3; ++j) {
    for (std::size_t i = 2; i < 4; ++i) MakeLand(*data, 0, j, i);
  }
  const GriddedCurrentField field = MakeField(data);
  const Vec2 p = kFrame.ToLocal({-124.8, 47.5});
  EXPECT_TRUE(std::isnan(field.Velocity(p, 0.0, kT0).x()));
  EXPECT_TRUE(std::isnan(field.VelocityAndGradient(p, 0.0, kT0).gradient.v_y));
  EXPECT_FALSE(std::isnan(field.Velocity(p, 50.0, kT0).x()));  // water at 50 m
  // Between the land surface and the water at 50 m: still land (a dry upper level is not filled
  // from below).
  EXPECT_TRUE(std::isnan(field.Velocity(p, 20.0, kT0).x()));
}

TEST(GriddedCurrentFieldTest, DryLevelHandsItsWeightToTheWaterLevel) {
  const LinearField linear;
  auto data = MakeLinearData(linear);
  for (std::size_t j = 0; j < 2; ++j) {
    for (std::size_t i = 0; i < 2; ++i) MakeLand(*data, 1, j, i);  // below the sea floor
  }
  const GriddedCurrentField field = MakeField(data);
  const Vec2 p = kFrame.ToLocal({-125.8, 47.1});
  EXPECT_EQ(field.Velocity(p, 30.0, kT0), field.Velocity(p, 0.0, kT0));
  EXPECT_EQ(field.Velocity(p, 50.0, kT0), field.Velocity(p, 0.0, kT0));
}

TEST(GriddedCurrentFieldTest, SpeedBoundIsAtLeastEverySampledSpeed) {
  const LinearField linear;
  auto data = MakeLinearData(linear);
  MakeLand(*data, 0, 2, 3);
  const GriddedCurrentField field = MakeField(data);
  const Box area{Vec2(-40e3, -30e3), Vec2(20e3, 25e3)};
  const TimeWindow window{kT0 + 1000.0, kT0 + 5000.0};
  const double bound = field.SpeedBound(area, window);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(area.min.x(), area.max.x());
  std::uniform_real_distribution<double> y(area.min.y(), area.max.y());
  std::uniform_real_distribution<double> z(0.0, 50.0);
  std::uniform_real_distribution<double> t(window.begin, window.end);
  double max_sampled = 0.0;
  for (int s = 0; s < 20000; ++s) {
    const Vec2 uv = field.Velocity(Vec2(x(rng), y(rng)), z(rng), t(rng));
    if (!std::isnan(uv.x())) max_sampled = std::max(max_sampled, uv.norm());
  }
  std::cout << "synthetic SpeedBound " << bound << " m/s, max sampled " << max_sampled << "\n";
  EXPECT_GE(bound, max_sampled);
  EXPECT_GT(max_sampled, 0.0);
  // Not the global maximum of the whole forecast, which lies at a far corner at the last step.
  const double global = field.SpeedBound(field.Domain(), field.Span());
  EXPECT_GE(global, bound);
}

// The real RTOFS file (34 x 38, 1/12 degree, 64 x 3 h, surface).
class GriddedCurrentFieldRtofsTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string path = kOceanDir + "wa_RTOFS_global.nc";
    if (!std::filesystem::exists(path)) return;
    Result<ForecastData> data = ReadForecast(path);
    ASSERT_TRUE(data.ok()) << data.status().ToString();
    rtofs_data = std::make_shared<const ForecastData>(std::move(data).value());
    const LonLat centre{0.5 * (rtofs_data->lon_deg.front() + rtofs_data->lon_deg.back()),
                        0.5 * (rtofs_data->lat_deg.front() + rtofs_data->lat_deg.back())};
    rtofs_field =
        std::make_shared<const GriddedCurrentField>(MakeField(rtofs_data, LocalFrame(centre)));
  }
  static void TearDownTestSuite() {
    rtofs_field.reset();
    rtofs_data.reset();
  }
  void SetUp() override {
    if (rtofs_field == nullptr) {
      GTEST_SKIP() << "shared ocean data not found at " << kOceanDir << " (see DESIGN.md)";
    }
  }
  // Random points of the grid where all four corners are water, in the local frame.
  static std::vector<Vec2> WaterPoints(std::size_t count, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> lon(rtofs_data->lon_deg.front(),
                                               rtofs_data->lon_deg.back());
    std::uniform_real_distribution<double> lat(rtofs_data->lat_deg.front(),
                                               rtofs_data->lat_deg.back());
    std::vector<Vec2> points;
    points.reserve(count);
    while (points.size() < count) {
      const LonLat ll{lon(rng), lat(rng)};
      const Vec2 p = rtofs_field->frame().ToLocal(ll);
      if (!rtofs_field->IsWater(p, 0.0)) continue;
      points.push_back(p);
    }
    return points;
  }

  static inline std::shared_ptr<const ForecastData> rtofs_data;
  static inline std::shared_ptr<const GriddedCurrentField> rtofs_field;
};

TEST_F(GriddedCurrentFieldRtofsTest, ReturnsTheFileValueAtAGridNode) {
  const ForecastData& d = *rtofs_data;
  // The nodes checked against ncdump in netcdf_reader_test, then every 7th water node at step 10.
  std::vector<std::array<std::size_t, 3>> nodes = {{0, 0, 0}, {63, 13, 23}, {31, 20, 5}};
  for (std::size_t j = 0, count = 0; j < d.n_lat(); ++j) {
    for (std::size_t i = 0; i < d.n_lon(); ++i) {
      if (d.IsWater(0, j, i) && count++ % 7 == 0) nodes.push_back({10, j, i});
    }
  }
  ASSERT_GT(nodes.size(), 100U);
  for (const auto& [n, j, i] : nodes) {
    ASSERT_TRUE(d.IsWater(0, j, i));
    const LonLat ll{d.lon_deg[i], d.lat_deg[j]};
    const Vec2 p = rtofs_field->frame().ToLocal(ll);
    const Vec2 uv = rtofs_field->Velocity(p, 0.0, d.time_unix_s[n]);
    const Vec2 expected = LocalVelocity(
        rtofs_field->frame(), ll, Vec2(d.u_mps[d.Index(n, 0, j, i)], d.v_mps[d.Index(n, 0, j, i)]));
    EXPECT_NEAR(uv.x(), expected.x(), 2e-6) << n << " " << j << " " << i;
    EXPECT_NEAR(uv.y(), expected.y(), 2e-6) << n << " " << j << " " << i;
  }
}

TEST_F(GriddedCurrentFieldRtofsTest, MidTimeIsTheAverageOfTheTwoSteps) {
  const ForecastData& d = *rtofs_data;
  for (const Vec2& p : WaterPoints(200, 5)) {
    for (std::size_t n : {0U, 17U, 62U}) {
      const double t0 = d.time_unix_s[n];
      const double t1 = d.time_unix_s[n + 1];
      const Vec2 mid = rtofs_field->Velocity(p, 0.0, 0.5 * (t0 + t1));
      const Vec2 average =
          0.5 * (rtofs_field->Velocity(p, 0.0, t0) + rtofs_field->Velocity(p, 0.0, t1));
      EXPECT_NEAR(mid.x(), average.x(), 1e-12);
      EXPECT_NEAR(mid.y(), average.y(), 1e-12);
    }
  }
}

TEST_F(GriddedCurrentFieldRtofsTest, GradientMatchesFiniteDifferencesOfVelocity) {
  constexpr double kStepM = 0.5;  // cells are 6-9 km
  const double t = rtofs_data->time_unix_s[20] + 1234.0;
  double worst = 0.0;
  int checked = 0;
  for (const Vec2& p : WaterPoints(500, 9)) {
    const CurrentSample s = rtofs_field->VelocityAndGradient(p, 0.0, t);
    const Vec2 dx = (rtofs_field->Velocity(p + Vec2(kStepM, 0.0), 0.0, t) -
                     rtofs_field->Velocity(p - Vec2(kStepM, 0.0), 0.0, t)) /
                    (2.0 * kStepM);
    const Vec2 dy = (rtofs_field->Velocity(p + Vec2(0.0, kStepM), 0.0, t) -
                     rtofs_field->Velocity(p - Vec2(0.0, kStepM), 0.0, t)) /
                    (2.0 * kStepM);
    if (std::isnan(dx.x() + dx.y() + dy.x() + dy.y())) continue;
    const std::array<double, 4> analytic = {s.gradient.u_x, s.gradient.u_y, s.gradient.v_x,
                                            s.gradient.v_y};
    const std::array<double, 4> numeric = {dx.x(), dy.x(), dx.y(), dy.y()};
    double scale = 0.0;
    for (double g : analytic) scale = std::max(scale, std::abs(g));
    if (scale == 0.0) continue;
    double error = 0.0;
    for (std::size_t c = 0; c < 4; ++c) error = std::max(error, std::abs(analytic[c] - numeric[c]));
    // A step across a cell edge sees the kink of the bilinear form: skip those few.
    if (error > 0.1 * scale) continue;
    worst = std::max(worst, error / scale);
    ++checked;
  }
  std::cout << checked << " points, worst gradient error vs central differences " << worst
            << " (relative to the largest component)\n";
  EXPECT_GT(checked, 450);
  EXPECT_LT(worst, 1e-3);
}

TEST_F(GriddedCurrentFieldRtofsTest, SpeedBoundIsAtLeastEverySampledSpeed) {
  const Box domain = rtofs_field->Domain();
  const Vec2 size = domain.max - domain.min;
  const Box area{domain.min + 0.2 * size, domain.min + 0.6 * size};
  const TimeWindow window{rtofs_data->time_unix_s[5] + 100.0, rtofs_data->time_unix_s[12] - 100.0};
  const double bound = rtofs_field->SpeedBound(area, window);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> x(area.min.x(), area.max.x());
  std::uniform_real_distribution<double> y(area.min.y(), area.max.y());
  std::uniform_real_distribution<double> t(window.begin, window.end);
  double max_sampled = 0.0;
  for (int s = 0; s < 20000; ++s) {
    const Vec2 uv = rtofs_field->Velocity(Vec2(x(rng), y(rng)), 0.0, t(rng));
    if (!std::isnan(uv.x())) max_sampled = std::max(max_sampled, uv.norm());
  }
  std::cout << "RTOFS SpeedBound " << bound << " m/s, max sampled " << max_sampled << "\n";
  EXPECT_GE(bound, max_sampled);
  EXPECT_LT(bound, 2.0 * max_sampled);
}

}  // namespace
}  // namespace zermelo::core
