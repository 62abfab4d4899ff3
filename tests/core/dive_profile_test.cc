#include "core/forecast/dive_profile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/forecast/netcdf_reader.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

// Float32 storage of O(1) values.
constexpr double kFloatTolerance = 1e-6;
constexpr std::size_t kNLon = 3;
constexpr std::size_t kNLat = 2;
constexpr std::size_t kNTime = 2;
const std::vector<double> kLevels = {0.0, 50.0, 100.0, 200.0, 400.0};

// A velocity as a function of time index, depth and column (j * kNLon + i).
using Profile = std::function<double(std::size_t t, double z_m, std::size_t column)>;
// The deepest water level of a column, or nullopt for land.
using DeepestWater = std::function<std::optional<std::size_t>(std::size_t column)>;

// kNLon x kNLat x kNTime forecast on `levels`, sampled from u and v; NaN below each column's
// deepest water level, as the readers leave it.
ForecastData MakeForecast(
    const std::vector<double>& levels, const Profile& u, const Profile& v,
    const DeepestWater& deepest = [](std::size_t /*column*/) -> std::optional<std::size_t> {
      return std::numeric_limits<std::size_t>::max();
    }) {
  ForecastData data;
  data.path = "in-memory";
  data.u_variable = "uo";
  data.v_variable = "vo";
  data.lon_deg = {-5.0, -4.0, -3.0};
  data.lat_deg = {45.0, 46.0};
  data.depth_m = levels;
  data.time_unix_s = {0.0, 3600.0};
  const std::size_t cells = kNLon * kNLat;
  data.water_mask.assign(levels.size() * cells, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  data.u_mps.assign(kNTime * levels.size() * cells, nan);
  data.v_mps.assign(kNTime * levels.size() * cells, nan);
  for (std::size_t c = 0; c < cells; ++c) {
    const std::optional<std::size_t> floor = deepest(c);
    for (std::size_t k = 0; k < levels.size(); ++k) {
      if (!floor.has_value() || k > *floor) continue;
      data.water_mask[k * cells + c] = 1;
      for (std::size_t t = 0; t < kNTime; ++t) {
        data.u_mps[(t * levels.size() + k) * cells + c] = static_cast<float>(u(t, levels[k], c));
        data.v_mps[(t * levels.size() + k) * cells + c] = static_cast<float>(v(t, levels[k], c));
      }
    }
  }
  return data;
}

// u = a + b z and v = c + d z, with a and c varying by column and time.
double LinearU(std::size_t t, double z, std::size_t column) {
  return 0.3 + (0.1 * static_cast<double>(column)) - (0.05 * static_cast<double>(t)) - (0.001 * z);
}
double LinearV(std::size_t t, double z, std::size_t column) {
  return -0.2 + (0.02 * static_cast<double>(column)) + (0.1 * static_cast<double>(t)) +
         (0.0005 * z);
}
// Closed form: the mean of a + b z over [z1, z2] is a + b (z1 + z2) / 2.
double LinearMean(const Profile& f, std::size_t t, std::size_t column, double z1, double z2) {
  return f(t, 0.5 * (z1 + z2), column);
}

constexpr double kDecayM = 100.0;
double ExpU(std::size_t /*t*/, double z, std::size_t /*column*/) {
  return std::exp(-z / kDecayM);
}
double Zero(std::size_t /*t*/, double /*z*/, std::size_t /*column*/) {
  return 0.0;
}

float U(const ForecastData& data, std::size_t t, std::size_t column) {
  return data.u_mps[data.Index(t, 0, column / kNLon, column % kNLon)];
}
float V(const ForecastData& data, std::size_t t, std::size_t column) {
  return data.v_mps[data.Index(t, 0, column / kNLon, column % kNLon)];
}

TEST(DiveProfileTest, DefaultsSuitASlocumAndValidate) {
  const DiveProfile profile;
  EXPECT_DOUBLE_EQ(profile.climb_to_m, 0.0);
  EXPECT_DOUBLE_EQ(profile.dive_to_m, 200.0);
  EXPECT_DOUBLE_EQ(profile.vertical_speed_mps, 0.2);
  EXPECT_TRUE(profile.Validate().ok());
  EXPECT_DOUBLE_EQ(profile.YoDurationS(), 2000.0);  // 200 m down and up at 0.2 m/s
}

TEST(DiveProfileTest, ValidationErrorsNameTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    DiveProfile profile;
    std::string field;
  };
  const std::vector<Case> cases = {
      {{.climb_to_m = -1.0}, "climb_to_m"},
      {{.climb_to_m = nan}, "climb_to_m"},
      {{.climb_to_m = inf, .dive_to_m = inf}, "climb_to_m"},
      {{.climb_to_m = 50.0, .dive_to_m = 40.0}, "dive_to_m"},
      {{.dive_to_m = nan}, "dive_to_m"},
      {{.dive_to_m = inf}, "dive_to_m"},
      {{.vertical_speed_mps = 0.0}, "vertical_speed_mps"},
      {{.vertical_speed_mps = -0.2}, "vertical_speed_mps"},
      {{.vertical_speed_mps = nan}, "vertical_speed_mps"},
      {{.vertical_speed_mps = inf}, "vertical_speed_mps"},
  };
  const ForecastData data = MakeForecast(kLevels, LinearU, LinearV);
  for (const Case& c : cases) {
    const Status status = c.profile.Validate();
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << c.field;
    EXPECT_NE(status.message().find(c.field), std::string::npos) << status.message();
    const Result<ForecastData> averaged = AverageOverDiveBand(data, c.profile);
    ASSERT_FALSE(averaged.ok()) << c.field;
    EXPECT_NE(averaged.status().message().find(c.field), std::string::npos);
  }
  // A zero-thickness band (constant-depth flight) is allowed.
  EXPECT_TRUE((DiveProfile{.climb_to_m = 75.0, .dive_to_m = 75.0}).Validate().ok());
}

