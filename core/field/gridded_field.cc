#include "core/field/gridded_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace zermelo::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kEdgeSamples = 64;  // per edge, for Domain() and SpeedBound()

CurrentSample NaNSample() {
  return {Vec2(kNaN, kNaN), {kNaN, kNaN, kNaN, kNaN}};
}

bool StrictlyIncreasing(const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return false;
    if (i > 0 && !(values[i] > values[i - 1])) return false;
  }
  return true;
}

// The bilinear weights of one depth level renormalised over its water corners, and their
// derivatives with respect to the cell fractions (fx along lon, fy along lat). Corners are
// 0 = (i, j), 1 = (i + 1, j), 2 = (i, j + 1), 3 = (i + 1, j + 1).
struct LevelWeights {
  std::array<bool, 4> water{};
  std::array<double, 4> r{};
  std::array<double, 4> r_x{};
  std::array<double, 4> r_y{};
  bool any_water = false;
};

}  // namespace

void GriddedCurrentField::Axis::Locate(double x, std::size_t& i, double& fraction) const {
  const std::size_t n = values.size();
  if (n < 2) {
    i = 0;
    fraction = 0.0;
    return;
  }
  // The first guess is exact on a uniform axis; the loops correct it on a non-uniform one.
  double guess = (x - values.front()) * inv_mean_step;
  const auto last_cell = static_cast<double>(n - 2);
  if (!(guess > 0.0)) guess = 0.0;  // also NaN: never cast NaN to an integer
  if (guess > last_cell) guess = last_cell;
  i = static_cast<std::size_t>(guess);
  while (i + 2 < n && x > values[i + 1]) ++i;
  while (i > 0 && x < values[i]) --i;
  fraction = std::clamp((x - values[i]) * inv_width[i], 0.0, 1.0);
}

std::size_t GriddedCurrentField::Axis::Nearest(double x) const {
  std::size_t i = 0;
  double fraction = 0.0;
  Locate(x, i, fraction);
  return (values.size() > 1 && fraction >= 0.5) ? i + 1 : i;
}

GriddedCurrentField::Axis GriddedCurrentField::MakeAxis(const std::vector<double>& values) {
  Axis axis;
  axis.values = values;
  if (values.size() > 1) {
    axis.inv_width.reserve(values.size() - 1);
    for (std::size_t i = 0; i + 1 < values.size(); ++i) {
      axis.inv_width.push_back(1.0 / (values[i + 1] - values[i]));
    }
    axis.inv_mean_step = static_cast<double>(values.size() - 1) / (values.back() - values.front());
  } else {
    axis.inv_width.push_back(0.0);
  }
  const double slack = 1e-9 * (values.back() - values.front());
  axis.lower = values.front() - slack;
  axis.upper = values.back() + slack;
  return axis;
}

Result<GriddedCurrentField> GriddedCurrentField::Create(std::shared_ptr<const ForecastData> data,
                                                        const LocalFrame& frame) {
  if (data == nullptr) return InvalidArgument("GriddedCurrentField: no forecast data");
  const ForecastData& d = *data;
  const std::string where = "forecast '" + d.path + "': ";
  if (d.n_lon() < 2 || d.n_lat() < 2) {
    return InvalidArgument(where + "needs at least 2 longitudes and 2 latitudes");
  }
  if (d.n_depth() < 1 || d.n_time() < 1) {
    return InvalidArgument(where + "needs at least one depth and one time");
  }
  if (!StrictlyIncreasing(d.lon_deg) || !StrictlyIncreasing(d.lat_deg) ||
      !StrictlyIncreasing(d.depth_m) || !StrictlyIncreasing(d.time_unix_s)) {
    return InvalidArgument(where + "axes must be finite and strictly increasing");
  }
  if (d.lat_deg.front() <= -90.0 || d.lat_deg.back() >= 90.0) {
    return InvalidArgument(where + "lat_deg must lie inside (-90, 90)");
  }
  const std::size_t cells = d.n_lon() * d.n_lat() * d.n_depth();
  if (d.u_mps.size() != cells * d.n_time() || d.v_mps.size() != cells * d.n_time() ||
      d.water_mask.size() != cells) {
    return InvalidArgument(where + "u_mps, v_mps or water_mask do not match the axes");
  }
  return GriddedCurrentField(std::move(data), frame);
}

