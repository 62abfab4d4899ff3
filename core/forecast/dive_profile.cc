#include "core/forecast/dive_profile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/common/format.h"
#include "core/common/status_macros.h"

namespace zermelo::core {
namespace {

constexpr double kMaxFloorMarginM = 100.0;  // an altimeter's range

}  // namespace

Status DiveProfile::Validate() const {
  if (!(climb_to_m >= 0.0) || !std::isfinite(climb_to_m)) {
    return InvalidArgument("climb_to_m: must be a finite depth >= 0 (got " +
                           FormatNumber(climb_to_m) + ")");
  }
  if (!(dive_to_m >= climb_to_m) || !std::isfinite(dive_to_m)) {
    return InvalidArgument("dive_to_m: must be finite and >= climb_to_m " +
                           FormatNumber(climb_to_m) + " (got " + FormatNumber(dive_to_m) + ")");
  }
  if (!(vertical_speed_mps > 0.0) || !std::isfinite(vertical_speed_mps)) {
    return InvalidArgument("vertical_speed_mps: must be a positive number (got " +
                           FormatNumber(vertical_speed_mps) + ")");
  }
  if (!(floor_margin_m >= 0.0 && floor_margin_m <= kMaxFloorMarginM)) {
    return InvalidArgument("floor_margin_m: must be within 0.." + FormatNumber(kMaxFloorMarginM) +
                           " m (got " + FormatNumber(floor_margin_m) + ")");
  }
  return OkStatus();
}

double DiveProfile::YoDurationS() const {
  return 2.0 * (dive_to_m - climb_to_m) / vertical_speed_mps;
}

namespace {

constexpr std::size_t kLand = std::numeric_limits<std::size_t>::max();

// The arrays of either forecast type: n_cells horizontal cells per level, time-major.
struct Columns {
  std::span<const double> depth_m;
  std::size_t n_cells = 0;
  std::size_t n_time = 0;
  std::span<const float> u_mps;
  std::span<const float> v_mps;
  std::span<const std::uint8_t> water_mask;
  std::span<const float> floor_depth_m;  // per cell, NaN unknown; empty without bathymetry
};

struct Averaged {
  std::vector<float> u_mps;
  std::vector<float> v_mps;
  std::vector<std::uint8_t> water_mask;
};

Status CheckLayout(const Columns& columns, const std::string& path) {
  const std::string where = "forecast '" + path + "': ";
  const std::span<const double> depth = columns.depth_m;
  if (depth.empty() || columns.n_time == 0) {
    return InvalidArgument(where + "needs at least one depth and one time");
  }
  for (std::size_t k = 0; k < depth.size(); ++k) {
    if (!std::isfinite(depth[k]) || (k > 0 && !(depth[k] > depth[k - 1]))) {
      return InvalidArgument(where + "depth_m must be finite and strictly increasing");
    }
  }
  const std::size_t cells = columns.n_cells * depth.size();
  if (columns.u_mps.size() != cells * columns.n_time ||
      columns.v_mps.size() != cells * columns.n_time || columns.water_mask.size() != cells) {
    return InvalidArgument(where + "u_mps, v_mps or water_mask do not match the axes");
  }
  return OkStatus();
}

// Adds `scale` times the interpolation weights of depth z to `weights` (levels 0..floor): linear
// between the bracketing levels, constant above the first level and below the last (only a
// column with water at the file's deepest level is asked for a depth below it).
void AddInterpolationWeights(std::span<const double> depth, double z, double scale,
                             std::span<double> weights) {
  if (z <= depth[0]) {
    weights[0] += scale;
    return;
  }
  std::size_t k = 0;
  while (k + 1 < depth.size() && depth[k + 1] < z) ++k;
  if (k + 1 == depth.size()) {  // at or below the last level: held at its value
    weights[k] += scale;
    return;
  }
  const double t = (z - depth[k]) / (depth[k + 1] - depth[k]);
  weights[k] += scale * (1.0 - t);
  weights[k + 1] += scale * t;
}

// The weights over levels 0..floor whose dot product with a column's values is the mean of its
// piecewise-linear profile over [top, bottom]: a trapezoid per sub-interval between the band ends
// and the levels strictly inside, each end value itself interpolated. Exact for that profile.
std::vector<double> BandWeights(std::span<const double> depth, double top, double bottom) {
  std::vector<double> weights(depth.size(), 0.0);
  if (!(bottom > top)) {  // zero thickness: the glider holds one depth
    AddInterpolationWeights(depth, top, 1.0, weights);
    return weights;
  }
  const double inv_thickness = 1.0 / (bottom - top);
  double upper = top;
  auto add_trapezoid = [&](double lower) {
    const double half = 0.5 * (lower - upper) * inv_thickness;
    AddInterpolationWeights(depth, upper, half, weights);
    AddInterpolationWeights(depth, lower, half, weights);
    upper = lower;
  };
  for (const double level : depth) {
    if (level > top && level < bottom) add_trapezoid(level);
  }
  add_trapezoid(bottom);
  return weights;
}

Averaged AverageColumns(const Columns& columns, const DiveProfile& profile) {
  const std::span<const double> depth = columns.depth_m;
  const std::size_t n_depth = depth.size();
  const std::size_t n_cells = columns.n_cells;

  // weights[floor * n_depth + k]: the band weights of a column whose floor is level `floor`,
  // or none (all zero) when the band top lies below that floor. A column with water at the
  // file's deepest level has no known floor: the whole band, held below that level.
  std::vector<double> weights(n_depth * n_depth, 0.0);
  for (std::size_t floor = 0; floor < n_depth; ++floor) {
    const bool open_below = floor + 1 == n_depth;
    if (!open_below && profile.climb_to_m > depth[floor]) continue;
    const std::span<const double> levels = depth.first(floor + 1);
    const double bottom =
        open_below ? profile.dive_to_m : std::min(profile.dive_to_m, depth[floor]);
    const std::vector<double> band = BandWeights(levels, profile.climb_to_m, bottom);
    std::copy(band.begin(), band.end(),
              weights.begin() + static_cast<std::ptrdiff_t>(floor * n_depth));
  }

  // Levels below the last one any column weighs (the first at or below dive_to_m) are skipped.
  std::size_t used_levels = 0;
  for (std::size_t floor = 0; floor < n_depth; ++floor) {
    for (std::size_t k = 0; k < n_depth; ++k) {
      if (weights[floor * n_depth + k] != 0.0) used_levels = std::max(used_levels, k + 1);
    }
  }

  // The floor level of each column: the last of the run of water levels from the top. A column
  // whose bathymetry turns the glider above the band's bottom at that floor has its own weights.
  std::vector<std::size_t> floor_of(n_cells, kLand);
  std::vector<std::int32_t> own_of(n_cells, -1);
  std::vector<std::vector<double>> own_weights;
  Averaged out;
  out.water_mask.assign(n_cells, 0);
  const bool bathymetry = columns.floor_depth_m.size() == n_cells;
  for (std::size_t c = 0; c < n_cells; ++c) {
    std::size_t k = 0;
    while (k < n_depth && columns.water_mask[k * n_cells + c] != 0) ++k;
    // Land, or the band below a floor the file shows.
    if (k == 0 || (k < n_depth && profile.climb_to_m > depth[k - 1])) continue;
    const double bottom =
        k == n_depth ? profile.dive_to_m : std::min(profile.dive_to_m, depth[k - 1]);
    if (bathymetry && std::isfinite(columns.floor_depth_m[c])) {
      const double turn = columns.floor_depth_m[c] - profile.floor_margin_m;
      if (turn < profile.climb_to_m) continue;  // too shallow for the band: land to the glider
      if (turn < bottom) {
        own_of[c] = static_cast<std::int32_t>(own_weights.size());
        std::vector<double> band = BandWeights(depth.first(k), profile.climb_to_m, turn);
        band.resize(n_depth, 0.0);
        own_weights.push_back(std::move(band));
        used_levels = std::max(used_levels, k);
      }
    }
    floor_of[c] = k - 1;
    out.water_mask[c] = 1;
  }

  // Level by level over contiguous rows of cells, for the cache; a zero weight never reads the
  // (maybe NaN) value below a column's floor.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out.u_mps.assign(columns.n_time * n_cells, nan);
  out.v_mps.assign(columns.n_time * n_cells, nan);
  std::vector<double> sum_u(n_cells);
  std::vector<double> sum_v(n_cells);
  for (std::size_t t = 0; t < columns.n_time; ++t) {
    std::fill(sum_u.begin(), sum_u.end(), 0.0);
    std::fill(sum_v.begin(), sum_v.end(), 0.0);
    for (std::size_t k = 0; k < used_levels; ++k) {
      const std::size_t level = (t * n_depth + k) * n_cells;
      for (std::size_t c = 0; c < n_cells; ++c) {
        if (floor_of[c] == kLand) continue;
        const double w = own_of[c] >= 0 ? own_weights[static_cast<std::size_t>(own_of[c])][k]
                                        : weights[floor_of[c] * n_depth + k];
        if (w == 0.0) continue;
        sum_u[c] += w * columns.u_mps[level + c];
        sum_v[c] += w * columns.v_mps[level + c];
      }
    }
    for (std::size_t c = 0; c < n_cells; ++c) {
      if (floor_of[c] == kLand) continue;
      out.u_mps[t * n_cells + c] = static_cast<float>(sum_u[c]);
      out.v_mps[t * n_cells + c] = static_cast<float>(sum_v[c]);
    }
  }
  return out;
}

template <typename Data>
Columns ColumnsOf(const Data& data, std::size_t n_cells) {
  return {.depth_m = data.depth_m,
          .n_cells = n_cells,
          .n_time = data.n_time(),
          .u_mps = data.u_mps,
          .v_mps = data.v_mps,
          .water_mask = data.water_mask,
          .floor_depth_m = data.floor_depth_m};
}

// Everything but the depth axis and the arrays.
void CopyAxes(const ForecastData& from, ForecastData& to) {
  to.path = from.path;
  to.u_variable = from.u_variable;
  to.v_variable = from.v_variable;
  to.reference = from.reference;
  to.file = from.file;
  to.lon_deg = from.lon_deg;
  to.lat_deg = from.lat_deg;
  to.time_unix_s = from.time_unix_s;
  to.floor_depth_m = from.floor_depth_m;
}

void CopyAxes(const CurvilinearForecastData& from, CurvilinearForecastData& to) {
  to.path = from.path;
  to.u_variable = from.u_variable;
  to.v_variable = from.v_variable;
  to.reference = from.reference;
  to.file = from.file;
  to.n_x = from.n_x;
  to.n_y = from.n_y;
  to.lon_deg = from.lon_deg;
  to.lat_deg = from.lat_deg;
  to.time_unix_s = from.time_unix_s;
  to.floor_depth_m = from.floor_depth_m;
}

template <typename Data>
Result<Data> Average(const Data& data, std::size_t n_cells, const DiveProfile& profile,
                     std::span<const float> floor_depth_m) {
  RETURN_IF_ERROR(profile.Validate());
  Columns columns = ColumnsOf(data, n_cells);
  if (!floor_depth_m.empty()) {
    if (floor_depth_m.size() != n_cells) {
      return InvalidArgument("forecast '" + data.path + "': the sea floor does not match the grid");
    }
    columns.floor_depth_m = floor_depth_m;
  }
  RETURN_IF_ERROR(CheckLayout(columns, data.path));
  if (data.n_depth() == 1) return data;  // no depth information: the surface current
  Averaged averaged = AverageColumns(columns, profile);
  Data out;
  CopyAxes(data, out);
  out.depth_m = {profile.climb_to_m};
  out.u_mps = std::move(averaged.u_mps);
  out.v_mps = std::move(averaged.v_mps);
  out.water_mask = std::move(averaged.water_mask);
  if (!floor_depth_m.empty()) out.floor_depth_m.assign(floor_depth_m.begin(), floor_depth_m.end());
  return out;
}

}  // namespace

Result<ForecastData> AverageOverDiveBand(const ForecastData& data, const DiveProfile& profile,
                                         std::span<const float> floor_depth_m) {
  return Average(data, data.n_lon() * data.n_lat(), profile, floor_depth_m);
}

Result<CurvilinearForecastData> AverageOverDiveBand(const CurvilinearForecastData& data,
                                                    const DiveProfile& profile,
                                                    std::span<const float> floor_depth_m) {
  return Average(data, data.n_x * data.n_y, profile, floor_depth_m);
}

}  // namespace zermelo::core
