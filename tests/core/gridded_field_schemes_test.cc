// GriddedCurrentField's interpolation schemes: bicubic, nearest, and cubic / Akima in time and
// depth, checked against the maths they claim (polynomial reproduction, Boost's makima), plus
// their gradients, the speed bound and curvilinear grids.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <boost/math/interpolators/makima.hpp>
#include <gtest/gtest.h>

#include "core/field/gridded_field.h"
#include "core/forecast/curvilinear_reader.h"
#include "tests/core/gridded_test_util.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

using test_util::LocalVelocity;
using test_util::MakeLand;
using test_util::NumericGradient;

constexpr double kT0 = 1730084400.0;  // 2024-10-28T03:00:00Z
constexpr double kHour = 3600.0;
constexpr double kLon0 = -126.0;
constexpr double kLat0 = 47.0;
constexpr double kStep = 0.1;  // degrees, both axes: a uniform lon/lat grid

// (u, v) east/north at node (i, j), level k, step n.
using NodeFunction =
    std::function<Vec2(std::size_t i, std::size_t j, std::size_t k, std::size_t n)>;

// A uniform n_x x n_y lon/lat grid from (kLon0, kLat0) at kStep, all water.
std::shared_ptr<ForecastData> MakeData(std::size_t n_x, std::size_t n_y, std::vector<double> depths,
                                       std::vector<double> times, const NodeFunction& value) {
  auto data = std::make_shared<ForecastData>();
  data->path = "synthetic";
  for (std::size_t i = 0; i < n_x; ++i) {
    data->lon_deg.push_back(kLon0 + kStep * static_cast<double>(i));
  }
  for (std::size_t j = 0; j < n_y; ++j) {
    data->lat_deg.push_back(kLat0 + kStep * static_cast<double>(j));
  }
  data->depth_m = std::move(depths);
  data->time_unix_s = std::move(times);
  const std::size_t cells = n_x * n_y * data->n_depth();
  data->u_mps.resize(cells * data->n_time());
  data->v_mps.resize(cells * data->n_time());
  data->water_mask.assign(cells, 1);
  for (std::size_t n = 0; n < data->n_time(); ++n) {
    for (std::size_t k = 0; k < data->n_depth(); ++k) {
      for (std::size_t j = 0; j < n_y; ++j) {
        for (std::size_t i = 0; i < n_x; ++i) {
          const Vec2 uv = value(i, j, k, n);
          data->u_mps[data->Index(n, k, j, i)] = static_cast<float>(uv.x());
          data->v_mps[data->Index(n, k, j, i)] = static_cast<float>(uv.y());
        }
      }
    }
  }
  return data;
}

LocalFrame CentreFrame(const ForecastData& data) {
  return LocalFrame({0.5 * (data.lon_deg.front() + data.lon_deg.back()),
                     0.5 * (data.lat_deg.front() + data.lat_deg.back())});
}

GriddedCurrentField MakeField(const std::shared_ptr<const ForecastData>& data,
                              const InterpolationOptions& options) {
  const LocalFrame frame = CentreFrame(*data);
  Result<GriddedCurrentField> field = GriddedCurrentField::Create(data, frame, options);
  EXPECT_TRUE(field.ok()) << field.status().ToString();
  return std::move(field).value();
}

LonLat AtIndex(double fx, double fy) {
  return {kLon0 + kStep * fx, kLat0 + kStep * fy};
}

Vec2 Stored(const ForecastData& d, std::size_t n, std::size_t k, std::size_t j, std::size_t i) {
  return {d.u_mps[d.Index(n, k, j, i)], d.v_mps[d.Index(n, k, j, i)]};
}

double MaxAbsDifference(const Vec2& a, const Vec2& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

TEST(GriddedFieldSchemesTest, SpaceSchemeNamesRoundTrip) {
  for (const SpaceScheme scheme :
       {SpaceScheme::kNearest, SpaceScheme::kBilinear, SpaceScheme::kBicubic}) {
    const std::optional<SpaceScheme> parsed = ParseSpaceScheme(SpaceSchemeName(scheme));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, scheme);
  }
  EXPECT_FALSE(ParseSpaceScheme("cubic").has_value());
}

// u and v quadratic in the grid indices (a tensor-product quadratic): Catmull-Rom reproduces it.
Vec2 Quadratic(double i, double j) {
  return {0.2 + 0.03 * i - 0.02 * j + 0.004 * i * i - 0.003 * i * j + 0.005 * j * j,
          -0.1 - 0.01 * i + 0.04 * j - 0.002 * i * i + 0.001 * i * j - 0.003 * j * j +
              1e-4 * i * i * j * j};
}

Vec2 QuadraticNode(std::size_t i, std::size_t j, std::size_t /*k*/, std::size_t /*n*/) {
  return Quadratic(static_cast<double>(i), static_cast<double>(j));
}