TEST(DiveProfileTest, RejectsArraysThatDoNotMatchTheAxes) {
  ForecastData data = MakeForecast(kLevels, LinearU, LinearV);
  data.v_mps.pop_back();
  EXPECT_EQ(AverageOverDiveBand(data, {}).status().code(), StatusCode::kInvalidArgument);
  data = MakeForecast(kLevels, LinearU, LinearV);
  data.depth_m = {0.0, 50.0, 50.0, 200.0, 400.0};
  EXPECT_EQ(AverageOverDiveBand(data, {}).status().code(), StatusCode::kInvalidArgument);
}

TEST(DiveProfileTest, LinearProfileGivesTheMidBandValue) {
  const ForecastData data = MakeForecast(kLevels, LinearU, LinearV);
  // The default band (levels at both ends) and one with interpolated ends.
  for (const DiveProfile& profile :
       {DiveProfile{}, DiveProfile{.climb_to_m = 30.0, .dive_to_m = 170.0},
        DiveProfile{.climb_to_m = 10.0, .dive_to_m = 390.0}}) {
    const Result<ForecastData> averaged = AverageOverDiveBand(data, profile);
    ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
    ASSERT_EQ(averaged->n_depth(), 1U);
    ASSERT_EQ(averaged->u_mps.size(), kNTime * kNLon * kNLat);
    for (std::size_t t = 0; t < kNTime; ++t) {
      for (std::size_t c = 0; c < kNLon * kNLat; ++c) {
        EXPECT_TRUE(averaged->IsWater(0, c / kNLon, c % kNLon));
        EXPECT_NEAR(U(*averaged, t, c),
                    LinearMean(LinearU, t, c, profile.climb_to_m, profile.dive_to_m),
                    kFloatTolerance);
        EXPECT_NEAR(V(*averaged, t, c),
                    LinearMean(LinearV, t, c, profile.climb_to_m, profile.dive_to_m),
                    kFloatTolerance);
      }
    }
  }
}

TEST(DiveProfileTest, ResultIsOneLevelWithTheInputsAxesAndNames) {
  const ForecastData data = MakeForecast(kLevels, LinearU, LinearV);
  const Result<ForecastData> averaged =
      AverageOverDiveBand(data, {.climb_to_m = 5.0, .dive_to_m = 150.0});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  EXPECT_EQ(averaged->depth_m, std::vector<double>{5.0});
  EXPECT_EQ(averaged->path, data.path);
  EXPECT_EQ(averaged->u_variable, "uo");
  EXPECT_EQ(averaged->v_variable, "vo");
  EXPECT_EQ(averaged->lon_deg, data.lon_deg);
  EXPECT_EQ(averaged->lat_deg, data.lat_deg);
  EXPECT_EQ(averaged->time_unix_s, data.time_unix_s);
  EXPECT_EQ(averaged->water_mask.size(), kNLon * kNLat);
  EXPECT_EQ(averaged->v_mps.size(), kNTime * kNLon * kNLat);
}

