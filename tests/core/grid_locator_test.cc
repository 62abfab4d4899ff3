#include "core/field/grid_locator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/forecast/curvilinear_reader.h"
#include "tests/core/gridded_test_util.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

using test_util::LocalVelocity;

constexpr double kStep = 1.0 / 12.0;  // degrees
constexpr double kLon0 = -127.0;
constexpr double kLat0 = 46.5;
constexpr int kNLon = 49;  // 4 degrees of longitude: 300 km at 47.5 N
constexpr int kNLat = 33;  // 2.67 degrees of latitude: 300 km

std::vector<double> Axis(double first, int n) {
  std::vector<double> axis;
  axis.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) axis.push_back(first + i * kStep);
  return axis;
}

// The exact fractional index of p on the regular test grid: the frame's inverse projection, then
// the position along the uniform axes.
Vec2 ExactIndex(const LocalFrame& frame, const Vec2& p) {
  const LonLat ll = frame.ToGeographic(p);
  return {(ll.lon_deg - kLon0) / kStep, (ll.lat_deg - kLat0) / kStep};
}

class RegularLocatorTest : public testing::Test {
 protected:
  RegularLocatorTest()
      : frame_({-125.0, 47.83}),
        locator_(GridLocator::ForRegular(Axis(kLon0, kNLon), Axis(kLat0, kNLat), frame_).value()) {}

  LocalFrame frame_;
  GridLocator locator_;
};

TEST_F(RegularLocatorTest, IndexMatchesTheExactInverseProjection) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> lon(kLon0, kLon0 + (kNLon - 1) * kStep);
  std::uniform_real_distribution<double> lat(kLat0, kLat0 + (kNLat - 1) * kStep);
  double worst_cells = 0.0;
  double worst_m = 0.0;
  int located = 0;
  for (int s = 0; s < 10000; ++s) {
    const Vec2 p = frame_.ToLocal({lon(rng), lat(rng)});
    GridLocation loc;
    if (!locator_.Locate(p, false, loc)) continue;
    ++located;
    const Vec2 exact = ExactIndex(frame_, p);
    const Vec2 error(loc.fx - exact.x(), loc.fy - exact.y());
    worst_cells = std::max(worst_cells, error.cwiseAbs().maxCoeff());
    const Vec2 metres_per_deg = MetresPerDegree(frame_.ToGeographic(p).lat_deg);
    worst_m = std::max(worst_m, (kStep * error.cwiseProduct(metres_per_deg)).norm());
  }
  std::cout << "regular 1/12 deg grid, lattice spacing " << locator_.spacing()
            << " m: worst index error " << worst_cells << " cells, " << worst_m << " m\n";
  EXPECT_EQ(located, 10000);  // every point inside the grid is located
  // Measured: 5.6e-6 cells, 0.052 m (lattice 1.5 km).
  EXPECT_LT(worst_m, 0.07);
  EXPECT_LT(worst_cells, 8e-6);
}

TEST_F(RegularLocatorTest, VelocityMatrixMatchesParticleSteps) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> lon(kLon0, kLon0 + (kNLon - 1) * kStep);
  std::uniform_real_distribution<double> lat(kLat0, kLat0 + (kNLat - 1) * kStep);
  double worst = 0.0;
  double largest_turn = 0.0;
  for (int s = 0; s < 2000; ++s) {
    const Vec2 p = frame_.ToLocal({lon(rng), lat(rng)});
    GridLocation loc;
    ASSERT_TRUE(locator_.Locate(p, false, loc));
    const LonLat ll = frame_.ToGeographic(p);
    Eigen::Matrix2d expected;
    expected << LocalVelocity(frame_, ll, Vec2(1.0, 0.0)),
        LocalVelocity(frame_, ll, Vec2(0.0, 1.0));
    worst = std::max(worst, (loc.to_local - expected).cwiseAbs().maxCoeff());
    largest_turn = std::max(largest_turn, std::abs(expected(1, 0)));
  }
  std::cout << "velocity matrix: worst error " << worst << ", largest off-diagonal " << largest_turn
            << "\n";
  // The matrix turns by the meridian convergence (about 0.02 at 2 degrees of longitude): the
  // comparison is not trivially against the identity.
  EXPECT_GT(largest_turn, 0.01);
  // Exact every 8 lattice nodes and blended between (GridLocator::MakeLattice): measured 5.8e-7,
  // 0.6 micrometres per second on a 1 m/s current.
  EXPECT_LT(worst, 1e-6);
}