GriddedCurrentField::GriddedCurrentField(std::shared_ptr<const ForecastData> data,
                                         const LocalFrame& frame)
    : data_(std::move(data)),
      frame_(frame),
      lon_(MakeAxis(data_->lon_deg)),
      lat_(MakeAxis(data_->lat_deg)),
      depth_(MakeAxis(data_->depth_m)),
      time_(MakeAxis(data_->time_unix_s)) {
  // Inscribed box: each edge of the grid's image is a graph over the other coordinate (the west
  // edge is x = W(y), ...), so x >= max W, x <= min E, y >= max S, y <= min N lies inside.
  const double lon0 = lon_.values.front();
  const double lon1 = lon_.values.back();
  const double lat0 = lat_.values.front();
  const double lat1 = lat_.values.back();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  domain_.min = Vec2(-kInf, -kInf);
  domain_.max = Vec2(kInf, kInf);
  for (int s = 0; s <= kEdgeSamples; ++s) {
    const double a = static_cast<double>(s) / kEdgeSamples;
    const double lon = lon0 + a * (lon1 - lon0);
    const double lat = lat0 + a * (lat1 - lat0);
    domain_.min.x() = std::max(domain_.min.x(), frame_.ToLocal({lon0, lat}).x());
    domain_.max.x() = std::min(domain_.max.x(), frame_.ToLocal({lon1, lat}).x());
    domain_.min.y() = std::max(domain_.min.y(), frame_.ToLocal({lon, lat0}).y());
    domain_.max.y() = std::min(domain_.max.y(), frame_.ToLocal({lon, lat1}).y());
  }
}

