#include "core/field/axis_interpolation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include <boost/math/interpolators/makima.hpp>
#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

// The Hermite (or linear) reconstruction of the series (axis values, y, slopes) at x, as a
// GriddedCurrentField does it: the stencil's value weights on y and slope weights on the slopes.
double Reconstruct(const InterpolationAxis& axis, AxisScheme scheme, const std::vector<double>& y,
                   const std::vector<double>& slopes, double x) {
  const AxisStencil s = axis.Stencil(x, scheme);
  double value = 0.0;
  for (int c = 0; c < s.count; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    value += s.value_weight[uc] * y[s.first + uc] + s.slope_weight[uc] * slopes[s.first + uc];
  }
  return value;
}

std::vector<double> Slopes(AxisScheme scheme, const std::vector<double>& x,
                           const std::vector<double>& y) {
  std::vector<double> slopes(x.size(), -1.0);
  NodeSlopes(scheme, x, y, slopes);
  return slopes;
}

// Query points inside every cell of x: at fractions 0.1, 0.35, 0.5, 0.8 and 0.97.
std::vector<double> InteriorPoints(const std::vector<double>& x) {
  std::vector<double> points;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    for (const double f : {0.1, 0.35, 0.5, 0.8, 0.97}) {
      points.push_back(x[i] + f * (x[i + 1] - x[i]));
    }
  }
  return points;
}

const std::vector<double> kNonUniform = {-2.0, -1.3, 0.0, 0.4, 1.9, 2.05, 4.0, 7.5};

TEST(AxisInterpolationTest, CubicReproducesAQuadraticOnANonUniformAxis) {
  const auto quadratic = [](double x) { return 0.7 - 1.3 * x + 0.45 * x * x; };
  const auto derivative = [](double x) { return -1.3 + 0.9 * x; };
  std::vector<double> y;
  y.reserve(kNonUniform.size());
  for (const double x : kNonUniform) y.push_back(quadratic(x));
  const std::vector<double> slopes = Slopes(AxisScheme::kCubic, kNonUniform, y);
  // The 3-point parabola is the quadratic itself, so every slope (ends included) is exact.
  for (std::size_t i = 0; i < kNonUniform.size(); ++i) {
    EXPECT_NEAR(slopes[i], derivative(kNonUniform[i]), 1e-12) << "node " << i;
  }
  const InterpolationAxis axis(kNonUniform);
  for (const double x : kNonUniform) {
    EXPECT_NEAR(Reconstruct(axis, AxisScheme::kCubic, y, slopes, x), quadratic(x), 1e-12) << x;
  }
  for (const double x : InteriorPoints(kNonUniform)) {
    EXPECT_NEAR(Reconstruct(axis, AxisScheme::kCubic, y, slopes, x), quadratic(x), 1e-12) << x;
  }
  // Linear does not reproduce it: the test above could fail.
  const std::vector<double> zero(kNonUniform.size(), 0.0);
  EXPECT_GT(std::abs(Reconstruct(axis, AxisScheme::kLinear, y, zero, 2.95) - quadratic(2.95)), 0.1);
}

TEST(AxisInterpolationTest, AkimaMatchesBoostMakimaAtNodesAndBetween) {
  // Irregular data with a step and a flat stretch, where makima differs from plain Akima and
  // from the cubic slopes.
  const std::vector<double> y = {0.3, 0.1, 0.1, 0.1, 0.9, 1.2, -0.4, 0.0};
  const boost::math::interpolators::makima<std::vector<double>> makima(
      std::vector<double>{kNonUniform}, std::vector<double>{y});
  const std::vector<double> slopes = Slopes(AxisScheme::kAkima, kNonUniform, y);
  for (std::size_t i = 0; i < kNonUniform.size(); ++i) {
    EXPECT_NEAR(slopes[i], makima.prime(kNonUniform[i]), 1e-12) << "node " << i;
  }
  // Makima stays flat where the data are flat (node 2 between two equal secants).
  EXPECT_NEAR(slopes[2], 0.0, 1e-15);
  const InterpolationAxis axis(kNonUniform);
  double worst = 0.0;
  for (const double x : InteriorPoints(kNonUniform)) {
    const double got = Reconstruct(axis, AxisScheme::kAkima, y, slopes, x);
    worst = std::max(worst, std::abs(got - makima(x)));
    EXPECT_NEAR(got, makima(x), 1e-12) << x;
  }
  EXPECT_LT(worst, 1e-12);
  // The cubic slopes differ from makima's on these data.
  const std::vector<double> cubic = Slopes(AxisScheme::kCubic, kNonUniform, y);
  EXPECT_GT(std::abs(cubic[4] - slopes[4]), 0.05);
}