TEST_F(RegularLocatorTest, IndexJacobianMatchesDifferencesOfLocate) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> lon(kLon0 + 0.1, kLon0 + (kNLon - 1) * kStep - 0.1);
  std::uniform_real_distribution<double> lat(kLat0 + 0.1, kLat0 + (kNLat - 1) * kStep - 0.1);
  constexpr double kH = 0.5;  // metres
  const double spacing = locator_.spacing();
  const Vec2 origin = locator_.Bounds().min;
  double worst_difference = 0.0;
  double worst_exact = 0.0;
  int checked = 0;
  for (int s = 0; s < 2000; ++s) {
    const Vec2 p = frame_.ToLocal({lon(rng), lat(rng)});
    // The blend is bilinear inside a lattice cell: skip steps that cross a lattice line.
    const Vec2 in_cell = (p - origin) / spacing;
    const Vec2 frac = in_cell - in_cell.array().floor().matrix();
    if (frac.minCoeff() < 2.0 * kH / spacing || frac.maxCoeff() > 1.0 - 2.0 * kH / spacing) {
      continue;
    }
    GridLocation loc;
    ASSERT_TRUE(locator_.Locate(p, true, loc));
    Eigen::Matrix2d numeric;
    for (int c = 0; c < 2; ++c) {
      const Vec2 h = kH * Vec2::Unit(c);
      GridLocation ahead;
      GridLocation behind;
      ASSERT_TRUE(locator_.Locate(p + h, false, ahead));
      ASSERT_TRUE(locator_.Locate(p - h, false, behind));
      numeric(0, c) = (ahead.fx - behind.fx) / (2.0 * kH);
      numeric(1, c) = (ahead.fy - behind.fy) / (2.0 * kH);
    }
    const double scale = loc.index_jacobian.cwiseAbs().maxCoeff();
    worst_difference =
        std::max(worst_difference, (loc.index_jacobian - numeric).cwiseAbs().maxCoeff() / scale);
    // Against the exact derivative of the exact index: the inverse projection's Jacobian.
    const Eigen::Matrix2d exact = frame_.ToGeographicWithJacobian(p).jacobian_deg_per_m / kStep;
    worst_exact = std::max(worst_exact, (loc.index_jacobian - exact).cwiseAbs().maxCoeff() / scale);
    ++checked;
  }
  std::cout << checked << " points: index Jacobian vs central differences " << worst_difference
            << ", vs the exact Jacobian " << worst_exact << " (relative)\n";
  EXPECT_GT(checked, 1000);
  // Measured: 3e-9 (round-off of the differences) and 8.9e-5 (the blend's first-order error).
  EXPECT_LT(worst_difference, 1e-8);
  EXPECT_LT(worst_exact, 1.5e-4);
}