TEST(GriddedFieldSchemesTest, BicubicReproducesAQuadraticInTheIndices) {
  constexpr std::size_t kNx = 12;
  constexpr std::size_t kNy = 10;
  const auto data = MakeData(kNx, kNy, {0.0}, {kT0, kT0 + kHour}, QuadraticNode);
  const GriddedCurrentField bicubic = MakeField(data, {.space = SpaceScheme::kBicubic});
  const GriddedCurrentField bilinear = MakeField(data, {.space = SpaceScheme::kBilinear});
  std::mt19937_64 rng(21);
  // Away from the edges: cells 1 .. n - 3, whose 4 x 4 nodes are all on the grid.
  std::uniform_real_distribution<double> fx(1.0, kNx - 2.0);
  std::uniform_real_distribution<double> fy(1.0, kNy - 2.0);
  double worst = 0.0;
  double worst_bilinear = 0.0;
  for (int s = 0; s < 5000; ++s) {
    const LonLat ll = AtIndex(fx(rng), fy(rng));
    const Vec2 p = bicubic.frame().ToLocal(ll);
    const Vec2 expected = LocalVelocity(
        bicubic.frame(), ll, Quadratic((ll.lon_deg - kLon0) / kStep, (ll.lat_deg - kLat0) / kStep));
    worst = std::max(worst, MaxAbsDifference(bicubic.Velocity(p, 0.0, kT0), expected));
    worst_bilinear =
        std::max(worst_bilinear, MaxAbsDifference(bilinear.Velocity(p, 0.0, kT0), expected));
  }
  std::cout << "bicubic vs a quadratic: worst " << worst << " m/s (bilinear: " << worst_bilinear
            << ")\n";
  // float storage (3e-8) plus the locator's ~1e-5 cell error times ~0.1 m/s per cell.
  EXPECT_LT(worst, 1.5e-6);         // measured 1.0e-6
  EXPECT_GT(worst_bilinear, 1e-3);  // the check can tell bicubic from bilinear
}

TEST(GriddedFieldSchemesTest, BicubicNextToLandFallsBackToRenormalisedBilinear) {
  constexpr std::size_t kNx = 12;
  constexpr std::size_t kNy = 10;
  const auto all_water = MakeData(kNx, kNy, {0.0}, {kT0, kT0 + kHour}, QuadraticNode);
  auto coast = std::make_shared<ForecastData>(*all_water);
  MakeLand(*coast, 0, 5, 5);
  const GriddedCurrentField bicubic = MakeField(coast, {.space = SpaceScheme::kBicubic});
  const GriddedCurrentField bilinear = MakeField(coast, {.space = SpaceScheme::kBilinear});
  const GriddedCurrentField bicubic_water = MakeField(all_water, {.space = SpaceScheme::kBicubic});
  const LocalFrame& frame = bicubic.frame();
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  double largest_change = 0.0;
  // Cells (i, j) in 3..6 have node (5, 5) among their 16; (4, 4), (5, 4), (4, 5), (5, 5) have it
  // as a corner.
  for (std::size_t cj = 3; cj <= 6; ++cj) {
    for (std::size_t ci = 3; ci <= 6; ++ci) {
      for (int s = 0; s < 20; ++s) {
        const Vec2 p = frame.ToLocal(
            AtIndex(static_cast<double>(ci) + unit(rng), static_cast<double>(cj) + unit(rng)));
        const Vec2 got = bicubic.Velocity(p, 0.0, kT0);
        const Vec2 fallback = bilinear.Velocity(p, 0.0, kT0);
        EXPECT_EQ(got.x(), fallback.x()) << ci << " " << cj;
        EXPECT_EQ(got.y(), fallback.y()) << ci << " " << cj;
        largest_change =
            std::max(largest_change, MaxAbsDifference(got, bicubic_water.Velocity(p, 0.0, kT0)));
        // The renormalised bilinear value by hand, at the field's own fractional index.
        double fx = 0.0;
        double fy = 0.0;
        ASSERT_TRUE(bicubic.LocateIndex(p, fx, fy));
        const auto i = static_cast<std::size_t>(fx);
        const auto j = static_cast<std::size_t>(fy);
        const double sx = fx - static_cast<double>(i);
        const double sy = fy - static_cast<double>(j);
        Vec2 sum = Vec2::Zero();
        double weight = 0.0;
        for (std::size_t c = 0; c < 4; ++c) {
          const std::size_t ni = i + (c & 1U);
          const std::size_t nj = j + (c >> 1U);
          if (!coast->IsWater(0, nj, ni)) continue;
          const double w = ((c & 1U) != 0 ? sx : 1.0 - sx) * ((c >> 1U) != 0 ? sy : 1.0 - sy);
          sum += w * Stored(*coast, 0, 0, nj, ni);
          weight += w;
        }
        const Vec2 expected = LocalVelocity(frame, frame.ToGeographic(p), sum / weight);
        // The velocity matrix's blend (5.8e-7 relative) on currents below 0.5 m/s.
        EXPECT_LT(MaxAbsDifference(got, expected), 5e-7) << ci << " " << cj;
      }
    }
  }
  // Bicubic elsewhere is not bilinear, so the equality above is the fall-back, not a coincidence.
  EXPECT_GT(largest_change, 1e-3);
  const Vec2 far = frame.ToLocal(AtIndex(8.5, 2.5));
  EXPECT_GT(MaxAbsDifference(bicubic.Velocity(far, 0.0, kT0), bilinear.Velocity(far, 0.0, kT0)),
            1e-4);
}