// Mean of the piecewise-linear interpolant of exp(-z / L) on kLevels, by hand: e0, e50, e100,
// e200 are the sampled values; each sub-interval is a trapezoid.
TEST(DiveProfileTest, ExpProfileGivesTheTrapezoidMeanOfItsInterpolant) {
  const ForecastData data = MakeForecast(kLevels, ExpU, Zero);
  const double e0 = 1.0;
  const double e50 = std::exp(-0.5);
  const double e100 = std::exp(-1.0);
  const double e200 = std::exp(-2.0);

  // [0, 200]: the band ends on levels.
  const Result<ForecastData> full = AverageOverDiveBand(data, {});
  ASSERT_TRUE(full.ok()) << full.status().ToString();
  const double full_mean =
      ((50.0 * (e0 + e50) / 2.0) + (50.0 * (e50 + e100) / 2.0) + (100.0 * (e100 + e200) / 2.0)) /
      200.0;
  EXPECT_NEAR(U(*full, 0, 0), full_mean, kFloatTolerance);
  EXPECT_NEAR(V(*full, 1, 4), 0.0, kFloatTolerance);

  // [25, 150]: both ends fall between levels, so their values are interpolated.
  const Result<ForecastData> inner =
      AverageOverDiveBand(data, {.climb_to_m = 25.0, .dive_to_m = 150.0});
  ASSERT_TRUE(inner.ok()) << inner.status().ToString();
  const double e25 = (e0 + e50) / 2.0;
  const double e150 = (e100 + e200) / 2.0;
  const double inner_mean =
      ((25.0 * (e25 + e50) / 2.0) + (50.0 * (e50 + e100) / 2.0) + (50.0 * (e100 + e150) / 2.0)) /
      125.0;
  EXPECT_NEAR(U(*inner, 1, 5), inner_mean, kFloatTolerance);

  // Against the continuous mean L (e^(-z1/L) - e^(-z2/L)) / (z2 - z1) over [0, 200]: the
  // trapezoid error on a sub-interval of width h is h^3 / 12 f''(xi) for some xi inside, and f'' =
  // e^(-z/L) / L^2 decreases with z, so the error of the mean lies between the sums taken with f''
  // at each interval's bottom and top. f is convex: the interpolant overestimates.
  const double continuous_mean = kDecayM * (1.0 - e200) / 200.0;
  const double error = U(*full, 0, 0) - continuous_mean;
  const std::vector<double> edges = {0.0, 50.0, 100.0, 200.0};
  double lower_bound = 0.0;
  double upper_bound = 0.0;
  for (std::size_t n = 0; n + 1 < edges.size(); ++n) {
    const double h = edges[n + 1] - edges[n];
    const double scale = h * h * h / 12.0 / (kDecayM * kDecayM) / 200.0;
    lower_bound += scale * std::exp(-edges[n + 1] / kDecayM);
    upper_bound += scale * std::exp(-edges[n] / kDecayM);
  }
  EXPECT_GT(error, lower_bound);
  EXPECT_LT(error, upper_bound);
  EXPECT_GT(error, 0.01);  // the levels are coarse for L = 100 m: a 3.7 % overestimate
}

TEST(DiveProfileTest, BandBetweenTwoLevelsIsTheInterpolantAtItsMiddle) {
  const ForecastData data = MakeForecast(kLevels, ExpU, LinearV);
  const Result<ForecastData> averaged =
      AverageOverDiveBand(data, {.climb_to_m = 60.0, .dive_to_m = 90.0});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  // Linear on [50, 100], so the mean over [60, 90] is the value at 75 m.
  const double e50 = std::exp(-0.5);
  const double e100 = std::exp(-1.0);
  EXPECT_NEAR(U(*averaged, 0, 2), e50 + (0.5 * (e100 - e50)), kFloatTolerance);
  EXPECT_NEAR(V(*averaged, 1, 2), LinearV(1, 75.0, 2), kFloatTolerance);
}

