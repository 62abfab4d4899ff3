#include "core/field/navigable_water.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <span>
#include <utility>

#include <boost/geometry/algorithms/disjoint.hpp>
#include <boost/geometry/algorithms/intersects.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "core/common/format.h"

namespace zermelo::core {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using Point = bg::model::point<double, 2, bg::cs::cartesian>;

constexpr double kMaxMinDepthM = 12000.0;      // deeper than any ocean
constexpr double kMaxCoastMarginM = 500000.0;  // wider than a mission's area
// Land nodes looked at beyond the window, in cells: a bound on the work a huge margin makes.
constexpr std::size_t kMaxMarginCells = 200;

std::size_t GridNx(const ForecastData& d) {
  return d.n_lon();
}
std::size_t GridNy(const ForecastData& d) {
  return d.n_lat();
}
std::size_t GridNx(const CurvilinearForecastData& d) {
  return d.n_x;
}
std::size_t GridNy(const CurvilinearForecastData& d) {
  return d.n_y;
}
LonLat NodeLonLat(const ForecastData& d, std::size_t x, std::size_t y) {
  return {d.lon_deg[x], d.lat_deg[y]};
}
LonLat NodeLonLat(const CurvilinearForecastData& d, std::size_t x, std::size_t y) {
  return {d.lon_deg[d.CellIndex(y, x)], d.lat_deg[d.CellIndex(y, x)]};
}

std::string Metres(double m) {
  return FormatNumber(m) + " m";
}
// A bound, written out in full ("500000 m", not "5e+05 m").
std::string Bound(double m) {
  return std::to_string(static_cast<std::int64_t>(m)) + " m";
}

}  // namespace

Status WaterLimits::Validate() const {
  if (!(min_depth_m >= 0.0 && min_depth_m <= kMaxMinDepthM)) {
    return InvalidArgument("min_depth_m: must be within 0.." + Bound(kMaxMinDepthM) + " (got " +
                           FormatNumber(min_depth_m) + ")");
  }
  if (!(coast_margin_m >= 0.0 && coast_margin_m <= kMaxCoastMarginM)) {
    return InvalidArgument("coast_margin_m: must be within 0.." + Bound(kMaxCoastMarginM) +
                           " (got " + FormatNumber(coast_margin_m) + ")");
  }
  return OkStatus();
}

Result<NavigableWater> NavigableWater::Build(const ForecastData& data,
                                             const GriddedCurrentField& field,
                                             const WaterLimits& limits,
                                             const ResampledFloor* file) {
  return BuildFrom(data, field, limits, file);
}

Result<NavigableWater> NavigableWater::Build(const CurvilinearForecastData& data,
                                             const GriddedCurrentField& field,
                                             const WaterLimits& limits,
                                             const ResampledFloor* file) {
  return BuildFrom(data, field, limits, file);
}