TEST(AxisInterpolationTest, AkimaReproducesAStraightLine) {
  const auto line = [](double x) { return -0.25 + 0.6 * x; };
  std::vector<double> y;
  y.reserve(kNonUniform.size());
  for (const double x : kNonUniform) y.push_back(line(x));
  const std::vector<double> slopes = Slopes(AxisScheme::kAkima, kNonUniform, y);
  for (const double slope : slopes) EXPECT_NEAR(slope, 0.6, 1e-12);
  const InterpolationAxis axis(kNonUniform);
  for (const double x : InteriorPoints(kNonUniform)) {
    EXPECT_NEAR(Reconstruct(axis, AxisScheme::kAkima, y, slopes, x), line(x), 1e-12) << x;
  }
}

TEST(AxisInterpolationTest, EffectiveSchemeFallsBackForShortAxes) {
  EXPECT_EQ(EffectiveScheme(AxisScheme::kAkima, 5), AxisScheme::kAkima);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kAkima, 4), AxisScheme::kAkima);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kAkima, 3), AxisScheme::kCubic);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kAkima, 2), AxisScheme::kLinear);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kAkima, 1), AxisScheme::kNearest);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kCubic, 3), AxisScheme::kCubic);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kCubic, 2), AxisScheme::kLinear);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kCubic, 1), AxisScheme::kNearest);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kLinear, 2), AxisScheme::kLinear);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kLinear, 1), AxisScheme::kNearest);
  EXPECT_EQ(EffectiveScheme(AxisScheme::kNearest, 7), AxisScheme::kNearest);

  // Akima on 3 nodes computes the cubic slopes (the parabola through all three).
  const std::vector<double> x3 = {0.0, 1.0, 3.0};
  const std::vector<double> y3 = {1.0, 0.0, 4.0};
  const std::vector<double> akima3 = Slopes(AxisScheme::kAkima, x3, y3);
  const std::vector<double> cubic3 = Slopes(AxisScheme::kCubic, x3, y3);
  // y = 1 - 2 x + x^2 is the parabola through the three points: y' = -2 + 2 x.
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(akima3[i], cubic3[i]);
    EXPECT_NEAR(cubic3[i], -2.0 + 2.0 * x3[i], 1e-12);
  }
  // Cubic on 2 nodes: no slopes, and the stencil is linear.
  const std::vector<double> x2 = {0.0, 2.0};
  for (const double s : Slopes(AxisScheme::kCubic, x2, {1.0, 3.0})) EXPECT_EQ(s, 0.0);
  const AxisStencil two = InterpolationAxis(x2).Stencil(0.5, AxisScheme::kCubic);
  EXPECT_EQ(two.count, 2);
  EXPECT_DOUBLE_EQ(two.value_weight[0], 0.75);
  EXPECT_DOUBLE_EQ(two.value_weight[1], 0.25);
  EXPECT_EQ(two.slope_weight[0], 0.0);
  EXPECT_EQ(two.slope_weight[1], 0.0);
  // One node: the single value.
  const AxisStencil one = InterpolationAxis({5.0}).Stencil(9.0, AxisScheme::kAkima);
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.first, 0U);
  EXPECT_EQ(one.value_weight[0], 1.0);
}