TEST(DiveProfileTest, ZeroThicknessBandIsTheInterpolatedValue) {
  const ForecastData data = MakeForecast(kLevels, ExpU, LinearV);
  const Result<ForecastData> averaged =
      AverageOverDiveBand(data, {.climb_to_m = 60.0, .dive_to_m = 60.0});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  const double e50 = std::exp(-0.5);
  const double e100 = std::exp(-1.0);
  EXPECT_NEAR(U(*averaged, 0, 3), e50 + (0.2 * (e100 - e50)), kFloatTolerance);
  EXPECT_NEAR(V(*averaged, 0, 3), LinearV(0, 60.0, 3), kFloatTolerance);
}

TEST(DiveProfileTest, ConstantAboveTheFirstLevel) {
  // Levels 10 and 20 m with u 1 and 3: over [0, 20] the mean is (10 * 1 + 10 * 2) / 20.
  const ForecastData data = MakeForecast(
      {10.0, 20.0}, [](std::size_t /*t*/, double z, std::size_t /*c*/) { return (z - 5.0) / 5.0; },
      Zero);
  const Result<ForecastData> averaged =
      AverageOverDiveBand(data, {.climb_to_m = 0.0, .dive_to_m = 20.0});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  EXPECT_NEAR(U(*averaged, 0, 0), 1.5, kFloatTolerance);
}

// Columns 0..5 reach levels 4 (400 m), 3, 2 (100 m), 1 (50 m), 0 (surface), and land.
std::optional<std::size_t> Staircase(std::size_t column) {
  if (column == 5) return std::nullopt;
  return 4 - column;
}

TEST(DiveProfileTest, ShallowColumnsTruncateTheBandAtTheirFloor) {
  const ForecastData data = MakeForecast(kLevels, LinearU, LinearV, Staircase);
  const Result<ForecastData> averaged = AverageOverDiveBand(data, {});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  const std::vector<double> band_bottom = {200.0, 200.0, 100.0, 50.0, 0.0};
  for (std::size_t c = 0; c < band_bottom.size(); ++c) {
    EXPECT_TRUE(averaged->IsWater(0, c / kNLon, c % kNLon)) << c;
    for (std::size_t t = 0; t < kNTime; ++t) {
      EXPECT_NEAR(U(*averaged, t, c), LinearMean(LinearU, t, c, 0.0, band_bottom[c]),
                  kFloatTolerance)
          << c;
      EXPECT_NEAR(V(*averaged, t, c), LinearMean(LinearV, t, c, 0.0, band_bottom[c]),
                  kFloatTolerance)
          << c;
    }
  }
  // The land column stays land.
  EXPECT_FALSE(averaged->IsWater(0, 1, 2));
  EXPECT_TRUE(std::isnan(U(*averaged, 0, 5)));
  EXPECT_TRUE(std::isnan(V(*averaged, 1, 5)));
}

// With bathymetry the glider turns floor_margin_m above the floor where that is above the band's
// bottom: the mean of the linear profile over [0, h - margin]. Columns: h 120 m (turns at 115),
// 300 m (the 200 m band is above it: unchanged), no value (the levels' floor), 3 m (shallower
// than the margin: land to the glider), 60 m with a 10 m margin (turns at 50).
TEST(DiveProfileTest, BathymetryTurnsTheGliderAboveTheFloor) {
  ForecastData data = MakeForecast(kLevels, LinearU, LinearV);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  data.floor_depth_m = {120.0F, 300.0F, nan, 3.0F, 60.0F, 400.0F};
  for (const double margin : {5.0, 10.0}) {
    DiveProfile profile;
    profile.floor_margin_m = margin;
    const Result<ForecastData> averaged = AverageOverDiveBand(data, profile);
    ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
    EXPECT_THAT(averaged->floor_depth_m,
                ::testing::Pointwise(::testing::NanSensitiveFloatEq(), data.floor_depth_m));
    const std::vector<double> bottom = {120.0 - margin, 200.0, 200.0, -1.0, 60.0 - margin, 200.0};
    for (std::size_t c = 0; c < bottom.size(); ++c) {
      SCOPED_TRACE("column " + std::to_string(c) + ", margin " + std::to_string(margin));
      if (bottom[c] < 0.0) {
        EXPECT_FALSE(averaged->IsWater(0, c / kNLon, c % kNLon));
        continue;
      }
      for (std::size_t t = 0; t < kNTime; ++t) {
        EXPECT_NEAR(U(*averaged, t, c), LinearMean(LinearU, t, c, 0.0, bottom[c]), kFloatTolerance);
        EXPECT_NEAR(V(*averaged, t, c), LinearMean(LinearV, t, c, 0.0, bottom[c]), kFloatTolerance);
      }
    }
  }
  EXPECT_THAT(DiveProfile{.floor_margin_m = -1.0}.Validate().message(),
              ::testing::HasSubstr("floor_margin_m"));
  EXPECT_THAT(DiveProfile{.floor_margin_m = 500.0}.Validate().message(),
              ::testing::HasSubstr("floor_margin_m"));
}