TEST_F(RegularLocatorTest, PointsOffTheGridAreNotLocated) {
  // Random points over the lattice and beyond; whichever are off the grid by more than a
  // thousandth of a cell must fail, and whichever are inside by as much must succeed.
  const Box bounds = locator_.Bounds();
  const Vec2 margin = 0.1 * (bounds.max - bounds.min);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> x(bounds.min.x() - margin.x(),
                                           bounds.max.x() + margin.x());
  std::uniform_real_distribution<double> y(bounds.min.y() - margin.y(),
                                           bounds.max.y() + margin.y());
  int outside = 0;
  int inside = 0;
  for (int s = 0; s < 10000; ++s) {
    const Vec2 p(x(rng), y(rng));
    const Vec2 exact = ExactIndex(frame_, p);
    const double out_by =
        std::max({-exact.x(), exact.x() - (kNLon - 1), -exact.y(), exact.y() - (kNLat - 1)});
    GridLocation loc;
    const bool located = locator_.Locate(p, false, loc);
    if (out_by > 1e-3) {
      ++outside;
      EXPECT_FALSE(located) << p.transpose() << " is off the grid by " << out_by << " cells";
    } else if (out_by < -1e-3) {
      ++inside;
      EXPECT_TRUE(located) << p.transpose();
    }
  }
  EXPECT_GT(outside, 2000);
  EXPECT_GT(inside, 2000);
  GridLocation loc;
  EXPECT_FALSE(locator_.Locate(Vec2(1e7, 0.0), true, loc));
  EXPECT_FALSE(locator_.Locate(frame_.ToLocal({kLon0 - 0.3 * kStep, 47.5}), false, loc));
  EXPECT_FALSE(
      locator_.Locate(frame_.ToLocal({-125.0, kLat0 + (kNLat - 1 + 0.3) * kStep}), false, loc));
}

TEST_F(RegularLocatorTest, NonFinitePointsAreNotLocated) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  GridLocation loc;
  EXPECT_FALSE(locator_.Locate(Vec2(kNaN, 0.0), true, loc));
  EXPECT_FALSE(locator_.Locate(Vec2(0.0, kNaN), false, loc));
  EXPECT_FALSE(locator_.Locate(Vec2(kNaN, kNaN), false, loc));
  EXPECT_FALSE(locator_.Locate(Vec2(kInf, 0.0), false, loc));
  EXPECT_FALSE(locator_.Locate(Vec2(0.0, -kInf), true, loc));
  EXPECT_TRUE(locator_.Locate(Vec2(0.0, 0.0), true, loc));  // the centre is inside
}

TEST(GridLocatorTest, RejectsTooSmallGrids) {
  const LocalFrame frame({0.0, 0.0});
  EXPECT_FALSE(GridLocator::ForRegular({0.0}, {0.0, 1.0}, frame).ok());
  EXPECT_FALSE(GridLocator::ForCurvilinear(1, 2, {0.0, 0.0}, {0.0, 1.0}, frame).ok());
  EXPECT_FALSE(GridLocator::ForCurvilinear(2, 2, {0.0, 0.1, 0.0}, {0.0, 0.0, 0.1}, frame).ok());
}

// A curvilinear grid like ROMS Nordic: a regular 4 km grid rotated 40 degrees in the local
// metres of `grid_frame`, its cell centres converted to lon/lat. The locator is built in another
// frame 60 km away, so its quadrilaterals are not exact parallelograms.
struct RotatedGrid {
  static constexpr std::size_t kNx = 40;
  static constexpr std::size_t kNy = 30;
  static constexpr double kCellM = 4000.0;
  static constexpr double kAngle = 40.0 * std::numbers::pi / 180.0;

  LocalFrame grid_frame{{14.0, 67.3}};
  Vec2 origin{-70e3, -60e3};
  std::vector<double> lon;
  std::vector<double> lat;

  RotatedGrid() {
    for (std::size_t y = 0; y < kNy; ++y) {
      for (std::size_t x = 0; x < kNx; ++x) {
        const LonLat ll =
            grid_frame.ToGeographic(Position(static_cast<double>(x), static_cast<double>(y)));
        lon.push_back(ll.lon_deg);
        lat.push_back(ll.lat_deg);
      }
    }
  }
  // Where fractional index (fx, fy) lies in grid_frame.
  Vec2 Position(double fx, double fy) const {
    const Eigen::Rotation2Dd rotation(kAngle);
    return origin + rotation * Vec2(fx * kCellM, fy * kCellM);
  }
  // The exact inverse: grid_frame metres to the fractional index.
  Vec2 Index(const Vec2& in_grid_frame) const {
    const Eigen::Rotation2Dd rotation(-kAngle);
    return rotation * (in_grid_frame - origin) / kCellM;
  }
};

