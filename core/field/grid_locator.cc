#include "core/field/grid_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/LU>

#include "core/common/status_macros.h"

namespace zermelo::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kEdgeSamples = 64;
// A regular grid's axes with steps changing by at most this (relative) blend the index.
constexpr double kLargestIndexBlendStepChange =
    1e-3;  // points per grid edge when bounding a regular grid's image
// A quarter of a grid cell, and at most 2 km: the blend's position error grows as the square of
// the spacing over the Earth's radius, about 0.1 m at 2 km, and a quarter cell keeps it well
// below a cell's velocity change.
double LatticeSpacing(double cell_m) {
  return std::min(0.25 * cell_m, 2000.0);
}

double SmallestStep(const std::vector<double>& axis) {
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < axis.size(); ++i) step = std::min(step, axis[i + 1] - axis[i]);
  return step;
}

// The largest relative change between neighbouring steps of an axis.
double LargestStepChange(const std::vector<double>& axis) {
  double largest = 0.0;
  for (std::size_t i = 0; i + 2 < axis.size(); ++i) {
    const double step = axis[i + 1] - axis[i];
    largest = std::max(largest, std::abs((axis[i + 2] - axis[i + 1]) / step - 1.0));
  }
  return largest;
}

// x's fractional index on the axis, extrapolated past its ends with the end cells' widths (so
// that a blend of it near the edge still tells inside from outside).
double ExtrapolatedIndex(const InterpolationAxis& axis, double x) {
  std::size_t i = 0;
  double fraction = 0.0;
  axis.Locate(x, i, fraction);
  return static_cast<double>(i) + (x - axis.values()[i]) * axis.InverseWidth(i);
}

// (s, t) in the unit square with the bilinear blend of the quad's corners equal to q, by Newton
// from the centre; false when it does not converge or lands outside the quad.
bool InvertBilinear(const Vec2& p00, const Vec2& p10, const Vec2& p01, const Vec2& p11,
                    const Vec2& q, double& s, double& t) {
  const Vec2 e1 = p10 - p00;
  const Vec2 e2 = p01 - p00;
  const Vec2 e3 = p11 - p10 - p01 + p00;
  s = 0.5;
  t = 0.5;
  constexpr double kInside = 1e-9;
  for (int iteration = 0; iteration < 12; ++iteration) {
    const Vec2 residual = p00 + s * e1 + t * e2 + s * t * e3 - q;
    Eigen::Matrix2d jacobian;
    jacobian.col(0) = e1 + t * e3;
    jacobian.col(1) = e2 + s * e3;
    const double det = jacobian.determinant();
    if (!(std::abs(det) > 0.0)) return false;
    const Vec2 step = jacobian.inverse() * residual;
    s -= step.x();
    t -= step.y();
    if (step.squaredNorm() < 1e-24) break;
  }
  if (!(s >= -kInside && s <= 1.0 + kInside && t >= -kInside && t <= 1.0 + kInside)) return false;
  s = std::clamp(s, 0.0, 1.0);
  t = std::clamp(t, 0.0, 1.0);
  return true;
}

}  // namespace

Vec2 GridLocator::NodePosition(std::size_t col, std::size_t row) const {
  return bounds_.min + spacing_ * Vec2(static_cast<double>(col), static_cast<double>(row));
}

