// GridLocator: from a point in a LocalFrame (metres) to where it lies in a forecast grid, in
// constant time, for regular lon/lat and curvilinear grids alike.
//
// Why a table: inverting the projection (and, for a curvilinear grid, searching the cell) on
// every current model call costs about a microsecond; the planner makes millions of calls. At
// load time the locator samples, on a regular lattice in local metres, where each lattice node
// lies in the grid and the matrix that turns (east, north) velocities into local (x, y)
// velocities. A query blends the four lattice nodes around it bilinearly: a few nanoseconds, and
// continuous everywhere. What is blended is a smooth function of position: lon/lat for a
// regular grid (turned into the fractional index by its axes afterwards, so that the kinks of a
// non-uniform axis are kept exact), the fractional index itself for a curvilinear grid. The
// lattice spacing is a quarter of the smallest grid cell and at most 2 km (coarser only past
// kMaxNodes), so the position error of the blend is about 0.1 m (measured in the tests).
//
// The velocity matrix: a current (east, north) in m/s moves a particle at (d lon / dt, d lat / dt)
// = (east / m_lon, north / m_lat) degrees per second; in the local frame that is J^-1 times it,
// J = d(lon, lat) / d(x, y). So to_local = J^-1 diag(1 / m_lon, 1 / m_lat): the identity at the
// frame's centre, a rotation by the meridian convergence (plus the projection's small scale
// error) away from it.
//
// A curvilinear grid's cells are the quadrilaterals between four neighbouring cell centres; a
// lattice node inside one gets its index by inverting the bilinear map of that quadrilateral
// (Newton). Lattice nodes outside every cell hold no data, so the located area stops up to one
// lattice spacing inside the outermost cell centres. Immutable after construction; every method
// is const and safe to call from many threads at once.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/field/axis_interpolation.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {

struct GridLocation {
  double fx = 0.0;  // fractional column index, in [0, n_x - 1]
  double fy = 0.0;  // fractional row index, in [0, n_y - 1]
  // d(fx, fy) / d(x, y): row 0 is (d fx / dx, d fx / dy).
  Eigen::Matrix2d index_jacobian = Eigen::Matrix2d::Zero();
  // Local velocity = to_local * (east, north), and its derivatives along x and y.
  Eigen::Matrix2d to_local = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d to_local_x = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d to_local_y = Eigen::Matrix2d::Zero();
};

class GridLocator {
 public:
  // The largest lattice: 2^21 nodes of 16 bytes (32 MB); coarser spacing beyond that.
  static constexpr std::size_t kMaxNodes = std::size_t{1} << 21;

  // A regular grid: lon_deg (within -180..180) and lat_deg strictly increasing, at least 2 each.
  // With `area` (local metres) the lattice covers only its overlap with the grid: a mission needs
  // its own neighbourhood, not the whole file (INVALID_ARGUMENT when they do not overlap).
  static Result<GridLocator> ForRegular(const std::vector<double>& lon_deg,
                                        const std::vector<double>& lat_deg, const LocalFrame& frame,
                                        const std::optional<Box>& area = std::nullopt);
  // A curvilinear grid of n_y rows by n_x columns of cell centres, lon/lat [y][x].
  static Result<GridLocator> ForCurvilinear(std::size_t n_x, std::size_t n_y,
                                            const std::vector<double>& lon_deg,
                                            const std::vector<double>& lat_deg,
                                            const LocalFrame& frame,
                                            const std::optional<Box>& area = std::nullopt);

  // False outside the located area (or for a non-finite p). With derivatives = false only fx,
  // fy and to_local are filled.
  bool Locate(const Vec2& p, bool derivatives, GridLocation& out) const;

  // The lattice's extent: every located point lies inside it.
  Box Bounds() const { return bounds_; }
  double spacing() const { return spacing_; }
  std::size_t BytesHeld() const {
    return nodes_.capacity() * sizeof(Node) + matrices_.capacity() * sizeof(Eigen::Matrix2d);
  }

 private:
  struct Node {
    double gx = 0.0;   // lon (regular grid) or fractional column (curvilinear); NaN: no data
    double gy = 0.0;   // lat or fractional row
    double a00 = 1.0;  // to_local, row-major
    double a01 = 0.0;
    double a10 = 0.0;
    double a11 = 1.0;
  };

  GridLocator() = default;
  // A lattice covering `bounds` at about `spacing` (widened to respect kMaxNodes), with the
  // velocity matrix filled in from the frame; fx and fy are left NaN.
  static Result<GridLocator> MakeLattice(Box bounds, const std::optional<Box>& area, double spacing,
                                         const LocalFrame& frame);
  Vec2 NodePosition(std::size_t col, std::size_t row) const;

  Box bounds_;
  double spacing_ = 0.0;
  double inv_spacing_ = 0.0;
  std::size_t n_cols_ = 0;
  std::size_t n_rows_ = 0;
  std::size_t max_fx_ = 0;  // n_x - 1 of the grid
  std::size_t max_fy_ = 0;
  bool regular_ = false;  // nodes hold lon/lat, turned into indices by these axes
  InterpolationAxis lon_;
  InterpolationAxis lat_;
  double lon_slack_ = 0.0;
  double lat_slack_ = 0.0;
  std::vector<Node> nodes_;  // [row][col]
  // The velocity matrix changes on the scale of the Earth's radius: it is kept on a coarser
  // lattice, every kMatrixStride nodes (relative blend error 6e-7 at 2 km spacing), small enough
  // to stay in cache.
  static constexpr std::size_t kMatrixStride = 8;
  std::vector<Eigen::Matrix2d> matrices_;  // [row][col] of the coarse lattice
  std::size_t matrix_cols_ = 0;
  std::size_t matrix_rows_ = 0;
};

}  // namespace zermelo::core
