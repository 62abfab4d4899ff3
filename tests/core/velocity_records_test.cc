// VelocityRecords (the gridded field's node-major copy of a window of the forecast) and the two
// things built on it: a field over a mission area answers as the whole-file field does, and the
// axis's bin table finds the cell that holds the query on a strongly non-uniform axis.
#include "core/field/velocity_records.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "core/field/axis_interpolation.h"
#include "core/field/gridded_field.h"
#include "core/forecast/forecast_data.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {
namespace {

constexpr std::size_t kNx = 7;
constexpr std::size_t kNy = 5;

// A source of kNx x kNy nodes, 4 levels and 5 uneven time steps, with distinct values per node,
// level and step, a land node at every level and a column whose sea floor is above level 2.
struct Source {
  std::vector<double> depth_m = {0.0, 10.0, 30.0, 70.0};
  std::vector<double> time_s = {0.0, 3600.0, 10800.0, 14400.0, 25200.0};
  std::vector<float> u;
  std::vector<float> v;
  std::vector<std::uint8_t> mask;

  Source() {
    const std::size_t plane = kNx * kNy;
    mask.assign(plane * depth_m.size(), 1);
    for (std::size_t k = 0; k < depth_m.size(); ++k) mask[k * plane + 2 * kNx + 3] = 0;
    for (std::size_t k = 2; k < depth_m.size(); ++k) mask[k * plane + 1 * kNx + 4] = 0;
    for (std::size_t n = 0; n < time_s.size(); ++n) {
      for (std::size_t k = 0; k < depth_m.size(); ++k) {
        for (std::size_t cell = 0; cell < plane; ++cell) {
          const auto c = static_cast<double>(cell);
          const auto depth = static_cast<double>(k);
          const auto step = static_cast<double>(n);
          const bool water = mask[k * plane + cell] != 0;
          u.push_back(water ? static_cast<float>(0.01 * c + 0.1 * depth + std::sin(step)) : NAN);
          v.push_back(water ? static_cast<float>(-0.02 * c + depth * depth * 0.01 + 0.3 * step)
                            : NAN);
        }
      }
    }
  }
  VelocitySource View() const {
    return {kNx, kNy, &depth_m, &time_s, u.data(), v.data(), mask.data()};
  }
  std::size_t At(std::size_t n, std::size_t k, std::size_t x, std::size_t y) const {
    return ((n * depth_m.size() + k) * kNy + y) * kNx + x;
  }
  bool Water(std::size_t k, std::size_t x, std::size_t y) const {
    return mask[(k * kNy + y) * kNx + x] != 0;
  }
};

TEST(VelocityRecordsTest, HoldTheWindowNodeByNodeWithZerosOnLand) {
  const Source source;
  const GridWindow window{2, 1, 4, 3};
  const VelocityRecords records(source.View(), window, AxisScheme::kLinear, AxisScheme::kLinear);
  EXPECT_EQ(records.stride(), 2U);
  EXPECT_EQ(records.time_slope_at(), 0U);
  EXPECT_EQ(records.depth_slope_at(), 0U);
  std::size_t land = 0;
  for (std::size_t y = 0; y < window.n_y; ++y) {
    for (std::size_t x = 0; x < window.n_x; ++x) {
      for (std::size_t k = 0; k < source.depth_m.size(); ++k) {
        const bool water = source.Water(k, window.x0 + x, window.y0 + y);
        EXPECT_EQ(records.IsWater(k, x, y), water);
        land += water ? 0 : 1;
        for (std::size_t n = 0; n < source.time_s.size(); ++n) {
          const float* record = records.At(x, y, k, n);
          const std::size_t at = source.At(n, k, window.x0 + x, window.y0 + y);
          EXPECT_EQ(record[0], water ? source.u[at] : 0.0F) << x << " " << y << " " << k;
          EXPECT_EQ(record[1], water ? source.v[at] : 0.0F) << x << " " << y << " " << k;
        }
      }
    }
  }
  EXPECT_EQ(land, 4U + 2U);  // the land node at every level, the short column below level 1
  // Neighbours along x and y are node_stride and n_x * node_stride floats apart, the time steps
  // of one level stride floats.
  EXPECT_EQ(records.At(1, 0, 0, 0) - records.At(0, 0, 0, 0),
            static_cast<std::ptrdiff_t>(records.node_stride()));
  EXPECT_EQ(records.At(0, 1, 0, 0) - records.At(0, 0, 0, 0),
            static_cast<std::ptrdiff_t>(window.n_x * records.node_stride()));
  EXPECT_EQ(records.At(0, 0, 0, 1) - records.At(0, 0, 0, 0), 2);
}

TEST(VelocityRecordsTest, SlopesAreTheAxisSlopesOfEachNodesSeries) {
  const Source source;
  const GridWindow window{0, 0, kNx, kNy};
  const VelocityRecords records(source.View(), window, AxisScheme::kAkima, AxisScheme::kCubic);
  ASSERT_EQ(records.stride(), 6U);
  ASSERT_EQ(records.time_slope_at(), 2U);
  ASSERT_EQ(records.depth_slope_at(), 4U);
  const std::size_t n_time = source.time_s.size();
  const std::size_t n_depth = source.depth_m.size();
  std::vector<double> series;
  std::vector<double> slopes;
  for (std::size_t y = 0; y < kNy; ++y) {
    for (std::size_t x = 0; x < kNx; ++x) {
      for (std::size_t component = 0; component < 2; ++component) {
        const std::vector<float>& values = component == 0 ? source.u : source.v;
        // Time (cubic) per water level.
        for (std::size_t k = 0; k < n_depth; ++k) {
          if (!source.Water(k, x, y)) continue;
          series.resize(n_time);
          slopes.resize(n_time);
          for (std::size_t n = 0; n < n_time; ++n) series[n] = values[source.At(n, k, x, y)];
          NodeSlopes(AxisScheme::kCubic, source.time_s, series, slopes);
          for (std::size_t n = 0; n < n_time; ++n) {
            EXPECT_FLOAT_EQ(records.At(x, y, k, n)[2 + component], static_cast<float>(slopes[n]));
          }
        }
        // Depth (Akima) over the column's water run from the surface.
        std::size_t levels = 0;
        while (levels < n_depth && source.Water(levels, x, y)) ++levels;
        for (std::size_t n = 0; n < n_time; ++n) {
          if (levels == 2) {
            const double secant = (values[source.At(n, 1, x, y)] - values[source.At(n, 0, x, y)]) /
                                  (source.depth_m[1] - source.depth_m[0]);
            for (std::size_t k = 0; k < 2; ++k) {
              EXPECT_FLOAT_EQ(records.At(x, y, k, n)[4 + component], static_cast<float>(secant));
            }
            continue;
          }
          if (levels < 2) continue;
          series.resize(levels);
          slopes.resize(levels);
          for (std::size_t k = 0; k < levels; ++k) series[k] = values[source.At(n, k, x, y)];
          NodeSlopes(AxisScheme::kAkima, std::span(source.depth_m.data(), levels), series, slopes);
          for (std::size_t k = 0; k < levels; ++k) {
            EXPECT_FLOAT_EQ(records.At(x, y, k, n)[4 + component], static_cast<float>(slopes[k]));
          }
        }
      }
    }
  }
}

// A regular 0.05 degree grid of 60 x 50 nodes, smooth values, a block of land.
std::shared_ptr<ForecastData> SmoothGrid() {
  auto data = std::make_shared<ForecastData>();
  data->path = "synthetic";
  for (std::size_t i = 0; i < 60; ++i) {
    data->lon_deg.push_back(-10.0 + 0.05 * static_cast<double>(i));
  }
  for (std::size_t j = 0; j < 50; ++j) {
    data->lat_deg.push_back(45.0 + 0.05 * static_cast<double>(j));
  }
  data->depth_m = {0.0, 50.0, 200.0};
  data->time_unix_s = {0.0, 10800.0, 21600.0, 32400.0, 43200.0};
  const std::size_t cells = std::size_t{60} * 50 * 3;
  data->water_mask.assign(cells, 1);
  for (std::size_t n = 0; n < data->n_time(); ++n) {
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::size_t j = 0; j < 50; ++j) {
        for (std::size_t i = 0; i < 60; ++i) {
          const bool land = i >= 28 && i < 31 && j >= 20 && j < 24;
          if (land && n == 0) data->water_mask[data->MaskIndex(k, j, i)] = 0;
          const double x = 0.2 * static_cast<double>(i);
          const double y = 0.15 * static_cast<double>(j);
          const auto t = static_cast<double>(n);
          const auto level = static_cast<double>(k);
          data->u_mps.push_back(land ? NAN
                                     : static_cast<float>(0.3 * std::sin(x + t) - 0.001 * level));
          data->v_mps.push_back(land ? NAN
                                     : static_cast<float>(0.2 * std::cos(y - t) + 0.002 * level));
        }
      }
    }
  }
  return data;
}

