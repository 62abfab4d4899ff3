#include "core/field/land_obstacles.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/field/gridded_field.h"

namespace zermelo::core {
namespace {

constexpr double kT0 = 1730084400.0;
constexpr double kLon0 = -126.0;
constexpr double kLat0 = 47.0;
constexpr double kStep = 0.05;  // degrees: cells of 3.8 km by 5.6 km

// A uniform n_x x n_y lon/lat grid, 2 levels (0 and 50 m), 0.2 m/s east everywhere in the water;
// land where `land[k][j * n_x + i]`.
std::shared_ptr<ForecastData> MakeData(std::size_t n_x, std::size_t n_y,
                                       const std::vector<std::vector<bool>>& land) {
  auto data = std::make_shared<ForecastData>();
  data->path = "synthetic land";
  for (std::size_t i = 0; i < n_x; ++i) {
    data->lon_deg.push_back(kLon0 + kStep * static_cast<double>(i));
  }
  for (std::size_t j = 0; j < n_y; ++j) {
    data->lat_deg.push_back(kLat0 + kStep * static_cast<double>(j));
  }
  data->depth_m = {0.0, 50.0};
  data->time_unix_s = {kT0, kT0 + 3600.0};
  const std::size_t cells = n_x * n_y * 2;
  data->u_mps.assign(cells * 2, 0.2F);
  data->v_mps.assign(cells * 2, 0.0F);
  data->water_mask.assign(cells, 1);
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t c = 0; c < n_x * n_y; ++c) {
      if (!land[k][c]) continue;
      data->water_mask[k * n_x * n_y + c] = 0;
      for (std::size_t n = 0; n < 2; ++n) {
        data->u_mps[(n * 2 + k) * n_x * n_y + c] = std::nanf("");
        data->v_mps[(n * 2 + k) * n_x * n_y + c] = std::nanf("");
      }
    }
  }
  return data;
}

constexpr std::size_t kNx = 20;
constexpr std::size_t kNy = 16;

class LandObstaclesTest : public testing::Test {
 protected:
  void Build(const std::vector<std::vector<bool>>& land) {
    data_ = MakeData(kNx, kNy, land);
    frame_ = std::make_unique<LocalFrame>(
        LonLat{kLon0 + 0.5 * kStep * (kNx - 1), kLat0 + 0.5 * kStep * (kNy - 1)});
    Result<GriddedCurrentField> built = GriddedCurrentField::Create(data_, *frame_);
    ASSERT_TRUE(built.ok()) << built.status().ToString();
    field_ = std::make_unique<GriddedCurrentField>(std::move(built).value());
  }
  // Local metres of fractional grid index (fx, fy).
  Vec2 At(double fx, double fy) const {
    return frame_->ToLocal({kLon0 + kStep * fx, kLat0 + kStep * fy});
  }
  // The land model written out independently of LandObstacles and the locator: the exact
  // inverse projection, the position along the uniform axes, the nearest node.
  bool LandByNearestNode(const Vec2& p, std::size_t k) const {
    const LonLat ll = frame_->ToGeographic(p);
    const double fx = (ll.lon_deg - kLon0) / kStep;
    const double fy = (ll.lat_deg - kLat0) / kStep;
    // Off the grid is land; a point on the grid's edge may round either way, so allow a
    // millionth of a cell (the field's locator itself accepts 1e-4).
    constexpr double kEdge = 1e-6;
    if (fx < -kEdge || fy < -kEdge || fx > kNx - 1.0 + kEdge || fy > kNy - 1.0 + kEdge) {
      return true;
    }
    return !data_->IsWater(k, static_cast<std::size_t>(std::round(fy)),
                           static_cast<std::size_t>(std::round(fx)));
  }

  std::shared_ptr<ForecastData> data_;
  std::unique_ptr<LocalFrame> frame_;
  std::unique_ptr<GriddedCurrentField> field_;
};

std::vector<std::vector<bool>> NoLand() {
  return {std::vector<bool>(kNx * kNy, false), std::vector<bool>(kNx * kNy, false)};
}

TEST_F(LandObstaclesTest, SegmentsThroughLandAreBlockedAndOthersNot) {
  auto land = NoLand();
  land[0][8 * kNx + 10] =
      true;  // one land node at the surface: its cell is [9.5, 10.5] x [7.5, 8.5]
  Build(land);
  const LandObstacles surface(*field_, 0.0);
  const LandObstacles deep(*field_, 45.0);  // nearest level 50 m: all water
  // Straight through the land node.
  EXPECT_TRUE(surface.SegmentBlocked(At(7.0, 8.0), At(13.0, 8.0)));
  EXPECT_TRUE(surface.SegmentBlocked(At(10.0, 5.0), At(10.0, 11.0)));
  EXPECT_FALSE(deep.SegmentBlocked(At(7.0, 8.0), At(13.0, 8.0)));
  // Open water, and a near miss 0.1 cells from the land cell's edge.
  EXPECT_FALSE(surface.SegmentBlocked(At(2.0, 3.0), At(15.0, 4.0)));
  EXPECT_FALSE(surface.SegmentBlocked(At(7.0, 8.6), At(13.0, 8.6)));
  EXPECT_FALSE(surface.SegmentBlocked(At(10.6, 5.0), At(10.6, 11.0)));
  // Clipping the land cell's corner (10.5, 8.5) diagonally, 0.07 cells deep (x + y = 18.9).
  EXPECT_TRUE(surface.SegmentBlocked(At(10.1, 8.8), At(10.8, 8.1)));
  EXPECT_TRUE(surface.SegmentBlocked(At(10.8, 8.1), At(10.1, 8.8)));
  // Passing the same corner on the outside (x + y = 19.1) is free.
  EXPECT_FALSE(surface.SegmentBlocked(At(10.3, 8.8), At(11.0, 8.1)));
  // Off the grid at either end: blocked; the same segment moved inside: free.
  EXPECT_TRUE(surface.SegmentBlocked(At(-1.0, 3.0), At(4.0, 3.0)));
  EXPECT_TRUE(surface.SegmentBlocked(At(4.0, 3.0), At(kNx + 1.0, 3.0)));
  EXPECT_FALSE(surface.SegmentBlocked(At(0.2, 3.0), At(4.0, 3.0)));
  // Points.
  EXPECT_TRUE(surface.PointBlocked(At(10.3, 7.7)));
  EXPECT_FALSE(surface.PointBlocked(At(10.6, 7.7)));
  EXPECT_FALSE(deep.PointBlocked(At(10.3, 7.7)));
  EXPECT_TRUE(surface.PointBlocked(At(-0.5, 3.0)));
}