TEST(DiveProfileTest, BandBelowTheFloorIsLand) {
  const ForecastData data = MakeForecast(kLevels, LinearU, LinearV, Staircase);
  const Result<ForecastData> averaged =
      AverageOverDiveBand(data, {.climb_to_m = 150.0, .dive_to_m = 300.0});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  // Column 0 reaches 400 m, column 1 200 m (the band is cut to [150, 200]); the rest are too
  // shallow for a yo that starts at 150 m.
  EXPECT_NEAR(U(*averaged, 0, 0), LinearMean(LinearU, 0, 0, 150.0, 300.0), kFloatTolerance);
  EXPECT_NEAR(U(*averaged, 1, 1), LinearMean(LinearU, 1, 1, 150.0, 200.0), kFloatTolerance);
  for (std::size_t c = 2; c < kNLon * kNLat; ++c) {
    EXPECT_FALSE(averaged->IsWater(0, c / kNLon, c % kNLon)) << c;
    EXPECT_TRUE(std::isnan(U(*averaged, 0, c)));
    EXPECT_TRUE(std::isnan(V(*averaged, 1, c)));
  }
}

TEST(DiveProfileTest, WaterBelowLandIsIgnored) {
  // Column 0: water at 0 and 50 m, land at 100 m, water again below (a fill artefact).
  ForecastData data = MakeForecast(kLevels, LinearU, LinearV);
  const std::size_t cells = kNLon * kNLat;
  data.water_mask[2 * cells] = 0;
  for (std::size_t t = 0; t < kNTime; ++t) {
    data.u_mps[data.Index(t, 2, 0, 0)] = std::numeric_limits<float>::quiet_NaN();
    data.v_mps[data.Index(t, 2, 0, 0)] = std::numeric_limits<float>::quiet_NaN();
  }
  const Result<ForecastData> averaged = AverageOverDiveBand(data, {});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  EXPECT_NEAR(U(*averaged, 0, 0), LinearMean(LinearU, 0, 0, 0.0, 50.0), kFloatTolerance);
}

TEST(DiveProfileTest, SurfaceOnlyFileIsReturnedUnchanged) {
  const ForecastData data = MakeForecast({0.0}, LinearU, LinearV, [](std::size_t c) {
    return c == 1 ? std::nullopt : std::optional<std::size_t>(0);
  });
  const Result<ForecastData> averaged =
      AverageOverDiveBand(data, {.climb_to_m = 10.0, .dive_to_m = 200.0});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  EXPECT_EQ(averaged->depth_m, data.depth_m);
  EXPECT_EQ(averaged->water_mask, data.water_mask);
  ASSERT_EQ(averaged->u_mps.size(), data.u_mps.size());
  for (std::size_t n = 0; n < data.u_mps.size(); ++n) {
    if (std::isnan(data.u_mps[n])) {
      EXPECT_TRUE(std::isnan(averaged->u_mps[n]));
    } else {
      EXPECT_EQ(averaged->u_mps[n], data.u_mps[n]);
      EXPECT_EQ(averaged->v_mps[n], data.v_mps[n]);
    }
  }
}