template <bool kWithGradient>
CurrentSample GriddedCurrentField::Sample(const Vec2& p, double depth_m, double t) const {
  LonLat ll;
  Eigen::Matrix2d jacobian;
  if constexpr (kWithGradient) {
    const GeographicWithJacobian g = frame_.ToGeographicWithJacobian(p);
    ll = g.lon_lat;
    jacobian = g.jacobian_deg_per_m;
  } else {
    ll = frame_.ToGeographic(p);
  }
  if (!lon_.Contains(ll.lon_deg) || !lat_.Contains(ll.lat_deg) ||
      !(t >= time_.values.front() && t <= time_.values.back())) {
    return NaNSample();
  }
  const ForecastData& d = *data_;
  std::size_t i = 0;
  std::size_t j = 0;
  std::size_t k = 0;
  std::size_t n = 0;
  double fx = 0.0;
  double fy = 0.0;
  double fz = 0.0;
  double ft = 0.0;
  lon_.Locate(ll.lon_deg, i, fx);
  lat_.Locate(ll.lat_deg, j, fy);
  depth_.Locate(std::clamp(depth_m, depth_.values.front(), depth_.values.back()), k, fz);
  time_.Locate(t, n, ft);

  const std::array<double, 4> w = {(1.0 - fx) * (1.0 - fy), fx * (1.0 - fy), (1.0 - fx) * fy,
                                   fx * fy};
  const std::array<double, 4> w_x = {-(1.0 - fy), 1.0 - fy, -fy, fy};
  const std::array<double, 4> w_y = {-(1.0 - fx), -fx, 1.0 - fx, fx};
  const std::size_t nx = d.n_lon();
  const std::array<std::size_t, 4> offset = {0, 1, nx, nx + 1};

  const auto level_weights = [&](std::size_t level) {
    LevelWeights lw;
    const std::size_t mask0 = d.MaskIndex(level, j, i);
    double sum = 0.0;
    double sum_x = 0.0;
    double sum_y = 0.0;
    for (std::size_t c = 0; c < 4; ++c) {
      lw.water[c] = d.water_mask[mask0 + offset[c]] != 0;
      if (!lw.water[c]) continue;
      sum += w[c];
      sum_x += w_x[c];
      sum_y += w_y[c];
    }
    // sum == 0: the point lies on an edge or node whose corners are all land.
    if (!(sum > 0.0)) return lw;
    lw.any_water = true;
    const double inv_sum = 1.0 / sum;
    for (std::size_t c = 0; c < 4; ++c) {
      if (!lw.water[c]) continue;
      lw.r[c] = w[c] * inv_sum;
      if constexpr (kWithGradient) {
        // d/df (w / S) = (w' - (w / S) S') / S.
        lw.r_x[c] = (w_x[c] - lw.r[c] * sum_x) * inv_sum;
        lw.r_y[c] = (w_y[c] - lw.r[c] * sum_y) * inv_sum;
      }
    }
    return lw;
  };

  // Depth levels k and k + 1 with weights 1 - fz and fz. A dry deeper level (below the sea
  // floor) hands its weight to the water level above it; a dry upper level means land: NaN.
  std::array<LevelWeights, 2> levels;
  std::array<double, 2> level_weight = {1.0 - fz, d.n_depth() > 1 ? fz : 0.0};
  levels[0] = level_weights(k);
  if (level_weight[0] > 0.0 && !levels[0].any_water) return NaNSample();
  if (level_weight[1] > 0.0) {
    levels[1] = level_weights(k + 1);
    if (!levels[1].any_water) {
      if (!levels[0].any_water) return NaNSample();
      level_weight = {1.0, 0.0};
    }
  }
  const std::array<double, 2> time_weight = {1.0 - ft, ft};
  const std::size_t n_times = (d.n_time() > 1 && ft > 0.0) ? 2 : 1;

  double u = 0.0;
  double v = 0.0;
  double u_fx = 0.0;
  double u_fy = 0.0;
  double v_fx = 0.0;
  double v_fy = 0.0;
  for (std::size_t l = 0; l < 2; ++l) {
    if (level_weight[l] == 0.0) continue;
    const LevelWeights& lw = levels[l];
    for (std::size_t s = 0; s < n_times; ++s) {
      const double weight = level_weight[l] * time_weight[s];
      const std::size_t base = d.Index(n + s, k + l, j, i);
      for (std::size_t c = 0; c < 4; ++c) {
        if (!lw.water[c]) continue;  // land holds NaN: skip it, never multiply it by 0
        const double uc = weight * static_cast<double>(d.u_mps[base + offset[c]]);
        const double vc = weight * static_cast<double>(d.v_mps[base + offset[c]]);
        u += lw.r[c] * uc;
        v += lw.r[c] * vc;
        if constexpr (kWithGradient) {
          u_fx += lw.r_x[c] * uc;
          u_fy += lw.r_y[c] * uc;
          v_fx += lw.r_x[c] * vc;
          v_fy += lw.r_y[c] * vc;
        }
      }
    }
  }
  CurrentSample out;
  out.velocity = Vec2(u, v);
  if constexpr (kWithGradient) {
    // Chain rule: fraction -> degrees (1 / cell width) -> local metres (projection Jacobian).
    const double u_lon = u_fx * lon_.inv_width[i];
    const double u_lat = u_fy * lat_.inv_width[j];
    const double v_lon = v_fx * lon_.inv_width[i];
    const double v_lat = v_fy * lat_.inv_width[j];
    out.gradient.u_x = u_lon * jacobian(0, 0) + u_lat * jacobian(1, 0);
    out.gradient.u_y = u_lon * jacobian(0, 1) + u_lat * jacobian(1, 1);
    out.gradient.v_x = v_lon * jacobian(0, 0) + v_lat * jacobian(1, 0);
    out.gradient.v_y = v_lon * jacobian(0, 1) + v_lat * jacobian(1, 1);
  }
  return out;
}