TEST(GriddedFieldSchemesTest, NearestReturnsTheNearestWaterNode) {
  constexpr std::size_t kNx = 10;
  constexpr std::size_t kNy = 8;
  std::mt19937_64 values_rng(23);
  std::uniform_real_distribution<double> value(-0.5, 0.5);
  std::vector<Vec2> node_values(kNx * kNy);
  for (Vec2& v : node_values) v = Vec2(value(values_rng), value(values_rng));
  auto data = MakeData(kNx, kNy, {0.0}, {kT0, kT0 + kHour},
                       [&](std::size_t i, std::size_t j, std::size_t, std::size_t) {
                         return node_values[j * kNx + i];
                       });
  std::bernoulli_distribution land(0.25);
  for (std::size_t j = 0; j < kNy; ++j) {
    for (std::size_t i = 0; i < kNx; ++i) {
      if (land(values_rng)) MakeLand(*data, 0, j, i);
    }
  }
  const GriddedCurrentField field = MakeField(data, {.space = SpaceScheme::kNearest});
  const LocalFrame& frame = field.frame();
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> fx_dist(0.0, kNx - 1.0);
  std::uniform_real_distribution<double> fy_dist(0.0, kNy - 1.0);
  int water_points = 0;
  int moved_off_land = 0;
  for (int s = 0; s < 5000; ++s) {
    const Vec2 p = frame.ToLocal(AtIndex(fx_dist(rng), fy_dist(rng)));
    double fx = 0.0;
    double fy = 0.0;
    ASSERT_TRUE(field.LocateIndex(p, fx, fy));
    const std::size_t i = std::min(static_cast<std::size_t>(fx), kNx - 2);
    const std::size_t j = std::min(static_cast<std::size_t>(fy), kNy - 2);
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_i = 0;
    std::size_t best_j = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      const std::size_t ni = i + (c & 1U);
      const std::size_t nj = j + (c >> 1U);
      const double d2 =
          std::pow(fx - static_cast<double>(ni), 2) + std::pow(fy - static_cast<double>(nj), 2);
      if (data->IsWater(0, nj, ni) && d2 < best) {
        best = d2;
        best_i = ni;
        best_j = nj;
      }
    }
    const Vec2 got = field.Velocity(p, 0.0, kT0 + 1000.0);
    if (std::isinf(best)) {
      EXPECT_TRUE(std::isnan(got.x())) << fx << " " << fy;
      continue;
    }
    ++water_points;
    if (!data->IsWater(0, static_cast<std::size_t>(std::lround(fy)),
                       static_cast<std::size_t>(std::lround(fx)))) {
      ++moved_off_land;
    }
    const Vec2 expected =
        LocalVelocity(frame, frame.ToGeographic(p), node_values[best_j * kNx + best_i]);
    EXPECT_LT(MaxAbsDifference(got, expected), 5e-7) << fx << " " << fy;
  }
  EXPECT_GT(water_points, 3000);
  EXPECT_GT(moved_off_land, 100);  // points whose nearest node is land took a water corner
}

// The field at grid node (i, j) of a uniform grid, where space interpolation is exact, for a
// series along time or depth.
class AxisSeriesTest : public testing::Test {
 protected:
  static constexpr std::size_t kNx = 6;
  static constexpr std::size_t kNy = 5;
  static std::vector<std::array<std::size_t, 2>> Nodes() { return {{1, 1}, {2, 3}, {4, 2}}; }
};

TEST_F(AxisSeriesTest, TimeCubicReproducesAQuadraticInTime) {
  const std::vector<double> hours = {0.0, 1.0, 3.0, 4.5, 7.0, 8.0};
  std::vector<double> times;
  times.reserve(hours.size());
  for (const double h : hours) times.push_back(kT0 + h * kHour);
  // Different quadratics at different nodes, so space would show if it leaked in.
  const auto quad = [](std::size_t i, std::size_t j, double h) {
    const double a = 0.05 * static_cast<double>(i) - 0.03 * static_cast<double>(j);
    return Vec2(a + 0.1 * h - 0.012 * h * h, -a - 0.05 * h + 0.008 * h * h);
  };
  const auto data = MakeData(kNx, kNy, {0.0}, times,
                             [&](std::size_t i, std::size_t j, std::size_t, std::size_t n) {
                               return quad(i, j, hours[n]);
                             });
  for (const SpaceScheme space : {SpaceScheme::kBilinear, SpaceScheme::kBicubic}) {
    const GriddedCurrentField cubic = MakeField(data, {.space = space, .time = AxisScheme::kCubic});
    const GriddedCurrentField linear = MakeField(data, {.space = space});
    double worst = 0.0;
    double worst_linear = 0.0;
    for (const auto& [i, j] : Nodes()) {
      const LonLat ll = AtIndex(static_cast<double>(i), static_cast<double>(j));
      const Vec2 p = cubic.frame().ToLocal(ll);
      for (int s = 0; s <= 160; ++s) {
        const double h = 8.0 * s / 160.0;
        const Vec2 expected = LocalVelocity(cubic.frame(), ll, quad(i, j, h));
        worst =
            std::max(worst, MaxAbsDifference(cubic.Velocity(p, 0.0, kT0 + h * kHour), expected));
        worst_linear = std::max(
            worst_linear, MaxAbsDifference(linear.Velocity(p, 0.0, kT0 + h * kHour), expected));
      }
    }
    std::cout << SpaceSchemeName(space) << ": time cubic vs a quadratic, worst " << worst
              << " m/s (linear " << worst_linear << ")\n";
    EXPECT_LT(worst, 2e-7);  // measured 8e-8
    EXPECT_GT(worst_linear, 1e-3);
  }
}