TEST(DiveProfileTest, CurvilinearForecastIsAveragedTheSameWay) {
  const ForecastData regular = MakeForecast(kLevels, LinearU, LinearV, Staircase);
  CurvilinearForecastData data;
  data.path = "roms";
  data.u_variable = "u";
  data.v_variable = "v";
  data.n_x = kNLon;
  data.n_y = kNLat;
  data.lon_deg.assign(kNLon * kNLat, -4.0);
  data.lat_deg.assign(kNLon * kNLat, 45.0);
  data.depth_m = regular.depth_m;
  data.time_unix_s = regular.time_unix_s;
  data.u_mps = regular.u_mps;
  data.v_mps = regular.v_mps;
  data.water_mask = regular.water_mask;
  const DiveProfile profile = {.climb_to_m = 20.0, .dive_to_m = 300.0};
  const Result<CurvilinearForecastData> averaged = AverageOverDiveBand(data, profile);
  const Result<ForecastData> expected = AverageOverDiveBand(regular, profile);
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  ASSERT_TRUE(expected.ok()) << expected.status().ToString();
  EXPECT_EQ(averaged->n_x, kNLon);
  EXPECT_EQ(averaged->n_y, kNLat);
  EXPECT_EQ(averaged->path, "roms");
  EXPECT_EQ(averaged->lon_deg, data.lon_deg);
  EXPECT_EQ(averaged->depth_m, std::vector<double>{20.0});
  EXPECT_EQ(averaged->water_mask, expected->water_mask);
  EXPECT_NEAR(averaged->u_mps[averaged->Index(1, 0, 0, 1)], LinearMean(LinearU, 1, 1, 20.0, 200.0),
              kFloatTolerance);
  for (std::size_t n = 0; n < expected->u_mps.size(); ++n) {
    if (!std::isnan(expected->u_mps[n])) {
      EXPECT_EQ(averaged->u_mps[n], expected->u_mps[n]);
    }
  }
}

// Below the file's deepest level (400 m) a column with water there has no floor the file shows:
// the band goes on to dive_to_m with the current held at the 400 m value. A column whose floor is
// 100 m (land below) turns there. Closed forms for the linear profile: over [0, 400] the mean is
// the value at 200 m; held from 400 to 600 m it adds the 400 m value for the last third.
TEST(DiveProfileTest, BelowTheDeepestLevelTheCurrentIsHeldAtItsValue) {
  const ForecastData data =
      MakeForecast(kLevels, LinearU, LinearV, [](std::size_t column) -> std::optional<std::size_t> {
        return column == 1 ? 2 : kLevels.size() - 1;  // column 1: floor at 100 m
      });
  const Result<ForecastData> averaged =
      AverageOverDiveBand(data, DiveProfile{.climb_to_m = 0.0, .dive_to_m = 600.0});
  ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
  for (std::size_t t = 0; t < kNTime; ++t) {
    const double held_u =
        ((2.0 * LinearMean(LinearU, t, 0, 0.0, 400.0)) + LinearU(t, 400.0, 0)) / 3.0;
    const double held_v =
        ((2.0 * LinearMean(LinearV, t, 0, 0.0, 400.0)) + LinearV(t, 400.0, 0)) / 3.0;
    EXPECT_NEAR(U(*averaged, t, 0), held_u, kFloatTolerance) << t;
    EXPECT_NEAR(V(*averaged, t, 0), held_v, kFloatTolerance) << t;
    EXPECT_NEAR(U(*averaged, t, 1), LinearMean(LinearU, t, 1, 0.0, 100.0), kFloatTolerance) << t;
  }
  // A band wholly below the deepest level: the 400 m current; the 100 m column is land.
  const Result<ForecastData> deep =
      AverageOverDiveBand(data, DiveProfile{.climb_to_m = 500.0, .dive_to_m = 700.0});
  ASSERT_TRUE(deep.ok()) << deep.status().ToString();
  EXPECT_NEAR(U(*deep, 0, 0), LinearU(0, 400.0, 0), kFloatTolerance);
  EXPECT_TRUE(deep->IsWater(0, 0, 0));
  EXPECT_FALSE(deep->IsWater(0, 0, 1));
}

// The real CMEMS file: 22 z-levels, 0.49 to 92.3 m. The reference is an independent dense
// midpoint quadrature of the linear interpolant of the column the reader returns.
double InterpolantAt(const std::vector<double>& levels, const std::vector<double>& values,
                     double z) {
  if (z <= levels.front()) return values.front();
  if (z >= levels.back()) return values.back();
  const auto upper = std::upper_bound(levels.begin(), levels.end(), z);
  const auto k = static_cast<std::size_t>(upper - levels.begin());
  const double t = (z - levels[k - 1]) / (levels[k] - levels[k - 1]);
  return values[k - 1] + (t * (values[k] - values[k - 1]));
}