Vec2 GriddedCurrentField::Velocity(const Vec2& p, double depth_m, double t) const {
  return Sample<false>(p, depth_m, t).velocity;
}

CurrentSample GriddedCurrentField::VelocityAndGradient(const Vec2& p, double depth_m,
                                                       double t) const {
  return Sample<true>(p, depth_m, t);
}

double GriddedCurrentField::SpeedBound(const Box& area, const TimeWindow& window) const {
  const ForecastData& d = *data_;
  // The area's image in lon/lat is not a box: sample its boundary.
  double lon_min = std::numeric_limits<double>::infinity();
  double lon_max = -lon_min;
  double lat_min = lon_min;
  double lat_max = -lon_min;
  const Vec2 size = area.max - area.min;
  for (int s = 0; s <= kEdgeSamples; ++s) {
    const double a = static_cast<double>(s) / kEdgeSamples;
    const std::array<Vec2, 4> points = {Vec2(area.min.x() + a * size.x(), area.min.y()),
                                        Vec2(area.min.x() + a * size.x(), area.max.y()),
                                        Vec2(area.min.x(), area.min.y() + a * size.y()),
                                        Vec2(area.max.x(), area.min.y() + a * size.y())};
    for (const Vec2& point : points) {
      const LonLat ll = frame_.ToGeographic(point);
      lon_min = std::min(lon_min, ll.lon_deg);
      lon_max = std::max(lon_max, ll.lon_deg);
      lat_min = std::min(lat_min, ll.lat_deg);
      lat_max = std::max(lat_max, ll.lat_deg);
    }
  }
  // Node ranges of the cells touching [min, max], widened by one cell each side.
  const auto node_range = [](const Axis& axis, double lo, double hi) {
    std::size_t first = 0;
    std::size_t last = 0;
    double fraction = 0.0;
    axis.Locate(lo, first, fraction);
    axis.Locate(hi, last, fraction);
    const std::size_t max_node = axis.values.size() - 1;
    return std::pair<std::size_t, std::size_t>(first > 0 ? first - 1 : 0,
                                               std::min(last + 2, max_node));
  };
  const auto [i0, i1] = node_range(lon_, lon_min, lon_max);
  const auto [j0, j1] = node_range(lat_, lat_min, lat_max);
  const double t_first = time_.values.front();
  const double t_last = time_.values.back();
  std::size_t n0 = 0;
  std::size_t n1 = 0;
  double fraction = 0.0;
  time_.Locate(std::clamp(std::min(window.begin, window.end), t_first, t_last), n0, fraction);
  time_.Locate(std::clamp(std::max(window.begin, window.end), t_first, t_last), n1, fraction);
  n1 = std::min(n1 + 1, d.n_time() - 1);

  double max_speed_sq = 0.0;
  for (std::size_t n = n0; n <= n1; ++n) {
    for (std::size_t k = 0; k < d.n_depth(); ++k) {
      for (std::size_t j = j0; j <= j1; ++j) {
        for (std::size_t i = i0; i <= i1; ++i) {
          if (!d.IsWater(k, j, i)) continue;
          const double u = d.u_mps[d.Index(n, k, j, i)];
          const double v = d.v_mps[d.Index(n, k, j, i)];
          max_speed_sq = std::max(max_speed_sq, u * u + v * v);
        }
      }
    }
  }
  return std::sqrt(max_speed_sq);
}

TimeWindow GriddedCurrentField::Span() const {
  return {time_.values.front(), time_.values.back()};
}

bool GriddedCurrentField::IsWater(double lon_deg, double lat_deg, double depth_m) const {
  if (!lon_.Contains(lon_deg) || !lat_.Contains(lat_deg)) return false;
  const double depth = std::clamp(depth_m, depth_.values.front(), depth_.values.back());
  return data_->IsWater(depth_.Nearest(depth), lat_.Nearest(lat_deg), lon_.Nearest(lon_deg));
}

}  // namespace zermelo::core
