#include "core/forecast/bathymetry_floor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include "core/common/safe_text.h"

namespace zermelo::core {
namespace {

// A node's cell: the polygon through the midpoints to its 8 neighbours (in index order round
// the node), as offsets from the node in degrees, longitude scaled by cos(latitude).
struct Cell {
  std::array<double, 8> x{};
  std::array<double, 8> y{};
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;  // its bounding box
};

// Ties on the cell's edge (a sample half-way between two nodes, as float axes round it) go to
// both cells: 1e-7 degrees, about a centimetre.
constexpr double kEdgeToleranceDeg = 1e-7;

bool OnSegment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax;
  const double dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy)) <= kEdgeToleranceDeg;
}

// Inside the polygon (crossing number) or on its edge.
bool InCell(const Cell& cell, double px, double py) {
  bool inside = false;
  for (std::size_t a = 0, b = cell.x.size() - 1; a < cell.x.size(); b = a++) {
    if (OnSegment(px, py, cell.x[a], cell.y[a], cell.x[b], cell.y[b])) return true;
    if ((cell.y[a] > py) != (cell.y[b] > py) &&
        px < (cell.x[b] - cell.x[a]) * (py - cell.y[a]) / (cell.y[b] - cell.y[a]) + cell.x[a]) {
      inside = !inside;
    }
  }
  return inside;
}

// The index range of `axis` (increasing) within [lo, hi]; false when none is. Bracket: the range
// of the samples either side of x instead (clamped).
bool Within(const std::vector<double>& axis, double lo, double hi, std::size_t& first,
            std::size_t& last) {
  const auto begin = axis.begin();
  first = static_cast<std::size_t>(std::lower_bound(begin, axis.end(), lo) - begin);
  const auto up = std::upper_bound(begin, axis.end(), hi);
  if (up == begin) return false;
  last = static_cast<std::size_t>(up - begin) - 1;
  return first <= last;
}
void Bracket(const std::vector<double>& axis, double x, std::size_t& first, std::size_t& last) {
  const auto begin = axis.begin();
  const auto up = std::upper_bound(begin, axis.end(), x);
  first = up == begin ? 0 : static_cast<std::size_t>(up - begin) - 1;
  last = std::min(first + 1, axis.size() - 1);
}

// The node's longitude moved by whole turns into the bathymetry's range, if it lies there.
bool IntoRange(const Bathymetry& b, double& lon) {
  for (const double shift : {0.0, 360.0, -360.0}) {
    const double l = lon + shift;
    if (l >= b.lon_deg.front() && l <= b.lon_deg.back()) {
      lon = l;
      return true;
    }
  }
  return false;
}

// Shallowest finite bathymetry value of the samples in the node's cell, or, when none lies in
// it (a bathymetry coarser than the forecast), of the four samples round the node; NaN when
// those are all fill values.
float Shallowest(const Bathymetry& b, double lon, double lat, const Cell& cell) {
  const double k = std::cos(lat * std::numbers::pi / 180.0);
  float best = std::numeric_limits<float>::infinity();
  bool any = false;
  std::size_t i0 = 0;
  std::size_t i1 = 0;
  std::size_t j0 = 0;
  std::size_t j1 = 0;
  const double tol = kEdgeToleranceDeg;
  if (k > 0.0 &&
      Within(b.lon_deg, lon + (cell.x_lo - tol) / k, lon + (cell.x_hi + tol) / k, i0, i1) &&
      Within(b.lat_deg, lat + cell.y_lo - tol, lat + cell.y_hi + tol, j0, j1)) {
    for (std::size_t j = j0; j <= j1; ++j) {
      const float* row = &b.depth_m[j * b.n_lon()];
      for (std::size_t i = i0; i <= i1; ++i) {
        if (!InCell(cell, (b.lon_deg[i] - lon) * k, b.lat_deg[j] - lat)) continue;
        any = true;
        if (row[i] < best) best = row[i];  // NaN never compares less
      }
    }
  }
  if (!any) {
    Bracket(b.lon_deg, lon, i0, i1);
    Bracket(b.lat_deg, lat, j0, j1);
    for (std::size_t j = j0; j <= j1; ++j) {
      for (std::size_t i = i0; i <= i1; ++i) best = std::min(best, b.depth_m[j * b.n_lon() + i]);
    }
  }
  return std::isfinite(best) ? best : std::numeric_limits<float>::quiet_NaN();
}

