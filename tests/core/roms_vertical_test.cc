#include "core/forecast/roms_vertical.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

constexpr double kTolerance = 1e-12;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Two rho levels (bottom first, as ROMS stores them) on hc = 10 m; the hand computations below
// use h = 30 m.
RomsSigmaGrid TwoLevelGrid(int vtransform) {
  return {.vtransform = vtransform, .hc_m = 10.0, .s_rho = {-0.75, -0.25}, .cs_r = {-0.5, -0.1}};
}

TEST(RomsVerticalTest, Vtransform2AtRest) {
  // S = (hc s + h C) / (hc + h): (-7.5 - 15) / 40 = -0.5625 and (-2.5 - 3) / 40 = -0.1375;
  // z = h S with zeta = 0, so depth = 30 * 0.5625 and 30 * 0.1375.
  const std::vector<double> depth = RomsRhoDepths(TwoLevelGrid(2), 30.0, 0.0);
  ASSERT_EQ(depth.size(), 2U);
  EXPECT_NEAR(depth[0], 16.875, kTolerance);
  EXPECT_NEAR(depth[1], 4.125, kTolerance);
}

TEST(RomsVerticalTest, Vtransform2WithRaisedSurface) {
  // zeta = 1: z = 1 + (1 + 30) S, depth = zeta - z = 31 * -S: 31 * 0.5625 and 31 * 0.1375.
  const std::vector<double> depth = RomsRhoDepths(TwoLevelGrid(2), 30.0, 1.0);
  EXPECT_NEAR(depth[0], 17.4375, kTolerance);
  EXPECT_NEAR(depth[1], 4.2625, kTolerance);
}

TEST(RomsVerticalTest, Vtransform1AtRestAndWithRaisedSurface) {
  // S0 = hc (s - C) + h C: 10 * -0.25 + 30 * -0.5 = -17.5 and 10 * -0.15 + 30 * -0.1 = -4.5.
  const std::vector<double> at_rest = RomsRhoDepths(TwoLevelGrid(1), 30.0, 0.0);
  EXPECT_NEAR(at_rest[0], 17.5, kTolerance);
  EXPECT_NEAR(at_rest[1], 4.5, kTolerance);
  // zeta = 0.6: z = S0 + 0.6 (1 + S0 / 30), depth = zeta - z = -S0 (1 + 0.6 / 30) = -1.02 S0.
  const std::vector<double> raised = RomsRhoDepths(TwoLevelGrid(1), 30.0, 0.6);
  EXPECT_NEAR(raised[0], 17.85, kTolerance);
  EXPECT_NEAR(raised[1], 4.59, kTolerance);
}

TEST(RomsVerticalTest, EndPointsAreTheSurfaceAndTheSeaFloor) {
  // s = C = 0 is the free surface (depth 0) and s = C = -1 the sea floor (depth h + zeta).
  for (const int vtransform : {1, 2}) {
    const RomsSigmaGrid grid{
        .vtransform = vtransform, .hc_m = 20.0, .s_rho = {-1.0, 0.0}, .cs_r = {-1.0, 0.0}};
    const std::vector<double> depth = RomsRhoDepths(grid, 80.0, -0.4);
    EXPECT_NEAR(depth[0], 79.6, 1e-12) << "Vtransform " << vtransform;
    EXPECT_NEAR(depth[1], 0.0, 1e-12) << "Vtransform " << vtransform;
  }
}

TEST(RomsVerticalTest, NoBathymetryOrSurfaceIsLand) {
  for (const double h : {0.0, -5.0, kNaN}) {
    for (const double d : RomsRhoDepths(TwoLevelGrid(2), h, 0.0)) EXPECT_TRUE(std::isnan(d));
  }
  for (const double d : RomsRhoDepths(TwoLevelGrid(2), 30.0, kNaN)) EXPECT_TRUE(std::isnan(d));
}