TEST(GridLocatorTest, CurvilinearRotatedGridMatchesTheExactInverse) {
  const RotatedGrid grid;
  const LocalFrame frame({14.8, 67.6});  // about 45 km east and 35 km north of grid_frame's centre
  const Result<GridLocator> built =
      GridLocator::ForCurvilinear(RotatedGrid::kNx, RotatedGrid::kNy, grid.lon, grid.lat, frame);
  ASSERT_TRUE(built.ok()) << built.status().ToString();
  const GridLocator& locator = built.value();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> fx(0.5, RotatedGrid::kNx - 1.5);
  std::uniform_real_distribution<double> fy(0.5, RotatedGrid::kNy - 1.5);
  double worst = 0.0;
  for (int s = 0; s < 10000; ++s) {
    const Vec2 index(fx(rng), fy(rng));
    const Vec2 p = frame.ToLocal(grid.grid_frame.ToGeographic(grid.Position(index.x(), index.y())));
    GridLocation loc;
    ASSERT_TRUE(locator.Locate(p, false, loc)) << index.transpose();
    // The exact index of p itself (not of `index`: ToLocal and ToGeographic round-trip to ~nm).
    const Vec2 exact = grid.Index(grid.grid_frame.ToLocal(frame.ToGeographic(p)));
    worst = std::max(worst, std::max(std::abs(loc.fx - exact.x()), std::abs(loc.fy - exact.y())));
  }
  std::cout << "rotated curvilinear grid (4 km cells, lattice " << locator.spacing()
            << " m): worst index error " << worst << " cells (" << worst * RotatedGrid::kCellM
            << " m)\n";
  EXPECT_LT(worst, 1e-6);  // measured 3.9e-7 cells

  // Off the rotated grid: beyond each edge by 0.3 cells (1.2 km, more than a lattice spacing),
  // and the corner of the lattice's bounding box, which the rotated grid does not cover.
  GridLocation loc;
  const auto at = [&](double x, double y) {
    return frame.ToLocal(grid.grid_frame.ToGeographic(grid.Position(x, y)));
  };
  EXPECT_FALSE(locator.Locate(at(-0.3, 10.0), false, loc));
  EXPECT_FALSE(locator.Locate(at(RotatedGrid::kNx - 0.7, 10.0), false, loc));
  EXPECT_FALSE(locator.Locate(at(20.0, -0.3), false, loc));
  EXPECT_FALSE(locator.Locate(at(20.0, RotatedGrid::kNy - 0.7), false, loc));
  const Box bounds = locator.Bounds();
  EXPECT_FALSE(locator.Locate(bounds.min + Vec2(1000.0, 1000.0), false, loc));
  EXPECT_FALSE(locator.Locate(bounds.max - Vec2(1000.0, 1000.0), false, loc));
  EXPECT_TRUE(locator.Locate(at(20.0, 15.0), false, loc));

  // The index Jacobian against central differences of Locate (inside lattice cells) and of the
  // exact inverse map.
  constexpr double kH = 0.5;
  double worst_difference = 0.0;
  double worst_exact = 0.0;
  int checked = 0;
  for (int s = 0; s < 2000; ++s) {
    const Vec2 p = at(fx(rng), fy(rng));
    const Vec2 lattice = (p - bounds.min) / locator.spacing();
    const Vec2 frac = lattice - lattice.array().floor().matrix();
    if (frac.minCoeff() < 2.0 * kH / locator.spacing() ||
        frac.maxCoeff() > 1.0 - 2.0 * kH / locator.spacing()) {
      continue;
    }
    GridLocation here;
    ASSERT_TRUE(locator.Locate(p, true, here));
    Eigen::Matrix2d numeric;
    Eigen::Matrix2d exact;
    for (int c = 0; c < 2; ++c) {
      const Vec2 h = kH * Vec2::Unit(c);
      GridLocation ahead;
      GridLocation behind;
      ASSERT_TRUE(locator.Locate(p + h, false, ahead));
      ASSERT_TRUE(locator.Locate(p - h, false, behind));
      numeric.col(c) = Vec2(ahead.fx - behind.fx, ahead.fy - behind.fy) / (2.0 * kH);
      const Vec2 exact_ahead = grid.Index(grid.grid_frame.ToLocal(frame.ToGeographic(p + h)));
      const Vec2 exact_behind = grid.Index(grid.grid_frame.ToLocal(frame.ToGeographic(p - h)));
      exact.col(c) = (exact_ahead - exact_behind) / (2.0 * kH);
    }
    const double scale = 1.0 / RotatedGrid::kCellM;  // the Jacobian's entries are at most this
    worst_difference =
        std::max(worst_difference, (here.index_jacobian - numeric).cwiseAbs().maxCoeff() / scale);
    worst_exact =
        std::max(worst_exact, (here.index_jacobian - exact).cwiseAbs().maxCoeff() / scale);
    ++checked;
  }
  std::cout << checked << " points: curvilinear index Jacobian vs central differences "
            << worst_difference << ", vs the exact map " << worst_exact
            << " (relative to 1 / cell)\n";
  EXPECT_GT(checked, 1000);
  // Measured: 6.3e-11 and 1.1e-6.
  EXPECT_LT(worst_difference, 1e-9);
  EXPECT_LT(worst_exact, 3e-6);
}

