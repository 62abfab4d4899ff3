#include "core/departure/travel_time_curve.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

std::vector<double> Times(int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = i;
  return t;
}

TEST(TravelTimeCurveTest, SplitsRunsAtExcludedSamples) {
  const std::vector<double> t = Times(8);
  const std::vector<std::optional<double>> y = {1.0,          2.0, std::nullopt, 3.0,
                                                std::nullopt, 4.0, 5.0,          6.0};
  const TravelTimeCurve curve(t, y);
  ASSERT_EQ(curve.runs().size(), 3U);
  EXPECT_EQ(curve.runs()[0].first, 0);
  EXPECT_EQ(curve.runs()[0].last, 1);
  EXPECT_EQ(curve.runs()[1].first, 3);
  EXPECT_EQ(curve.runs()[1].last, 3);
  EXPECT_EQ(curve.runs()[2].first, 5);
  EXPECT_EQ(curve.runs()[2].last, 7);
  // Nothing is interpolated across an excluded sample.
  EXPECT_FALSE(curve(1.5).has_value());
  EXPECT_FALSE(curve(4.5).has_value());
  EXPECT_DOUBLE_EQ(*curve(3.0), 3.0);
  for (const auto& [time, value] : curve.Plot(10)) {
    EXPECT_FALSE(time > 1.0 && time < 3.0) << time;
    EXPECT_FALSE(time > 3.0 && time < 5.0) << time;
  }
}

TEST(TravelTimeCurveTest, ShortRunsAreLinear) {
  const std::vector<double> t = {0.0, 1.0, 3.0};
  const std::vector<std::optional<double>> y = {4.0, 2.0, 6.0};
  const TravelTimeCurve curve(t, y);
  EXPECT_DOUBLE_EQ(*curve(0.5), 3.0);
  EXPECT_DOUBLE_EQ(*curve(2.0), 4.0);
  const std::vector<TravelTimeCurve::Minimum> minima = curve.LocalMinima(10);
  ASSERT_EQ(minima.size(), 1U);
  EXPECT_DOUBLE_EQ(minima[0].depart_time, 1.0);
  EXPECT_EQ(minima[0].nearest_sample, 1);
}

TEST(TravelTimeCurveTest, AkimaPassesThroughSamplesAndReproducesLines) {
  // Akima's slopes are exact on a straight line, so the curve is the line between samples too.
  const std::vector<double> t = Times(6);
  std::vector<std::optional<double>> y(t.size());
  std::transform(t.begin(), t.end(), y.begin(), [](double ti) { return 2.0 - 0.5 * ti; });
  const TravelTimeCurve curve(t, y);
  for (int i = 0; i <= 13; ++i) {
    const double x = 0.37 * i;
    EXPECT_NEAR(*curve(x), 2.0 - 0.5 * x, 1e-12) << x;
  }
}

TEST(TravelTimeCurveTest, FindsLocalMinimaLowestFirst) {
  // Two wells of cos(t) + 0.05 t: minima near pi and 3 pi, the first deeper.
  std::vector<double> t;
  std::vector<std::optional<double>> y;
  t.reserve(25);
  y.reserve(25);
  for (int i = 0; i <= 24; ++i) {
    const double ti = 0.5 * i;
    t.push_back(ti);
    y.emplace_back(std::cos(ti) + 0.05 * ti);
  }
  const TravelTimeCurve curve(t, y);
  const std::vector<TravelTimeCurve::Minimum> minima = curve.LocalMinima(50);
  ASSERT_GE(minima.size(), 2U);
  const double first = std::numbers::pi - std::asin(0.05);
  EXPECT_NEAR(minima[0].depart_time, first, 0.05);
  EXPECT_NEAR(minima[1].depart_time, first + 2.0 * std::numbers::pi, 0.05);
  EXPECT_LT(minima[0].travel_time, minima[1].travel_time);
}

}  // namespace
}  // namespace zermelo::core