TEST(RomsVerticalTest, ValidatesTheGrid) {
  EXPECT_TRUE(ValidateRomsSigmaGrid(TwoLevelGrid(1)).ok());
  EXPECT_TRUE(ValidateRomsSigmaGrid(TwoLevelGrid(2)).ok());
  const Status vt4 = ValidateRomsSigmaGrid(TwoLevelGrid(4));
  EXPECT_EQ(vt4.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(vt4.message().find("Vtransform 4"), std::string::npos) << vt4.ToString();
  RomsSigmaGrid mismatched = TwoLevelGrid(2);
  mismatched.cs_r.pop_back();
  EXPECT_EQ(ValidateRomsSigmaGrid(mismatched).code(), StatusCode::kInvalidArgument);
  RomsSigmaGrid out_of_range = TwoLevelGrid(2);
  out_of_range.s_rho[0] = -1.5;
  EXPECT_EQ(ValidateRomsSigmaGrid(out_of_range).code(), StatusCode::kInvalidArgument);
  RomsSigmaGrid negative_hc = TwoLevelGrid(2);
  negative_hc.hc_m = -1.0;
  EXPECT_EQ(ValidateRomsSigmaGrid(negative_hc).code(), StatusCode::kInvalidArgument);
}

// The Vtransform 1 column at rest: levels at 17.5 m (value 1) and 4.5 m (value 2), bottom first.
TEST(RomsVerticalTest, ResamplesLinearlyBetweenLevels) {
  const std::vector<double> depth = {17.5, 4.5};
  const std::vector<double> value = {1.0, 2.0};
  const std::vector<double> target = {4.5, 10.0, 17.5, 11.0};
  const std::vector<double> out = ResampleColumn(depth, value, 30.0, target);
  EXPECT_NEAR(out[0], 2.0, kTolerance);
  EXPECT_NEAR(out[1], 2.0 - 5.5 / 13.0, kTolerance);  // 5.5 m of the 13 m between the levels
  EXPECT_NEAR(out[2], 1.0, kTolerance);
  EXPECT_NEAR(out[3], 2.0 - 6.5 / 13.0, kTolerance);  // half way
}

TEST(RomsVerticalTest, AboveTheTopLevelTakesTheTopValue) {
  const std::vector<double> depth = {17.5, 4.5};
  const std::vector<double> value = {1.0, 2.0};
  const std::vector<double> target = {0.0, 3.0};
  const std::vector<double> out = ResampleColumn(depth, value, 30.0, target);
  EXPECT_DOUBLE_EQ(out[0], 2.0);
  EXPECT_DOUBLE_EQ(out[1], 2.0);
}

TEST(RomsVerticalTest, BelowTheDeepestLevelOrTheSeaFloorIsLand) {
  const std::vector<double> depth = {17.5, 4.5};
  const std::vector<double> value = {1.0, 2.0};
  // Within the tolerance (1 m) below the deepest level: its value; beyond it: land.
  const std::vector<double> target = {18.4, 18.6, 31.0};
  const std::vector<double> out = ResampleColumn(depth, value, 30.0, target);
  EXPECT_DOUBLE_EQ(out[0], 1.0);
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_TRUE(std::isnan(out[2]));
  // A sea floor at 18 m makes 18.4 m land even though it is within the tolerance.
  const std::vector<double> shallow = ResampleColumn(depth, value, 18.0, target);
  EXPECT_TRUE(std::isnan(shallow[0]));
}

TEST(RomsVerticalTest, AcceptsTopFirstLevelsAndPropagatesNaN) {
  const std::vector<double> depth = {4.5, 17.5};  // top first this time
  const std::vector<double> value = {kNaN, 1.0};
  const std::vector<double> target = {0.0, 10.0, 17.5};
  const std::vector<double> out = ResampleColumn(depth, value, 30.0, target);
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_DOUBLE_EQ(out[2], 1.0);
  const std::vector<double> no_depth = {kNaN, 17.5};
  const std::vector<double> values = {2.0, 1.0};
  for (const double v : ResampleColumn(no_depth, values, 30.0, target)) {
    EXPECT_TRUE(std::isnan(v));
  }
}

TEST(RomsVerticalTest, GliderLevelsStopAtTheDeepestSeaFloor) {
  EXPECT_EQ(GliderDepthLevels(319.3),
            (std::vector<double>{0, 5, 10, 20, 30, 50, 75, 100, 125, 150, 200, 250, 300}));
  EXPECT_EQ(GliderDepthLevels(300.0).back(), 300.0);
  EXPECT_EQ(GliderDepthLevels(-1.0), std::vector<double>{0.0});
  const std::vector<double> deep = GliderDepthLevels(2600.0);
  EXPECT_EQ(deep.size(), 21U);  // the 18 listed, then 1500, 2000, 2500
  EXPECT_EQ(deep.back(), 2500.0);
}

}  // namespace
}  // namespace zermelo::core