// Boost's makima of the stored (float) series at x, as the reference.
double Makima(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const boost::math::interpolators::makima<std::vector<double>> makima(std::vector<double>{x},
                                                                       std::vector<double>{y});
  return makima(at);
}

TEST_F(AxisSeriesTest, TimeAkimaMatchesBoostMakimaOfTheNodeSeries) {
  const std::vector<double> hours = {0.0, 1.0, 3.0, 4.5, 7.0, 8.0, 11.0};
  std::vector<double> times;
  times.reserve(hours.size());
  for (const double h : hours) times.push_back(kT0 + h * kHour);
  // Random series, a different one at every node but close to its neighbours' (under 0.04 m/s
  // per cell), so that the locator's ~1e-5 cell error does not show.
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> value(-0.6, 0.6);
  std::vector<Vec2> base(times.size());
  std::vector<Vec2> spread(times.size());
  for (std::size_t n = 0; n < times.size(); ++n) {
    base[n] = Vec2(value(rng), value(rng));
    spread[n] = Vec2(value(rng), value(rng));
  }
  const auto data = MakeData(
      kNx, kNy, {0.0}, times, [&](std::size_t i, std::size_t j, std::size_t, std::size_t n) {
        return Vec2(base[n] + 0.01 * static_cast<double>(i + 2 * j) * spread[n]);
      });
  const GriddedCurrentField akima = MakeField(data, {.time = AxisScheme::kAkima});
  EXPECT_EQ(akima.interpolation().time, AxisScheme::kAkima);
  double worst = 0.0;
  for (const auto& [i, j] : Nodes()) {
    std::vector<double> u;
    std::vector<double> v;
    for (std::size_t n = 0; n < times.size(); ++n) {
      u.push_back(data->u_mps[data->Index(n, 0, j, i)]);
      v.push_back(data->v_mps[data->Index(n, 0, j, i)]);
    }
    const LonLat ll = AtIndex(static_cast<double>(i), static_cast<double>(j));
    const Vec2 p = akima.frame().ToLocal(ll);
    for (int s = 0; s <= 220; ++s) {
      const double t = kT0 + 11.0 * kHour * s / 220.0;
      const Vec2 expected =
          LocalVelocity(akima.frame(), ll, Vec2(Makima(times, u, t), Makima(times, v, t)));
      worst = std::max(worst, MaxAbsDifference(akima.Velocity(p, 0.0, t), expected));
    }
  }
  std::cout << "time Akima vs boost makima: worst " << worst << " m/s\n";
  // Float slopes (~1e-7 relative) and the locator's velocity-matrix blend (6e-7 relative).
  EXPECT_LT(worst, 1e-6);  // measured 3.5e-7
}

TEST_F(AxisSeriesTest, DepthCubicAndAkimaMatchTheMaths) {
  const std::vector<double> depths = {0.0, 5.0, 15.0, 30.0, 60.0, 100.0, 150.0};
  const std::vector<double> times = {kT0, kT0 + 3.0 * kHour};
  const auto quad = [](std::size_t i, double z, std::size_t n) {
    const double a = 0.04 * static_cast<double>(i) + 0.1 * static_cast<double>(n);
    return Vec2(a + 0.01 * z - 8e-5 * z * z, 0.3 - a - 0.006 * z + 3e-5 * z * z);
  };
  const auto quad_data = MakeData(kNx, kNy, depths, times,
                                  [&](std::size_t i, std::size_t, std::size_t k, std::size_t n) {
                                    return quad(i, depths[k], n);
                                  });
  const GriddedCurrentField cubic = MakeField(quad_data, {.depth = AxisScheme::kCubic});
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> value(-0.6, 0.6);
  std::vector<Vec2> base(depths.size() * times.size());
  std::vector<Vec2> spread(base.size());
  for (std::size_t c = 0; c < base.size(); ++c) {
    base[c] = Vec2(value(rng), value(rng));
    spread[c] = Vec2(value(rng), value(rng));
  }
  const auto random_data = MakeData(
      kNx, kNy, depths, times, [&](std::size_t i, std::size_t j, std::size_t k, std::size_t n) {
        const std::size_t c = n * depths.size() + k;
        return Vec2(base[c] + 0.01 * static_cast<double>(i + 2 * j) * spread[c]);
      });
  const GriddedCurrentField akima =
      MakeField(random_data, {.space = SpaceScheme::kBicubic, .depth = AxisScheme::kAkima});
  double worst_cubic = 0.0;
  double worst_akima = 0.0;
  for (const auto& [i, j] : Nodes()) {
    const LonLat ll = AtIndex(static_cast<double>(i), static_cast<double>(j));
    const Vec2 p = cubic.frame().ToLocal(ll);
    for (std::size_t n = 0; n < times.size(); ++n) {
      std::vector<double> u;
      std::vector<double> v;
      for (std::size_t k = 0; k < depths.size(); ++k) {
        u.push_back(random_data->u_mps[random_data->Index(n, k, j, i)]);
        v.push_back(random_data->v_mps[random_data->Index(n, k, j, i)]);
      }
      for (int s = 0; s <= 300; ++s) {
        const double z = 150.0 * s / 300.0;
        worst_cubic = std::max(worst_cubic,
                               MaxAbsDifference(cubic.Velocity(p, z, times[n]),
                                                LocalVelocity(cubic.frame(), ll, quad(i, z, n))));
        const Vec2 expected =
            LocalVelocity(akima.frame(), ll, Vec2(Makima(depths, u, z), Makima(depths, v, z)));
        worst_akima =
            std::max(worst_akima, MaxAbsDifference(akima.Velocity(p, z, times[n]), expected));
      }
    }
  }
  std::cout << "depth cubic vs a quadratic: worst " << worst_cubic
            << " m/s; depth Akima vs boost makima: worst " << worst_akima << " m/s\n";
  // Both include the locator's velocity-matrix blend (6e-7 relative).
  EXPECT_LT(worst_cubic, 1e-6);
  EXPECT_LT(worst_akima, 1e-6);
}