Result<GridLocator> GridLocator::MakeLattice(Box bounds, const std::optional<Box>& area,
                                             double spacing, const LocalFrame& frame) {
  if (area) {
    bounds.min = bounds.min.cwiseMax(area->min);
    bounds.max = bounds.max.cwiseMin(area->max);
    if (!(bounds.max.x() > bounds.min.x() && bounds.max.y() > bounds.min.y())) {
      return InvalidArgument("the mission area " + std::string(kNoOverlapReason));
    }
  }
  GridLocator locator;
  const Vec2 size = bounds.max - bounds.min;
  const auto nodes_along = [](double length, double step) {
    return static_cast<std::size_t>(std::ceil(length / step)) + 2;
  };
  const double area_nodes = (size.x() / spacing + 2.0) * (size.y() / spacing + 2.0);
  if (area_nodes > static_cast<double>(kMaxNodes)) {
    spacing *= std::sqrt(area_nodes / static_cast<double>(kMaxNodes)) * 1.01;
  }
  locator.spacing_ = spacing;
  locator.inv_spacing_ = 1.0 / spacing;
  locator.n_cols_ = nodes_along(size.x(), spacing);
  locator.n_rows_ = nodes_along(size.y(), spacing);
  locator.bounds_.min = bounds.min;
  locator.bounds_.max = bounds.min + spacing * Vec2(static_cast<double>(locator.n_cols_ - 1),
                                                    static_cast<double>(locator.n_rows_ - 1));
  locator.nodes_.assign(locator.n_cols_ * locator.n_rows_, Node{kNaN, kNaN});
  const auto coarse_count = [](std::size_t n) {
    return (n - 1 + kMatrixStride - 1) / kMatrixStride + 1;
  };
  locator.matrix_cols_ = coarse_count(locator.n_cols_);
  locator.matrix_rows_ = coarse_count(locator.n_rows_);
  locator.matrices_.resize(locator.matrix_cols_ * locator.matrix_rows_);
  for (std::size_t r = 0; r < locator.matrix_rows_; ++r) {
    for (std::size_t c = 0; c < locator.matrix_cols_; ++c) {
      // The last coarse node may lie a little past the lattice: the projection is defined there.
      const GeographicWithJacobian g = frame.ToGeographicWithJacobian(
          locator.NodePosition(c * kMatrixStride, r * kMatrixStride));
      const Vec2 metres_per_deg = MetresPerDegree(g.lon_lat.lat_deg);
      Eigen::Matrix2d a = g.jacobian_deg_per_m.inverse();
      a.col(0) /= metres_per_deg.x();
      a.col(1) /= metres_per_deg.y();
      locator.matrices_[r * locator.matrix_cols_ + c] = a;
    }
  }
  return locator;
}