template <typename Data>
Result<NavigableWater> NavigableWater::BuildFrom(const Data& data, const GriddedCurrentField& field,
                                                 const WaterLimits& limits,
                                                 const ResampledFloor* file) {
  if (Status s = limits.Validate(); !s.ok()) return s;
  const std::size_t nx = GridNx(data);
  const std::size_t ny = GridNy(data);
  const std::size_t cells = nx * ny;
  const std::size_t n_depth = data.n_depth();
  if (file != nullptr && (file->depth_m.size() != cells || file->covered.size() != cells ||
                          file->from_file.size() != cells)) {
    return InvalidArgument("bathymetry: resampled onto another grid than " + data.path);
  }
  const std::span<const float> floors =
      file != nullptr ? std::span<const float>(file->depth_m) : data.floor_depth_m;
  const bool bathymetry = floors.size() == cells;
  const double deepest = data.depth_m.back();
  if (limits.min_depth_m > 0.0 && !bathymetry && limits.min_depth_m > deepest) {
    return InvalidArgument("min_depth_m: " + Metres(limits.min_depth_m) +
                           " is below the deepest level of " + data.path + " (" + Metres(deepest) +
                           "), which carries no bathymetry: it cannot tell where the sea floor "
                           "is that deep");
  }

  NavigableWater out;
  out.limits_ = limits;
  if (file != nullptr) out.floor_source_ = file->source;
  out.window_ = field.NodeWindow();
  const GridWindow& w = out.window_;
  const std::size_t n = w.n_x * w.n_y;
  out.blocked_.assign(n, 0);
  out.floor_m_.assign(n, std::numeric_limits<float>::quiet_NaN());
  out.floor_from_levels_.assign(n, 0);
  for (std::size_t wy = 0; wy < w.n_y; ++wy) {
    for (std::size_t wx = 0; wx < w.n_x; ++wx) {
      const std::size_t c = (w.y0 + wy) * nx + (w.x0 + wx);
      std::size_t k = 0;
      while (k < n_depth && data.water_mask[k * cells + c] != 0) ++k;
      if (k == 0) continue;  // land: the land mask refuses it already
      const std::size_t node = wy * w.n_x + wx;
      if (file != nullptr && file->covered[c] == 0) {
        const LonLat p = NodeLonLat(data, w.x0 + wx, w.y0 + wy);
        return InvalidArgument("bathymetry: " + file->source +
                               " does not cover the mission's area: its water node at lon " +
                               FormatNumber(p.lon_deg) + ", lat " + FormatNumber(p.lat_deg) +
                               " of " + data.path + " lies outside it");
      }
      if (file != nullptr && file->from_file[c] != 0) out.floor_from_levels_[node] = 2;
      if (bathymetry && std::isfinite(floors[c])) {
        out.floor_m_[node] = floors[c];
      } else {
        out.floor_m_[node] = static_cast<float>(data.depth_m[k - 1]);
        out.floor_from_levels_[node] = 1;
      }
      if (out.floor_m_[node] < limits.min_depth_m) out.blocked_[node] = 1;
    }
  }
  if (limits.coast_margin_m <= 0.0) return out;

  // Land nodes of the surface level, up to the margin beyond the window (cell size measured at
  // the window's middle: the grid's spacing changes slowly).
  const LocalFrame& frame = field.frame();
  const std::size_t mx = w.x0 + w.n_x / 2;
  const std::size_t my = w.y0 + w.n_y / 2;
  const Vec2 middle = frame.ToLocal(NodeLonLat(data, mx, my));
  double cell = std::numeric_limits<double>::infinity();
  if (mx + 1 < nx) {
    cell = std::min(cell, (frame.ToLocal(NodeLonLat(data, mx + 1, my)) - middle).norm());
  }
  if (my + 1 < ny) {
    cell = std::min(cell, (frame.ToLocal(NodeLonLat(data, mx, my + 1)) - middle).norm());
  }
  const std::size_t reach =
      std::isfinite(cell) && cell > 0.0
          ? std::min(kMaxMarginCells,
                     static_cast<std::size_t>(std::ceil(limits.coast_margin_m / cell)) + 1)
          : kMaxMarginCells;
  const std::size_t x_lo = w.x0 > reach ? w.x0 - reach : 0;
  const std::size_t y_lo = w.y0 > reach ? w.y0 - reach : 0;
  const std::size_t x_hi = std::min(nx, w.x0 + w.n_x + reach);
  const std::size_t y_hi = std::min(ny, w.y0 + w.n_y + reach);
  std::vector<Point> land;
  for (std::size_t y = y_lo; y < y_hi; ++y) {
    for (std::size_t x = x_lo; x < x_hi; ++x) {
      if (data.water_mask[y * nx + x] != 0) continue;
      const Vec2 p = frame.ToLocal(NodeLonLat(data, x, y));
      land.emplace_back(p.x(), p.y());
    }
  }
  out.coast_m_.assign(n, std::numeric_limits<float>::infinity());
  if (land.empty()) return out;
  const bgi::rtree<Point, bgi::quadratic<16>> tree(land.begin(), land.end());
  // The land nodes in the square of the margin round each node; none there: at least the margin
  // away (its distance stays infinite, never shown: only a refused node's is).
  std::vector<Point> near;
  const double margin = limits.coast_margin_m;
  for (std::size_t wy = 0; wy < w.n_y; ++wy) {
    for (std::size_t wx = 0; wx < w.n_x; ++wx) {
      const std::size_t node = wy * w.n_x + wx;
      if (std::isnan(out.floor_m_[node])) continue;  // land
      const Vec2 p = frame.ToLocal(NodeLonLat(data, w.x0 + wx, w.y0 + wy));
      near.clear();
      const bg::model::box<Point> square(Point(p.x() - margin, p.y() - margin),
                                         Point(p.x() + margin, p.y() + margin));
      tree.query(bgi::intersects(square), std::back_inserter(near));
      double d = std::numeric_limits<double>::infinity();
      for (const Point& l : near) {
        d = std::min(d, std::hypot(bg::get<0>(l) - p.x(), bg::get<1>(l) - p.y()));
      }
      out.coast_m_[node] = static_cast<float>(d);
      if (d < margin) out.blocked_[node] = 1;
    }
  }
  return out;
}

std::string NavigableWater::Reason(std::size_t x, std::size_t y) const {
  if (!Blocked(x, y)) return {};
  const std::size_t node = (y - window_.y0) * window_.n_x + (x - window_.x0);
  const double floor = floor_m_[node];
  if (floor < limits_.min_depth_m) {
    return "the sea floor there is " + Metres(std::round(floor)) + " deep (" +
           (floor_from_levels_[node] == 1   ? std::string("the forecast's deepest water level")
            : floor_from_levels_[node] == 2 ? floor_source_
                                            : std::string("the forecast's bathymetry")) +
           "), shallower than min_depth_m " + Metres(limits_.min_depth_m);
  }
  return "it is " + Metres(std::round(coast_m_[node])) + " from land, within coast_margin_m " +
         Metres(limits_.coast_margin_m);
}

NavigableWater::FloorCount NavigableWater::CountShallowerThan(double depth_m) const {
  FloorCount count;
  count.bathymetry = true;
  double shallowest = std::numeric_limits<double>::infinity();
  for (std::size_t node = 0; node < floor_m_.size(); ++node) {
    if (std::isnan(floor_m_[node])) continue;
    ++count.water;
    if (!(floor_m_[node] < depth_m)) continue;
    ++count.shallower;
    shallowest = std::min(shallowest, static_cast<double>(floor_m_[node]));
    if (floor_from_levels_[node] == 1) count.bathymetry = false;
  }
  if (count.shallower > 0) count.shallowest_m = shallowest;
  return count;
}

std::string NavigableWater::Describe() const {
  std::string text = "water";
  if (limits_.min_depth_m > 0.0) text += " at least " + Metres(limits_.min_depth_m) + " deep";
  if (limits_.min_depth_m > 0.0 && limits_.coast_margin_m > 0.0) text += " and";
  if (limits_.coast_margin_m > 0.0) {
    text += " at least " + Metres(limits_.coast_margin_m) + " from land";
  }
  return text + " (min_depth_m, coast_margin_m)";
}

}  // namespace zermelo::core