double QuadratureMean(const std::vector<double>& levels, const std::vector<double>& values,
                      double top, double bottom) {
  constexpr int kSteps = 200000;
  const double h = (bottom - top) / kSteps;
  double sum = 0.0;
  for (int n = 0; n < kSteps; ++n) sum += InterpolantAt(levels, values, top + ((n + 0.5) * h));
  return sum / kSteps;
}

TEST(DiveProfileTest, FrenchCoastColumnsMatchAQuadratureOfTheReadersValues) {
  const auto loaded = test_util::ReadOceanFile(
      "dataset_french_coast.nc", [](const std::string& path) { return ReadForecast(path); });
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const ForecastData& data = **loaded;
  ASSERT_EQ(data.n_depth(), 22U);
  // A full-depth column (water down to the last level, 92.3 m) and the first column whose floor
  // lies between 20 and 50 m, inside both bands below (the glider turns there).
  std::optional<std::size_t> deep_column;
  std::optional<std::size_t> shallow_column;
  std::vector<std::size_t> floor_of(data.n_lon() * data.n_lat(), 0);
  for (std::size_t j = 0; j < data.n_lat(); ++j) {
    for (std::size_t i = 0; i < data.n_lon(); ++i) {
      std::size_t levels = 0;
      while (levels < data.n_depth() && data.IsWater(levels, j, i)) ++levels;
      const std::size_t c = (j * data.n_lon()) + i;
      floor_of[c] = levels;
      if (levels == data.n_depth() && !deep_column) deep_column = c;
      if (levels > 0 && data.depth_m[levels - 1] > 20.0 && data.depth_m[levels - 1] < 50.0 &&
          !shallow_column) {
        shallow_column = c;
      }
    }
  }
  ASSERT_TRUE(deep_column.has_value());
  ASSERT_TRUE(shallow_column.has_value());

  // A band from 5 to 60 m, and the default one from the surface (above the first level, 0.49 m,
  // the current is constant) to 200 m: cut at the floor of the shallow column; the full-depth
  // column has no floor in the file, so its band goes on to 200 m, the current held below 92.3 m
  // (InterpolantAt holds the last value).
  for (const DiveProfile& profile :
       {DiveProfile{.climb_to_m = 5.0, .dive_to_m = 60.0}, DiveProfile{}}) {
    const Result<ForecastData> averaged = AverageOverDiveBand(data, profile);
    ASSERT_TRUE(averaged.ok()) << averaged.status().ToString();
    for (const std::size_t c : {*deep_column, *shallow_column}) {
      const std::size_t j = c / data.n_lon();
      const std::size_t i = c % data.n_lon();
      const std::vector<double> levels(
          data.depth_m.begin(), data.depth_m.begin() + static_cast<std::ptrdiff_t>(floor_of[c]));
      const double bottom = floor_of[c] == data.n_depth()
                                ? profile.dive_to_m
                                : std::min(profile.dive_to_m, levels.back());
      ASSERT_TRUE(averaged->IsWater(0, j, i));
      for (const std::size_t t : {std::size_t{0}, std::size_t{4}, std::size_t{8}}) {
        std::vector<double> u;
        std::vector<double> v;
        for (std::size_t k = 0; k < levels.size(); ++k) {
          u.push_back(data.u_mps[data.Index(t, k, j, i)]);
          v.push_back(data.v_mps[data.Index(t, k, j, i)]);
        }
        EXPECT_NEAR(averaged->u_mps[averaged->Index(t, 0, j, i)],
                    QuadratureMean(levels, u, profile.climb_to_m, bottom), 1e-6)
            << "column " << c << " t " << t;
        EXPECT_NEAR(averaged->v_mps[averaged->Index(t, 0, j, i)],
                    QuadratureMean(levels, v, profile.climb_to_m, bottom), 1e-6)
            << "column " << c << " t " << t;
      }
    }
  }
}

}  // namespace
}  // namespace zermelo::core