Result<GridLocator> GridLocator::ForRegular(const std::vector<double>& lon_deg,
                                            const std::vector<double>& lat_deg,
                                            const LocalFrame& frame,
                                            const std::optional<Box>& area) {
  if (lon_deg.size() < 2 || lat_deg.size() < 2) {
    return InvalidArgument("a regular grid needs at least 2 longitudes and 2 latitudes");
  }
  // The image of the grid's boundary bounds the image of the grid.
  Box bounds{Vec2::Constant(std::numeric_limits<double>::infinity()),
             Vec2::Constant(-std::numeric_limits<double>::infinity())};
  const double lon0 = lon_deg.front();
  const double lon1 = lon_deg.back();
  const double lat0 = lat_deg.front();
  const double lat1 = lat_deg.back();
  for (int s = 0; s <= kEdgeSamples; ++s) {
    const double a = static_cast<double>(s) / kEdgeSamples;
    for (const LonLat& ll :
         {LonLat{lon0, lat0 + a * (lat1 - lat0)}, LonLat{lon1, lat0 + a * (lat1 - lat0)},
          LonLat{lon0 + a * (lon1 - lon0), lat0}, LonLat{lon0 + a * (lon1 - lon0), lat1}}) {
      const Vec2 p = frame.ToLocal(ll);
      bounds.min = bounds.min.cwiseMin(p);
      bounds.max = bounds.max.cwiseMax(p);
    }
  }
  const double widest_lat = std::max(std::abs(lat0), std::abs(lat1));
  const Vec2 metres_per_deg = MetresPerDegree(widest_lat);
  const double cell = std::min(SmallestStep(lon_deg) * metres_per_deg.x(),
                               SmallestStep(lat_deg) * MetresPerDegree(0.0).y());
  ASSIGN_OR_RETURN(GridLocator locator, MakeLattice(bounds, area, LatticeSpacing(cell), frame));
  locator.max_fx_ = lon_deg.size() - 1;
  locator.max_fy_ = lat_deg.size() - 1;
  locator.lon_ = InterpolationAxis(lon_deg);
  locator.lat_ = InterpolationAxis(lat_deg);
  // Near-uniform axes (as the files' float-rounded 1/12 degree axes are) blend the index itself,
  // as a curvilinear grid does: their kinks move a blended index by at most the relative step
  // change times a quarter of the lattice spacing in cells, under 1e-4 * 0.25 / 4 cells here.
  // Other axes blend lon/lat and locate each query on the axes, which keeps their kinks exact.
  locator.blends_lon_lat_ = std::max(LargestStepChange(lon_deg), LargestStepChange(lat_deg)) >
                            kLargestIndexBlendStepChange;
  // A grid node on the edge must survive the lattice blend's position error (about 0.1 m).
  locator.lon_slack_ = 1e-4 * SmallestStep(lon_deg);
  locator.lat_slack_ = 1e-4 * SmallestStep(lat_deg);
  locator.index_slack_ = 1e-4;
  for (std::size_t row = 0; row < locator.n_rows_; ++row) {
    for (std::size_t col = 0; col < locator.n_cols_; ++col) {
      const LonLat ll = frame.ToGeographic(locator.NodePosition(col, row));
      Node& node = locator.nodes_[row * locator.n_cols_ + col];
      node.gx = locator.blends_lon_lat_ ? ll.lon_deg : ExtrapolatedIndex(locator.lon_, ll.lon_deg);
      node.gy = locator.blends_lon_lat_ ? ll.lat_deg : ExtrapolatedIndex(locator.lat_, ll.lat_deg);
    }
  }
  locator.Finish();
  return locator;
}