// A column cut short by the sea floor has fewer water levels than the depth axis: with only
// two, cubic and Akima must fall back to linear between them (as EffectiveScheme does for a
// two-node axis), not blend the two values with zero slopes.
TEST_F(AxisSeriesTest, DepthHermiteOnATwoLevelColumnIsLinear) {
  const std::vector<double> depths = {0.0, 10.0, 20.0, 30.0, 50.0};
  const auto node = [](std::size_t i, std::size_t j, std::size_t k, std::size_t) {
    return Vec2(0.1 + 0.02 * static_cast<double>(i) + 0.3 * static_cast<double>(k),
                -0.2 + 0.01 * static_cast<double>(j) - 0.2 * static_cast<double>(k));
  };
  auto data = MakeData(kNx, kNy, depths, {kT0, kT0 + kHour}, node);
  for (std::size_t k = 2; k < depths.size(); ++k) {
    for (std::size_t j = 0; j < kNy; ++j) {
      for (std::size_t i = 0; i < kNx; ++i) MakeLand(*data, k, j, i);  // below the sea floor
    }
  }
  const GriddedCurrentField linear = MakeField(data, {.depth = AxisScheme::kLinear});
  for (const AxisScheme scheme : {AxisScheme::kCubic, AxisScheme::kAkima}) {
    const GriddedCurrentField hermite = MakeField(data, {.depth = scheme});
    EXPECT_EQ(hermite.interpolation().depth, scheme);  // the axis itself has 5 levels
    double worst = 0.0;
    for (const auto& [i, j] : Nodes()) {
      const LonLat ll = AtIndex(static_cast<double>(i), static_cast<double>(j));
      const Vec2 p = hermite.frame().ToLocal(ll);
      for (const double z : {1.0, 2.5, 5.0, 7.5, 9.0}) {
        const Vec2 expected =
            LocalVelocity(hermite.frame(), ll,
                          Stored(*data, 0, 0, j, i) +
                              z / 10.0 * (Stored(*data, 0, 1, j, i) - Stored(*data, 0, 0, j, i)));
        const Vec2 got = hermite.Velocity(p, z, kT0);
        worst = std::max(worst, MaxAbsDifference(got, expected));
        EXPECT_LT(MaxAbsDifference(got, linear.Velocity(p, z, kT0)), 1e-7) << z;
      }
    }
    std::cout << AxisSchemeName(scheme) << " on two-level columns: worst " << worst
              << " m/s from linear\n";
    // Includes the velocity-matrix blend (6e-7 relative); 0.028 before the fix.
    EXPECT_LT(worst, 1e-6) << AxisSchemeName(scheme);
  }
}

TEST(GriddedFieldSchemesTest, ShortAxesFallBackAndSaySo) {
  const auto node = [](std::size_t i, std::size_t j, std::size_t k, std::size_t n) {
    return Vec2(0.1 * std::sin(static_cast<double>(i + 2 * n + k)),
                0.1 * std::cos(static_cast<double>(j + 3 * n)));
  };
  // 3 time steps, 2 depths: Akima in time becomes cubic, cubic in depth becomes linear.
  const auto data = MakeData(6, 5, {0.0, 20.0}, {kT0, kT0 + kHour, kT0 + 3.0 * kHour}, node);
  const GriddedCurrentField asked = MakeField(
      data,
      {.space = SpaceScheme::kBicubic, .depth = AxisScheme::kCubic, .time = AxisScheme::kAkima});
  EXPECT_EQ(asked.interpolation().space, SpaceScheme::kBicubic);
  EXPECT_EQ(asked.interpolation().time, AxisScheme::kCubic);
  EXPECT_EQ(asked.interpolation().depth, AxisScheme::kLinear);
  const GriddedCurrentField effective = MakeField(
      data,
      {.space = SpaceScheme::kBicubic, .depth = AxisScheme::kLinear, .time = AxisScheme::kCubic});
  const GriddedCurrentField linear_time =
      MakeField(data, {.space = SpaceScheme::kBicubic, .time = AxisScheme::kLinear});
  const Vec2 p = asked.frame().ToLocal(AtIndex(2.3, 1.7));
  for (const double t : {kT0 + 600.0, kT0 + 5000.0, kT0 + 9000.0}) {
    EXPECT_EQ(asked.Velocity(p, 7.0, t), effective.Velocity(p, 7.0, t)) << t;
  }
  EXPECT_GT(MaxAbsDifference(asked.Velocity(p, 7.0, kT0 + 5000.0),
                             linear_time.Velocity(p, 7.0, kT0 + 5000.0)),
            1e-4);
  // One depth, one time step: nearest on both axes.
  const auto single = MakeData(6, 5, {0.0}, {kT0}, node);
  const GriddedCurrentField one =
      MakeField(single, {.depth = AxisScheme::kAkima, .time = AxisScheme::kCubic});
  EXPECT_EQ(one.interpolation().time, AxisScheme::kNearest);
  EXPECT_EQ(one.interpolation().depth, AxisScheme::kNearest);
  EXPECT_FALSE(std::isnan(one.Velocity(p, 30.0, kT0).x()));
}