TEST_F(LandObstaclesTest, DiagonalBetweenTwoLandCellsIsBlocked) {
  // Land at (10, 8) and (11, 9) only: a segment exactly through their shared corner (10.5, 8.5)
  // passes between two water cells (11, 8) and (10, 9) diagonally, but touches both land cells.
  auto land = NoLand();
  land[0][8 * kNx + 10] = true;
  land[0][9 * kNx + 11] = true;
  Build(land);
  const LandObstacles surface(*field_, 0.0);
  EXPECT_TRUE(surface.SegmentBlocked(At(11.2, 7.8), At(9.8, 9.2)));
}

TEST_F(LandObstaclesTest, WalkFindsAllLandThatDenseSamplingFinds) {
  std::mt19937_64 rng(31);
  std::bernoulli_distribution is_land(0.2);
  auto land = NoLand();
  std::size_t land_nodes = 0;
  for (std::size_t c = 0; c < kNx * kNy; ++c) {
    land[0][c] = is_land(rng);
    land_nodes += land[0][c] ? 1 : 0;
  }
  Build(land);
  const LandObstacles obstacles(*field_, 0.0);
  std::uniform_real_distribution<double> fx(0.0, kNx - 1.0);
  std::uniform_real_distribution<double> fy(0.0, kNy - 1.0);
  std::uniform_real_distribution<double> offset(-3.0, 3.0);
  int dense_land = 0;
  int walk_only = 0;
  int missed = 0;
  constexpr int kSegments = 2000;
  for (int s = 0; s < kSegments; ++s) {
    const double ax = fx(rng);
    const double ay = fy(rng);
    const double bx = std::clamp(ax + offset(rng), 0.0, kNx - 1.0);
    const double by = std::clamp(ay + offset(rng), 0.0, kNy - 1.0);
    const Vec2 a = At(ax, ay);
    const Vec2 b = At(bx, by);
    // Dense sampling every 1/500 cell of the segment's length in index space.
    const double cells = std::hypot(bx - ax, by - ay);
    const int samples = std::max(1, static_cast<int>(std::ceil(500.0 * cells)));
    bool found = false;
    for (int q = 0; q <= samples && !found; ++q) {
      found = LandByNearestNode(a + (b - a) * (static_cast<double>(q) / samples), 0);
    }
    const bool blocked = obstacles.SegmentBlocked(a, b);
    if (found) {
      ++dense_land;
      if (!blocked) ++missed;
      EXPECT_TRUE(blocked) << "segment (" << ax << ", " << ay << ") - (" << bx << ", " << by
                           << ") crosses land but was not blocked";
    } else if (blocked) {
      ++walk_only;
    }
  }
  std::cout << land_nodes << " land nodes of " << kNx * kNy << "; " << kSegments
            << " segments: dense sampling finds land on " << dense_land << ", the walk blocks "
            << walk_only << " more (corner grazes finer than 1/500 cell), misses " << missed
            << "\n";
  EXPECT_GT(dense_land, 400);
  EXPECT_LT(dense_land, kSegments - 200);
  EXPECT_LE(walk_only, kSegments / 200);  // under 0.5 % (measured: none)
}

TEST_F(LandObstaclesTest, PointBlockedAgreesWithIsWater) {
  std::mt19937_64 rng(32);
  std::bernoulli_distribution is_land(0.3);
  auto land = NoLand();
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t c = 0; c < kNx * kNy; ++c) land[k][c] = is_land(rng);
  }
  Build(land);
  const Box domain = field_->Domain();
  const Vec2 margin = 0.05 * (domain.max - domain.min);
  std::uniform_real_distribution<double> x(domain.min.x() - margin.x(),
                                           domain.max.x() + margin.x());
  std::uniform_real_distribution<double> y(domain.min.y() - margin.y(),
                                           domain.max.y() + margin.y());
  for (const double depth : {0.0, 20.0, 30.0, 80.0}) {
    const LandObstacles obstacles(*field_, depth);
    const std::size_t level = depth < 25.0 ? 0 : 1;
    int blocked = 0;
    int disagree_with_model = 0;
    for (int s = 0; s < 5000; ++s) {
      const Vec2 p(x(rng), y(rng));
      const bool point_blocked = obstacles.PointBlocked(p);
      EXPECT_EQ(point_blocked, !field_->IsWater(p, depth)) << p.transpose();
      blocked += point_blocked ? 1 : 0;
      // The independent nearest-node rule agrees except within the locator's error of a cell
      // boundary.
      disagree_with_model += point_blocked != LandByNearestNode(p, level) ? 1 : 0;
    }
    EXPECT_GT(blocked, 1000) << depth;
    EXPECT_LT(blocked, 4000) << depth;
    EXPECT_LE(disagree_with_model, 2) << depth;
  }
}

}  // namespace
}  // namespace zermelo::core