TEST(AxisInterpolationTest, NearestPicksTheNearerNode) {
  const InterpolationAxis axis({0.0, 1.0, 3.0, 3.5});
  EXPECT_EQ(axis.Nearest(-4.0), 0U);
  EXPECT_EQ(axis.Nearest(0.49), 0U);
  EXPECT_EQ(axis.Nearest(0.51), 1U);
  EXPECT_EQ(axis.Nearest(1.99), 1U);
  EXPECT_EQ(axis.Nearest(2.01), 2U);
  EXPECT_EQ(axis.Nearest(3.2), 2U);
  EXPECT_EQ(axis.Nearest(3.3), 3U);
  EXPECT_EQ(axis.Nearest(10.0), 3U);
  for (const double x : {0.3, 1.2, 2.6, 3.4}) {
    const AxisStencil s = axis.Stencil(x, AxisScheme::kNearest);
    EXPECT_EQ(s.count, 1);
    EXPECT_EQ(s.first, axis.Nearest(x));
    EXPECT_EQ(s.value_weight[0], 1.0);
  }
}

TEST(AxisInterpolationTest, LocateFindsTheCellOnAVeryNonUniformAxis) {
  // The uniform first guess lands in the wrong cell; the correction loops must find the right one.
  const InterpolationAxis axis({0.0, 0.1, 0.2, 10.0});
  std::size_t i = 99;
  double f = -1.0;
  axis.Locate(5.0, i, f);
  EXPECT_EQ(i, 2U);
  EXPECT_NEAR(f, 4.8 / 9.8, 1e-15);
  axis.Locate(0.15, i, f);
  EXPECT_EQ(i, 1U);
  EXPECT_NEAR(f, 0.5, 1e-12);
  axis.Locate(std::nan(""), i, f);  // must not crash or leave the axis
  EXPECT_LT(i, 3U);
}

TEST(AxisInterpolationTest, StencilClampsOutsideTheAxis) {
  const InterpolationAxis axis(kNonUniform);
  for (const AxisScheme scheme : {AxisScheme::kLinear, AxisScheme::kCubic, AxisScheme::kAkima}) {
    const AxisStencil below = axis.Stencil(-100.0, scheme);
    EXPECT_EQ(below.first, 0U);
    EXPECT_DOUBLE_EQ(below.value_weight[0], 1.0);
    EXPECT_DOUBLE_EQ(below.value_weight[1], 0.0);
    EXPECT_DOUBLE_EQ(below.slope_weight[0], 0.0);
    EXPECT_DOUBLE_EQ(below.slope_weight[1], 0.0);
    const AxisStencil above = axis.Stencil(100.0, scheme);
    EXPECT_EQ(above.first, kNonUniform.size() - 2);
    EXPECT_DOUBLE_EQ(above.value_weight[0], 0.0);
    EXPECT_DOUBLE_EQ(above.value_weight[1], 1.0);
    EXPECT_DOUBLE_EQ(above.slope_weight[0], 0.0);
    EXPECT_DOUBLE_EQ(above.slope_weight[1], 0.0);
  }
  EXPECT_EQ(axis.Stencil(-100.0, AxisScheme::kNearest).first, 0U);
  EXPECT_EQ(axis.Stencil(100.0, AxisScheme::kNearest).first, kNonUniform.size() - 1);
}

TEST(AxisInterpolationTest, SchemeNamesRoundTrip) {
  for (const AxisScheme scheme :
       {AxisScheme::kNearest, AxisScheme::kLinear, AxisScheme::kCubic, AxisScheme::kAkima}) {
    const std::optional<AxisScheme> parsed = ParseAxisScheme(AxisSchemeName(scheme));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, scheme);
  }
  EXPECT_EQ(AxisSchemeName(AxisScheme::kAkima), "akima");
  EXPECT_FALSE(ParseAxisScheme("spline").has_value());
  EXPECT_FALSE(ParseAxisScheme("Akima").has_value());
  EXPECT_FALSE(ParseAxisScheme("").has_value());
}

}  // namespace
}  // namespace zermelo::core