// A smooth non-polynomial field on 4 depths and 5 unequal time steps.
Vec2 Smooth(std::size_t i, std::size_t j, std::size_t k, std::size_t n) {
  const auto x = static_cast<double>(i);
  const auto y = static_cast<double>(j);
  const auto z = static_cast<double>(k);
  const auto t = static_cast<double>(n);
  return {0.3 * std::sin(0.7 * x + 0.4 * y + 0.5 * t) + 0.1 * std::cos(0.9 * z - 0.3 * y),
          0.25 * std::cos(0.5 * x - 0.8 * y + 0.3 * z) - 0.1 * std::sin(0.6 * t + 0.2 * x)};
}

TEST(GriddedFieldSchemesTest, GradientOfEverySchemeMatchesCentralDifferences) {
  constexpr std::size_t kNx = 14;
  constexpr std::size_t kNy = 11;
  const std::vector<double> times = {kT0, kT0 + 3.0 * kHour, kT0 + 6.0 * kHour, kT0 + 12.0 * kHour,
                                     kT0 + 18.0 * kHour};
  const auto data = MakeData(kNx, kNy, {0.0, 10.0, 30.0, 60.0}, times, Smooth);
  MakeLand(*data, 0, 6, 7);  // some cells use the renormalised bilinear fall-back
  const LocalFrame frame = CentreFrame(*data);
  const GridLocator locator = GridLocator::ForRegular(data->lon_deg, data->lat_deg, frame).value();
  constexpr double kH = 0.5;  // metres; cells are 7.6 km by 11 km
  for (const SpaceScheme space :
       {SpaceScheme::kNearest, SpaceScheme::kBilinear, SpaceScheme::kBicubic}) {
    for (const AxisScheme axis : {AxisScheme::kLinear, AxisScheme::kCubic, AxisScheme::kAkima}) {
      const GriddedCurrentField field =
          MakeField(data, {.space = space, .depth = axis, .time = axis});
      ASSERT_EQ(field.Domain().min, locator.Bounds().min);
      std::mt19937_64 rng(27);
      std::uniform_real_distribution<double> fx(0.2, kNx - 1.2);
      std::uniform_real_distribution<double> fy(0.2, kNy - 1.2);
      std::uniform_real_distribution<double> z(0.0, 70.0);
      std::uniform_real_distribution<double> t(times.front(), times.back());
      double worst = 0.0;
      int checked = 0;
      for (int s = 0; s < 1000; ++s) {
        const Vec2 p = frame.ToLocal(AtIndex(fx(rng), fy(rng)));
        // Skip steps that cross a kink: a lattice line of the locator, a grid cell edge (the
        // bilinear form), or the middle of a cell (where nearest switches node).
        const Vec2 lattice = (p - locator.Bounds().min) / locator.spacing();
        const Vec2 lattice_frac = lattice - lattice.array().floor().matrix();
        if (lattice_frac.minCoeff() < 2.0 * kH / locator.spacing() ||
            lattice_frac.maxCoeff() > 1.0 - 2.0 * kH / locator.spacing()) {
          continue;
        }
        double ix = 0.0;
        double iy = 0.0;
        ASSERT_TRUE(field.LocateIndex(p, ix, iy));
        const auto near_kink = [](double index) {
          const double f = index - std::floor(index);
          return f < 1e-3 || f > 1.0 - 1e-3 || std::abs(f - 0.5) < 1e-3;
        };
        if (near_kink(ix) || near_kink(iy)) continue;
        const double zs = z(rng);
        const double ts = t(rng);
        const CurrentSample sample = field.VelocityAndGradient(p, zs, ts);
        if (std::isnan(sample.velocity.x())) continue;
        const VelocityGradient numeric = NumericGradient(field, p, zs, ts, kH);
        const std::array<double, 4> analytic = {sample.gradient.u_x, sample.gradient.u_y,
                                                sample.gradient.v_x, sample.gradient.v_y};
        const std::array<double, 4> differenced = {numeric.u_x, numeric.u_y, numeric.v_x,
                                                   numeric.v_y};
        double scale = 0.0;
        double error = 0.0;
        for (std::size_t c = 0; c < 4; ++c) {
          scale = std::max(scale, std::abs(analytic[c]));
          error = std::max(error, std::abs(analytic[c] - differenced[c]));
        }
        ASSERT_GT(scale, 0.0);
        worst = std::max(worst, error / scale);
        ++checked;
      }
      std::cout << SpaceSchemeName(space) << " + " << AxisSchemeName(axis) << ": " << checked
                << " points, worst relative gradient error " << worst << "\n";
      EXPECT_GT(checked, 500);
      // Measured 3e-9 to 4e-9 for every combination.
      EXPECT_LT(worst, 1e-8) << SpaceSchemeName(space) << " " << AxisSchemeName(axis);
    }
  }
}