Result<GridLocator> GridLocator::ForCurvilinear(std::size_t n_x, std::size_t n_y,
                                                const std::vector<double>& lon_deg,
                                                const std::vector<double>& lat_deg,
                                                const LocalFrame& frame,
                                                const std::optional<Box>& area) {
  if (n_x < 2 || n_y < 2 || lon_deg.size() != n_x * n_y || lat_deg.size() != n_x * n_y) {
    return InvalidArgument("a curvilinear grid needs at least 2 x 2 cell centres with lon/lat");
  }
  std::vector<Vec2> centres(n_x * n_y);
  Box bounds{Vec2::Constant(std::numeric_limits<double>::infinity()),
             Vec2::Constant(-std::numeric_limits<double>::infinity())};
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (!std::isfinite(lon_deg[c]) || !std::isfinite(lat_deg[c])) {
      return InvalidArgument("curvilinear grid has a non-finite cell position");
    }
    centres[c] = frame.ToLocal({lon_deg[c], lat_deg[c]});
    bounds.min = bounds.min.cwiseMin(centres[c]);
    bounds.max = bounds.max.cwiseMax(centres[c]);
  }
  // Half the median distance between neighbouring centres: the cells of one grid vary little.
  std::vector<double> steps;
  steps.reserve(2 * centres.size());
  for (std::size_t y = 0; y < n_y; ++y) {
    for (std::size_t x = 0; x < n_x; ++x) {
      if (x + 1 < n_x) steps.push_back((centres[y * n_x + x + 1] - centres[y * n_x + x]).norm());
      if (y + 1 < n_y) steps.push_back((centres[(y + 1) * n_x + x] - centres[y * n_x + x]).norm());
    }
  }
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  const double cell = steps[steps.size() / 2];
  if (!(cell > 0.0)) return InvalidArgument("curvilinear grid has coincident cell centres");
  ASSIGN_OR_RETURN(GridLocator locator, MakeLattice(bounds, area, LatticeSpacing(cell), frame));
  locator.max_fx_ = n_x - 1;
  locator.max_fy_ = n_y - 1;
  // Rasterise every quadrilateral onto the lattice nodes inside its bounding box.
  for (std::size_t y = 0; y + 1 < n_y; ++y) {
    for (std::size_t x = 0; x + 1 < n_x; ++x) {
      const Vec2& p00 = centres[y * n_x + x];
      const Vec2& p10 = centres[y * n_x + x + 1];
      const Vec2& p01 = centres[(y + 1) * n_x + x];
      const Vec2& p11 = centres[(y + 1) * n_x + x + 1];
      const Vec2 lo = p00.cwiseMin(p10).cwiseMin(p01).cwiseMin(p11);
      const Vec2 hi = p00.cwiseMax(p10).cwiseMax(p01).cwiseMax(p11);
      if ((hi.array() < locator.bounds_.min.array()).any() ||
          (lo.array() > locator.bounds_.max.array()).any()) {
        continue;  // outside the lattice (the mission area)
      }
      const Vec2 first = ((lo - locator.bounds_.min) * locator.inv_spacing_).array().ceil();
      const Vec2 last = ((hi - locator.bounds_.min) * locator.inv_spacing_).array().floor();
      for (auto row = static_cast<std::size_t>(std::max(first.y(), 0.0));
           row <= static_cast<std::size_t>(std::max(last.y(), 0.0)) && row < locator.n_rows_;
           ++row) {
        for (auto col = static_cast<std::size_t>(std::max(first.x(), 0.0));
             col <= static_cast<std::size_t>(std::max(last.x(), 0.0)) && col < locator.n_cols_;
             ++col) {
          double s = 0.0;
          double t = 0.0;
          if (!InvertBilinear(p00, p10, p01, p11, locator.NodePosition(col, row), s, t)) continue;
          Node& node = locator.nodes_[row * locator.n_cols_ + col];
          node.gx = static_cast<double>(x) + s;
          node.gy = static_cast<double>(y) + t;
        }
      }
    }
  }
  locator.Finish();
  return locator;
}

void GridLocator::Finish() {
  limits_.last_col = static_cast<double>(n_cols_ - 1);
  limits_.last_row = static_cast<double>(n_rows_ - 1);
  limits_.last_cell_col = static_cast<std::int64_t>(n_cols_ - 2);
  limits_.last_cell_row = static_cast<std::int64_t>(n_rows_ - 2);
  limits_.last_matrix_col = static_cast<std::int64_t>(matrix_cols_ - 2);
  limits_.last_matrix_row = static_cast<std::int64_t>(matrix_rows_ - 2);
  limits_.max_fx = static_cast<double>(max_fx_);
  limits_.max_fy = static_cast<double>(max_fy_);
  index_box_ = {Vec2::Constant(std::numeric_limits<double>::infinity()),
                Vec2::Constant(-std::numeric_limits<double>::infinity())};
  // Every located point is a blend of finite nodes, and so lies within their clamped indices.
  for (const Node& node : nodes_) {
    if (!std::isfinite(node.gx) || !std::isfinite(node.gy)) continue;
    Vec2 index(std::clamp(node.gx, 0.0, static_cast<double>(max_fx_)),
               std::clamp(node.gy, 0.0, static_cast<double>(max_fy_)));
    if (blends_lon_lat_) {
      std::size_t cell_x = 0;
      std::size_t cell_y = 0;
      double frac_x = 0.0;
      double frac_y = 0.0;
      lon_.Locate(node.gx, cell_x, frac_x);
      lat_.Locate(node.gy, cell_y, frac_y);
      index = Vec2(static_cast<double>(cell_x) + frac_x, static_cast<double>(cell_y) + frac_y);
    }
    index_box_.min = index_box_.min.cwiseMin(index);
    index_box_.max = index_box_.max.cwiseMax(index);
  }
}

}  // namespace zermelo::core