TEST(VelocityRecordsTest, AFieldOverAMissionAreaAnswersAsTheWholeFileField) {
  const std::shared_ptr<const ForecastData> data = SmoothGrid();
  const LocalFrame frame({-8.5, 46.25});
  const Box area{Vec2(-40000.0, -30000.0), Vec2(40000.0, 30000.0)};
  for (const InterpolationOptions& options :
       {InterpolationOptions{},
        InterpolationOptions{SpaceScheme::kBicubic, AxisScheme::kAkima, AxisScheme::kAkima}}) {
    const Result<GriddedCurrentField> whole = GriddedCurrentField::Create(data, frame, options);
    const Result<GriddedCurrentField> mission =
        GriddedCurrentField::Create(data, frame, options, area);
    ASSERT_TRUE(whole.ok() && mission.ok());
    EXPECT_LT(mission->BytesHeld(), whole->BytesHeld() / 3);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> x(area.min.x(), area.max.x());
    std::uniform_real_distribution<double> y(area.min.y(), area.max.y());
    std::uniform_real_distribution<double> z(0.0, 200.0);
    std::uniform_real_distribution<double> t(0.0, 43200.0);
    double worst = 0.0;
    double worst_gradient = 0.0;
    int compared = 0;
    for (int q = 0; q < 5000; ++q) {
      const Vec2 p(x(rng), y(rng));
      const double depth = z(rng);
      const double time = t(rng);
      const CurrentSample a = whole->VelocityAndGradient(p, depth, time);
      const CurrentSample b = mission->VelocityAndGradient(p, depth, time);
      ASSERT_EQ(std::isnan(a.velocity.x()), std::isnan(b.velocity.x())) << p.transpose();
      if (std::isnan(a.velocity.x())) continue;
      ++compared;
      worst = std::max(worst, (a.velocity - b.velocity).cwiseAbs().maxCoeff());
      worst_gradient = std::max({worst_gradient, std::abs(a.gradient.u_x - b.gradient.u_x),
                                 std::abs(a.gradient.v_y - b.gradient.v_y)});
      EXPECT_NEAR(whole->Velocity(p, depth, time).x(), a.velocity.x(), 1e-12);
    }
    std::cout << SpaceSchemeName(options.space) << ": " << compared
              << " points, worst velocity difference " << worst << " m/s, gradient "
              << worst_gradient << " 1/s\n";
    EXPECT_GT(compared, 4000);
    // The two lattices have different origins, so their blends of the projection err
    // differently, by millimetres (measured 6e-8 m/s here, where the current changes by about
    // 1.5e-5 m/s per metre), and the index gradient by a fraction of a per cent of the field's
    // gradient (measured 5e-9 against 1.5e-5 1/s). Any window or offset mistake is of the order
    // of the values themselves (0.1 m/s).
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(worst_gradient, 5e-8);
  }
}

TEST(AxisBinTableTest, LocateFindsTheCellHoldingTheQueryOnThickeningLevels) {
  // Depth levels thickening geometrically, as ocean models' do (1 m at the top, 500 m deep down).
  std::vector<double> levels = {0.0};
  for (double step = 1.0; levels.back() < 5000.0; step *= 1.35) {
    levels.push_back(levels.back() + step);
  }
  const InterpolationAxis axis(levels);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-10.0, levels.back() + 10.0);
  std::vector<double> queries(levels);  // every node exactly
  for (int q = 0; q < 20000; ++q) queries.push_back(x(rng));
  for (const double query : queries) {
    std::size_t i = 0;
    double fraction = 0.0;
    axis.Locate(query, i, fraction);
    const double clamped = std::clamp(query, levels.front(), levels.back());
    // The cell holds the query (a node is the edge of two cells: either will do).
    ASSERT_LE(i + 1, levels.size() - 1) << query;
    ASSERT_LE(levels[i], clamped) << query;
    ASSERT_GE(levels[i + 1], clamped) << query;
    EXPECT_NEAR(levels[i] + fraction * (levels[i + 1] - levels[i]), clamped, 1e-9) << query;
  }
}

}  // namespace
}  // namespace zermelo::core
