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
// non-uniform axis are kept exact), the fractional index itself for a curvilinear grid or a
// regular one with near-uniform axes (see ForRegular). The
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

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/field/axis_interpolation.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {

// Filled by GridLocator::Locate; the matrices are left uninitialised until then (zeroing them on
// every current model call would cost as much as the blend).
struct GridLocation {
  double fx = 0.0;  // fractional column index, in [0, n_x - 1]
  double fy = 0.0;  // fractional row index, in [0, n_y - 1]
  // d(fx, fy) / d(x, y): row 0 is (d fx / dx, d fx / dy).
  Eigen::Matrix2d index_jacobian;
  // Local velocity = to_local * (east, north), and its derivatives along x and y.
  Eigen::Matrix2d to_local;
  Eigen::Matrix2d to_local_x;
  Eigen::Matrix2d to_local_y;
};

// The reason Create refuses an area that no cell of the grid reaches (callers that treat that
// as "no data here" rather than an error look for it).
inline constexpr std::string_view kNoOverlapReason = "does not overlap the forecast grid";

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
  // fy and to_local are filled. Defined below, inline: it runs on every current model call.
  bool Locate(const Vec2& p, bool derivatives, GridLocation& out) const;

  // The lattice's extent: every located point lies inside it.
  Box Bounds() const { return bounds_; }
  // The box in index space (fx, fy) that holds every located point's index; empty (min > max)
  // when no lattice node lies on the grid.
  Box IndexBox() const { return index_box_; }
  double spacing() const { return spacing_; }
  std::size_t BytesHeld() const {
    return nodes_.capacity() * sizeof(Node) + matrices_.capacity() * sizeof(Eigen::Matrix2d);
  }

 private:
  struct Node {
    double gx = 0.0;  // lon (regular grid) or fractional column (curvilinear); NaN: no data
    double gy = 0.0;  // lat or fractional row
  };
  // Index slack for a point on the grid's edge after the round-off of the lattice blend.
  static constexpr double kIndexSlack = 1e-7;

  GridLocator() = default;
  // A lattice covering `bounds` at about `spacing` (widened to respect kMaxNodes), with the
  // velocity matrix filled in from the frame; fx and fy are left NaN.
  static Result<GridLocator> MakeLattice(Box bounds, const std::optional<Box>& area, double spacing,
                                         const LocalFrame& frame);
  Vec2 NodePosition(std::size_t col, std::size_t row) const;
  // Fills limits_ and index_box_ once the nodes are set.
  void Finish();

  // Bounds of the hot path, precomputed in the types it compares and converts.
  struct Limits {
    double last_col = 0.0;  // n_cols_ - 1
    double last_row = 0.0;
    std::int64_t last_cell_col = 0;  // n_cols_ - 2
    std::int64_t last_cell_row = 0;
    std::int64_t last_matrix_col = 0;  // matrix_cols_ - 2
    std::int64_t last_matrix_row = 0;
    double max_fx = 0.0;  // max_fx_
    double max_fy = 0.0;
  };

  Box bounds_;
  Box index_box_;
  Limits limits_;
  double spacing_ = 0.0;
  double inv_spacing_ = 0.0;
  std::size_t n_cols_ = 0;
  std::size_t n_rows_ = 0;
  std::size_t max_fx_ = 0;  // n_x - 1 of the grid
  std::size_t max_fy_ = 0;
  bool blends_lon_lat_ = false;       // nodes hold lon/lat, turned into indices by lon_ and lat_
  double index_slack_ = kIndexSlack;  // how far past the grid's edge a blended index may lie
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

inline bool GridLocator::Locate(const Vec2& p, bool derivatives, GridLocation& out) const {
  const double lx = (p.x() - bounds_.min.x()) * inv_spacing_;  // in lattice cells
  const double ly = (p.y() - bounds_.min.y()) * inv_spacing_;
  if (!(lx >= 0.0 && lx <= limits_.last_col && ly >= 0.0 && ly <= limits_.last_row)) return false;
  // Plain locals, not structured bindings: clang 14 cannot capture those in the lambdas below.
  const CellSplit lattice_x = SplitCell(lx, limits_.last_cell_col);
  const CellSplit lattice_y = SplitCell(ly, limits_.last_cell_row);
  const std::size_t col = lattice_x.i;
  const std::size_t row = lattice_y.i;
  const double tx = lattice_x.fraction;
  const double ty = lattice_y.fraction;
  const Node& n00 = nodes_[row * n_cols_ + col];
  const Node& n10 = nodes_[row * n_cols_ + col + 1];
  const Node& n01 = nodes_[(row + 1) * n_cols_ + col];
  const Node& n11 = nodes_[(row + 1) * n_cols_ + col + 1];
  // NaN in any corner fails the range tests below.
  const double w00 = (1.0 - tx) * (1.0 - ty);
  const double w10 = tx * (1.0 - ty);
  const double w01 = (1.0 - tx) * ty;
  const double w11 = tx * ty;
  const auto blend = [&](double Node::*member) {
    return w00 * n00.*member + w10 * n10.*member + w01 * n01.*member + w11 * n11.*member;
  };
  const double gx = blend(&Node::gx);
  const double gy = blend(&Node::gy);
  std::size_t cell_x = 0;
  std::size_t cell_y = 0;
  double frac_x = 0.0;
  double frac_y = 0.0;
  if (blends_lon_lat_) {
    // NaN fails these tests too.
    if (!(gx >= lon_.front() - lon_slack_ && gx <= lon_.back() + lon_slack_ &&
          gy >= lat_.front() - lat_slack_ && gy <= lat_.back() + lat_slack_)) {
      return false;
    }
    lon_.Locate(gx, cell_x, frac_x);
    lat_.Locate(gy, cell_y, frac_y);
    out.fx = static_cast<double>(cell_x) + frac_x;
    out.fy = static_cast<double>(cell_y) + frac_y;
  } else {
    if (!(gx >= -index_slack_ && gx <= limits_.max_fx + index_slack_ && gy >= -index_slack_ &&
          gy <= limits_.max_fy + index_slack_)) {
      return false;
    }
    out.fx = std::clamp(gx, 0.0, limits_.max_fx);
    out.fy = std::clamp(gy, 0.0, limits_.max_fy);
  }
  const CellSplit matrix_x =
      SplitCell(lx * (1.0 / static_cast<double>(kMatrixStride)), limits_.last_matrix_col);
  const CellSplit matrix_y =
      SplitCell(ly * (1.0 / static_cast<double>(kMatrixStride)), limits_.last_matrix_row);
  const std::size_t mc = matrix_x.i;
  const std::size_t mr = matrix_y.i;
  const double ux = matrix_x.fraction;
  const double uy = matrix_y.fraction;
  const Eigen::Matrix2d& m00 = matrices_[mr * matrix_cols_ + mc];
  const Eigen::Matrix2d& m10 = matrices_[mr * matrix_cols_ + mc + 1];
  const Eigen::Matrix2d& m01 = matrices_[(mr + 1) * matrix_cols_ + mc];
  const Eigen::Matrix2d& m11 = matrices_[(mr + 1) * matrix_cols_ + mc + 1];
  out.to_local =
      (1.0 - ux) * (1.0 - uy) * m00 + ux * (1.0 - uy) * m10 + (1.0 - ux) * uy * m01 + ux * uy * m11;
  if (!derivatives) return true;
  // Derivatives of the bilinear blend along x (tx) and y (ty), per metre.
  const auto along_x = [&](double Node::*member) {
    return ((n10.*member - n00.*member) * (1.0 - ty) + (n11.*member - n01.*member) * ty) *
           inv_spacing_;
  };
  const auto along_y = [&](double Node::*member) {
    return ((n01.*member - n00.*member) * (1.0 - tx) + (n11.*member - n10.*member) * tx) *
           inv_spacing_;
  };
  out.index_jacobian << along_x(&Node::gx), along_y(&Node::gx), along_x(&Node::gy),
      along_y(&Node::gy);
  if (blends_lon_lat_) {
    // Degrees to index: the axis cell's inverse width.
    out.index_jacobian.row(0) *= lon_.InverseWidth(cell_x);
    out.index_jacobian.row(1) *= lat_.InverseWidth(cell_y);
  }
  const double per_matrix_cell = inv_spacing_ / static_cast<double>(kMatrixStride);
  out.to_local_x = ((m10 - m00) * (1.0 - uy) + (m11 - m01) * uy) * per_matrix_cell;
  out.to_local_y = ((m01 - m00) * (1.0 - ux) + (m11 - m10) * ux) * per_matrix_cell;
  return true;
}

}  // namespace zermelo::core