// Every cell centre of a real curvilinear file located back to its own index. Cell centres on
// the grid's outer edge lie on the boundary of the located area (which stops up to a lattice
// spacing inside it), so only interior centres must be located; edge ones that are located are
// checked too.
void CheckCellCentres(const std::string& name, double tolerance_cells) {
  const auto loaded = test_util::ReadOceanFile(
      name, [](const std::string& path) { return ReadCurvilinearForecast(path); });
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const CurvilinearForecastData& d = loaded->value();
  const std::size_t centre = d.CellIndex(d.n_y / 2, d.n_x / 2);
  const LocalFrame frame({d.lon_deg[centre], d.lat_deg[centre]});
  const Result<GridLocator> built =
      GridLocator::ForCurvilinear(d.n_x, d.n_y, d.lon_deg, d.lat_deg, frame);
  ASSERT_TRUE(built.ok()) << built.status().ToString();
  double worst = 0.0;
  std::size_t edge_located = 0;
  std::size_t edge_total = 0;
  for (std::size_t y = 0; y < d.n_y; ++y) {
    for (std::size_t x = 0; x < d.n_x; ++x) {
      const std::size_t c = d.CellIndex(y, x);
      GridLocation loc;
      const bool located = built->Locate(frame.ToLocal({d.lon_deg[c], d.lat_deg[c]}), false, loc);
      const bool edge = x == 0 || y == 0 || x + 1 == d.n_x || y + 1 == d.n_y;
      if (edge) {
        ++edge_total;
        edge_located += located ? 1 : 0;
      } else {
        EXPECT_TRUE(located) << name << " cell (" << y << ", " << x << ")";
      }
      if (!located) continue;
      const double error = std::max(std::abs(loc.fx - static_cast<double>(x)),
                                    std::abs(loc.fy - static_cast<double>(y)));
      worst = std::max(worst, error);
      EXPECT_LT(error, tolerance_cells) << name << " cell (" << y << ", " << x << ")";
    }
  }
  std::cout << name << ": " << d.n_x << " x " << d.n_y << " cell centres, lattice "
            << built->spacing() << " m, worst index error " << worst << " cells; " << edge_located
            << " of " << edge_total << " edge centres located\n";
}

TEST(GridLocatorTest, NordicCellCentresLocateToTheirIndex) {
  // Measured 5.1e-4 cells: the packed (short) lon_rho/lat_rho make the grid slightly rough.
  CheckCellCentres("Nordic_subset.nc", 1e-3);
}

TEST(GridLocatorTest, WcofsCellCentresLocateToTheirIndex) {
  CheckCellCentres("WCOFS_subset.nc", 5e-5);  // measured 2.2e-5 cells
}

TEST(GridLocatorTest, Arctic20CellCentresLocateToTheirIndex) {
  CheckCellCentres("Arctic20_1to5Feb_2016.nc", 2e-5);  // measured 9.3e-6 cells
}

}  // namespace
}  // namespace zermelo::core