TEST(GriddedFieldSchemesTest, SpeedBoundHoldsForBicubicAkimaWithOvershoot) {
  // Nodes 0.2, 0.2, 1, 1, 0.2, ... in space: Catmull-Rom overshoots between the two 1s (to
  // 1.125 on each axis). In time and depth, a steep rise into a gentle one: the Hermite cubic
  // overshoots the gentle cell's upper node.
  const std::array<double, 4> pattern = {0.2, 0.2, 1.0, 1.0};
  const std::vector<double> in_time = {0.1, 0.15, 0.9, 1.0, 0.2, 0.25, 0.3};
  const std::vector<double> in_depth = {0.3, 0.95, 1.0, 0.2, 0.25};
  const std::vector<double> depths = {0.0, 10.0, 20.0, 50.0, 100.0};
  const std::vector<double> hours = {0.0, 1.0, 2.0, 5.0, 6.0, 9.0, 10.0};
  std::vector<double> times;
  times.reserve(hours.size());
  for (const double h : hours) times.push_back(kT0 + h * kHour);
  constexpr std::size_t kNx = 16;
  constexpr std::size_t kNy = 12;
  const auto data = MakeData(
      kNx, kNy, depths, times, [&](std::size_t i, std::size_t j, std::size_t k, std::size_t n) {
        const double s = pattern[i % 4] * pattern[j % 4] * in_time[n] * in_depth[k];
        return Vec2(0.6 * s, -0.3 * s);
      });
  MakeLand(*data, 0, 5, 5);
  const GriddedCurrentField field = MakeField(
      data,
      {.space = SpaceScheme::kBicubic, .depth = AxisScheme::kAkima, .time = AxisScheme::kAkima});
  double max_node = 0.0;
  for (std::size_t c = 0; c < data->u_mps.size(); ++c) {
    if (std::isnan(data->u_mps[c])) continue;
    max_node = std::max(max_node, std::hypot(static_cast<double>(data->u_mps[c]),
                                             static_cast<double>(data->v_mps[c])));
  }
  std::mt19937_64 rng(28);
  for (const bool whole : {true, false}) {
    const Box domain = field.Domain();
    const Vec2 size = domain.max - domain.min;
    const Box area = whole ? domain : Box{domain.min + 0.3 * size, domain.min + 0.7 * size};
    const TimeWindow window =
        whole ? field.Span() : TimeWindow{kT0 + 1.5 * kHour, kT0 + 4.0 * kHour};
    const double bound = field.SpeedBound(area, window);
    std::uniform_real_distribution<double> x(area.min.x(), area.max.x());
    std::uniform_real_distribution<double> y(area.min.y(), area.max.y());
    std::uniform_real_distribution<double> z(0.0, 100.0);
    std::uniform_real_distribution<double> t(window.begin, window.end);
    double max_sampled = 0.0;
    for (int s = 0; s < 40000; ++s) {
      const Vec2 uv = field.Velocity(Vec2(x(rng), y(rng)), z(rng), t(rng));
      if (!std::isnan(uv.x())) max_sampled = std::max(max_sampled, uv.norm());
    }
    // And where the overshoots coincide: mid-way between two 1-nodes, inside the overshooting
    // time and depth cells.
    for (std::size_t j = 2; j + 1 < kNy; j += 4) {
      for (std::size_t i = 2; i + 1 < kNx; i += 4) {
        const Vec2 p = field.frame().ToLocal(
            AtIndex(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5));
        if (!area.Contains(p)) continue;
        const int steps = static_cast<int>((window.end - window.begin) / 300.0);
        for (int q = 0; q <= steps; ++q) {
          for (const double zz : {12.0, 14.0, 16.0, 18.0}) {
            const Vec2 uv = field.Velocity(p, zz, window.begin + 300.0 * q);
            if (!std::isnan(uv.x())) max_sampled = std::max(max_sampled, uv.norm());
          }
        }
      }
    }
    std::cout << (whole ? "whole field" : "sub-area") << ": SpeedBound " << bound
              << " m/s, max sampled " << max_sampled << ", max node speed " << max_node << "\n";
    EXPECT_GE(bound, max_sampled);
    if (whole) {
      EXPECT_GT(max_sampled, max_node * 1.1);  // the overshoot is really sampled
    }
  }
}

