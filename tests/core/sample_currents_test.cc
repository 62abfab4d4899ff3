#include "core/mission/sample_currents.h"

#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/forecast/load_forecast.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

TEST(SampleCurrentsTest, AnalyticFieldAnswersItsOwnVelocity) {
  const auto jet = std::make_shared<MeanderingJet>();
  const AnalyticSource source{"jet", jet, nullptr};
  const std::vector<Vec2> points = {Vec2(1.2, -2.0), Vec2(5.0, 0.3), Vec2(11.0, 0.0)};
  const Result<std::vector<CurrentAtPoint>> samples = SampleCurrents(source, points, 3.5, 0.0);
  ASSERT_TRUE(samples.ok()) << samples.status().ToString();
  ASSERT_EQ(samples->size(), 3U);
  for (std::size_t k = 0; k < 2; ++k) {
    const Vec2 expected = jet->Velocity(points[k], 0.0, 3.5);
    EXPECT_TRUE((*samples)[k].valid);
    EXPECT_DOUBLE_EQ((*samples)[k].east, expected.x());
    EXPECT_DOUBLE_EQ((*samples)[k].north, expected.y());
  }
  EXPECT_FALSE((*samples)[2].valid) << "x = 11 is outside the jet's domain";
}

TEST(SampleCurrentsTest, RejectsNonFinitePointsNamingThem) {
  const AnalyticSource source{"jet", std::make_shared<MeanderingJet>(), nullptr};
  const Result<std::vector<CurrentAtPoint>> samples =
      SampleCurrents(source, {Vec2(1, 1), Vec2(std::nan(""), 0)}, 0.0, 0.0);
  ASSERT_FALSE(samples.ok());
  EXPECT_EQ(samples.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(samples.status().message().find("points[1]"), std::string::npos);
}

// At a grid node and a time step the bilinear interpolant is the node's value, so sampling there
// must give back the file's own east and north components (after the local-axes round trip).
TEST(SampleCurrentsTest, ForecastNodeGivesTheFilesEastNorthVelocity) {
  const std::string path = test_util::kOceanDir + "wa_RTOFS_global.nc";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
  const Result<ForecastGrid> grid = LoadForecast(path);
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  const auto& data = *std::get<std::shared_ptr<const ForecastData>>(*grid);
  const ForecastSource source{"wa_RTOFS_global", *grid, {}};
  std::vector<Vec2> points;
  std::vector<std::pair<std::size_t, std::size_t>> nodes;
  for (std::size_t j = 2; j + 2 < data.n_lat(); j += 5) {
    for (std::size_t i = 2; i + 2 < data.n_lon(); i += 5) {
      if (!data.IsWater(0, j, i)) continue;
      points.emplace_back(data.lon_deg[i], data.lat_deg[j]);
      nodes.emplace_back(j, i);
    }
  }
  ASSERT_GT(points.size(), 10U);
  const std::size_t t = 1;
  const Result<std::vector<CurrentAtPoint>> samples =
      SampleCurrents(source, points, data.time_unix_s[t], 0.0);
  ASSERT_TRUE(samples.ok()) << samples.status().ToString();
  int compared = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto [j, i] = nodes[k];
    const std::size_t index = data.Index(t, 0, j, i);
    if (!(*samples)[k].valid) continue;  // a water node next to land may sample as land
    EXPECT_NEAR((*samples)[k].east, data.u_mps[index], 1e-4) << "node " << i << ", " << j;
    EXPECT_NEAR((*samples)[k].north, data.v_mps[index], 1e-4) << "node " << i << ", " << j;
    ++compared;
  }
  EXPECT_GT(compared, static_cast<int>(points.size()) / 2);
}

}  // namespace
}  // namespace zermelo::core