template <typename Data, typename LonLatOf>
ResampledFloor Resample(const Bathymetry& b, const Data& data, std::size_t nx, std::size_t ny,
                        const LonLatOf& lonlat_of) {
  ResampledFloor out;
  out.source = "the bathymetry " + QuoteText(b.path);
  const std::size_t cells = nx * ny;
  const bool own = data.floor_depth_m.size() == cells;
  out.depth_m.assign(cells, std::numeric_limits<float>::quiet_NaN());
  if (own) out.depth_m = data.floor_depth_m;
  out.covered.assign(cells, 0);
  out.from_file.assign(cells, 0);
  for (std::size_t y = 0; y < ny; ++y) {
    for (std::size_t x = 0; x < nx; ++x) {
      const std::size_t c = y * nx + x;
      const auto [node_lon, node_lat] = lonlat_of(x, y);
      double lon = node_lon;
      if (!IntoRange(b, lon) || node_lat < b.lat_deg.front() || node_lat > b.lat_deg.back()) {
        continue;
      }
      out.covered[c] = 1;
      if (data.water_mask[c] == 0) continue;  // land at the surface: no floor to give
      // The 8 neighbours in order round the node; one outside the grid is mirrored from the
      // one opposite.
      constexpr std::array<int, 8> kDx{1, 1, 0, -1, -1, -1, 0, 1};
      constexpr std::array<int, 8> kDy{0, 1, 1, 1, 0, -1, -1, -1};
      const double k = std::cos(node_lat * std::numbers::pi / 180.0);
      Cell cell;
      for (std::size_t n = 0; n < 8; ++n) {
        const auto inside = [&](int ox, int oy) {
          const auto xx = static_cast<std::ptrdiff_t>(x) + ox;
          const auto yy = static_cast<std::ptrdiff_t>(y) + oy;
          return xx >= 0 && yy >= 0 && xx < static_cast<std::ptrdiff_t>(nx) &&
                 yy < static_cast<std::ptrdiff_t>(ny);
        };
        int sx = kDx[n];
        int sy = kDy[n];
        double sign = 0.5;
        if (!inside(sx, sy)) {
          sx = -sx;
          sy = -sy;
          sign = -0.5;
        }
        if (!inside(sx, sy)) continue;  // a grid one node wide: leave the vertex at the node
        const auto [q_lon, q_lat] =
            lonlat_of(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(x) + sx),
                      static_cast<std::size_t>(static_cast<std::ptrdiff_t>(y) + sy));
        cell.x[n] = sign * std::remainder(q_lon - node_lon, 360.0) * k;
        cell.y[n] = sign * (q_lat - node_lat);
        cell.x_lo = std::min(cell.x_lo, cell.x[n]);
        cell.x_hi = std::max(cell.x_hi, cell.x[n]);
        cell.y_lo = std::min(cell.y_lo, cell.y[n]);
        cell.y_hi = std::max(cell.y_hi, cell.y[n]);
      }
      const float floor = Shallowest(b, lon, node_lat, cell);
      if (std::isnan(floor)) continue;  // only fill values: the forecast's own floor
      out.depth_m[c] = floor;
      out.from_file[c] = 1;
    }
  }
  return out;
}

struct LonLat2 {
  double lon;
  double lat;
};

}  // namespace

ResampledFloor ResampleFloor(const Bathymetry& bathymetry, const ForecastData& data) {
  return Resample(bathymetry, data, data.n_lon(), data.n_lat(), [&](std::size_t x, std::size_t y) {
    return LonLat2{data.lon_deg[x], data.lat_deg[y]};
  });
}

ResampledFloor ResampleFloor(const Bathymetry& bathymetry, const CurvilinearForecastData& data) {
  return Resample(bathymetry, data, data.n_x, data.n_y, [&](std::size_t x, std::size_t y) {
    return LonLat2{data.lon_deg[data.CellIndex(y, x)], data.lat_deg[data.CellIndex(y, x)]};
  });
}

}  // namespace zermelo::core