// A ROMS-like curvilinear grid: a regular 4 km grid rotated 40 degrees in the field's local
// metres, its cell centres given as lon/lat.
TEST(GriddedFieldSchemesTest, CurvilinearFieldReproducesVelocitiesLinearInPosition) {
  constexpr std::size_t kNx = 40;
  constexpr std::size_t kNy = 30;
  constexpr double kCellM = 4000.0;
  const Eigen::Rotation2Dd rotation(40.0 * std::numbers::pi / 180.0);
  const Vec2 origin(-70e3, -60e3);
  const LocalFrame frame({14.0, 67.3});
  const auto position = [&](double fx, double fy) {
    return Vec2(origin + rotation * Vec2(fx * kCellM, fy * kCellM));
  };
  const auto linear = [](const Vec2& p) {
    return Vec2(0.1 + 2e-6 * p.x() - 1e-6 * p.y(), -0.2 + 1e-6 * p.x() + 3e-6 * p.y());
  };
  auto data = std::make_shared<CurvilinearForecastData>();
  data->path = "synthetic rotated";
  data->n_x = kNx;
  data->n_y = kNy;
  data->depth_m = {0.0};
  data->time_unix_s = {kT0, kT0 + kHour};
  for (std::size_t y = 0; y < kNy; ++y) {
    for (std::size_t x = 0; x < kNx; ++x) {
      const LonLat ll =
          frame.ToGeographic(position(static_cast<double>(x), static_cast<double>(y)));
      data->lon_deg.push_back(ll.lon_deg);
      data->lat_deg.push_back(ll.lat_deg);
    }
  }
  for (std::size_t n = 0; n < 2; ++n) {
    for (std::size_t y = 0; y < kNy; ++y) {
      for (std::size_t x = 0; x < kNx; ++x) {
        const Vec2 en = linear(position(static_cast<double>(x), static_cast<double>(y)));
        data->u_mps.push_back(static_cast<float>(en.x()));
        data->v_mps.push_back(static_cast<float>(en.y()));
      }
    }
  }
  data->water_mask.assign(kNx * kNy, 1);
  for (const SpaceScheme space : {SpaceScheme::kBilinear, SpaceScheme::kBicubic}) {
    Result<GriddedCurrentField> built = GriddedCurrentField::Create(
        std::shared_ptr<const CurvilinearForecastData>(data), frame, {.space = space});
    ASSERT_TRUE(built.ok()) << built.status().ToString();
    const GriddedCurrentField& field = built.value();
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> fx(0.5, kNx - 1.5);
    std::uniform_real_distribution<double> fy(0.5, kNy - 1.5);
    double worst = 0.0;
    for (int s = 0; s < 5000; ++s) {
      const Vec2 p = position(fx(rng), fy(rng));
      const Vec2 got = field.Velocity(p, 0.0, kT0 + 1000.0);
      ASSERT_FALSE(std::isnan(got.x())) << p.transpose();
      const Vec2 expected = LocalVelocity(frame, frame.ToGeographic(p), linear(p));
      worst = std::max(worst, MaxAbsDifference(got, expected));
    }
    std::cout << "rotated curvilinear grid, " << SpaceSchemeName(space) << ": worst " << worst
              << " m/s\n";
    // The locator's velocity-matrix blend, 6e-7 relative: measured 4.4e-7.
    EXPECT_LT(worst, 1e-6);
    // Off the rotated grid: NaN.
    EXPECT_TRUE(std::isnan(field.Velocity(position(-0.4, 10.0), 0.0, kT0).x()));
  }
}

TEST(GriddedFieldSchemesTest, Arctic20CellCentreValuesAreTheFileValues) {
  const auto loaded = test_util::ReadOceanFile(
      "Arctic20_1to5Feb_2016.nc",
      [](const std::string& path) { return ReadCurvilinearForecast(path); });
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  auto data = std::make_shared<const CurvilinearForecastData>(loaded->value());
  const CurvilinearForecastData& d = *data;
  const std::size_t centre = d.CellIndex(d.n_y / 2, d.n_x / 2);
  const LocalFrame frame({d.lon_deg[centre], d.lat_deg[centre]});
  Result<GriddedCurrentField> built = GriddedCurrentField::Create(data, frame);
  ASSERT_TRUE(built.ok()) << built.status().ToString();
  const GriddedCurrentField& field = built.value();
  double worst = 0.0;
  std::size_t checked = 0;
  for (const std::size_t n : {std::size_t{0}, d.n_time() - 1}) {
    for (std::size_t y = 1; y + 1 < d.n_y; ++y) {
      for (std::size_t x = 1; x + 1 < d.n_x; ++x) {
        if (!d.IsWater(0, y, x)) continue;
        const std::size_t c = d.CellIndex(y, x);
        const LonLat ll{d.lon_deg[c], d.lat_deg[c]};
        const Vec2 got = field.Velocity(frame.ToLocal(ll), 0.0, d.time_unix_s[n]);
        ASSERT_FALSE(std::isnan(got.x())) << y << " " << x;
        const Vec2 expected = LocalVelocity(
            frame, ll, Vec2(d.u_mps[d.Index(n, 0, y, x)], d.v_mps[d.Index(n, 0, y, x)]));
        const double error = MaxAbsDifference(got, expected);
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-5) << y << " " << x;  // measured worst 3.4e-6
        ++checked;
      }
    }
  }
  std::cout << "Arctic20: " << checked << " interior water cell centres, worst " << worst
            << " m/s from the file's (u, v) in local axes\n";
  EXPECT_GT(checked, 5000U);
}

}  // namespace
}  // namespace zermelo::core
