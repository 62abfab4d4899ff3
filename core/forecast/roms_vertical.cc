#include "core/forecast/roms_vertical.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace zermelo::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool InUnitRange(double v) {
  return std::isfinite(v) && v >= -1.0 && v <= 0.0;
}

}  // namespace

Status ValidateRomsSigmaGrid(const RomsSigmaGrid& grid) {
  if (grid.vtransform != 1 && grid.vtransform != 2) {
    return FailedPrecondition("ROMS Vtransform " + std::to_string(grid.vtransform) +
                              " is not supported (only 1 and 2)");
  }
  if (grid.s_rho.empty() || grid.s_rho.size() != grid.cs_r.size()) {
    return InvalidArgument("ROMS s_rho (" + std::to_string(grid.s_rho.size()) + ") and Cs_r (" +
                           std::to_string(grid.cs_r.size()) +
                           " values) must be non-empty and of the same size");
  }
  if (!std::all_of(grid.s_rho.begin(), grid.s_rho.end(), InUnitRange) ||
      !std::all_of(grid.cs_r.begin(), grid.cs_r.end(), InUnitRange)) {
    return InvalidArgument("ROMS s_rho and Cs_r must lie within -1..0");
  }
  if (!std::isfinite(grid.hc_m) || grid.hc_m < 0.0) {
    return InvalidArgument("ROMS hc must be finite and >= 0");
  }
  return OkStatus();
}

std::vector<double> RomsRhoDepths(const RomsSigmaGrid& grid, double h_m, double zeta_m) {
  std::vector<double> depth(grid.s_rho.size(), kNaN);
  if (!std::isfinite(h_m) || !std::isfinite(zeta_m) || h_m <= 0.0) return depth;
  const double hc = grid.hc_m;
  for (std::size_t k = 0; k < depth.size(); ++k) {
    const double s = grid.s_rho[k];
    const double c = grid.cs_r[k];
    double z = 0.0;
    if (grid.vtransform == 1) {
      const double s0 = hc * (s - c) + h_m * c;
      z = s0 + zeta_m * (1.0 + s0 / h_m);
    } else {
      z = zeta_m + (zeta_m + h_m) * (hc * s + h_m * c) / (hc + h_m);
    }
    depth[k] = zeta_m - z;
  }
  return depth;
}

std::vector<double> GliderDepthLevels(double max_depth_m) {
  std::vector<double> levels = {0.0};
  for (const double d : kGliderDepthLevelsM) {
    if (d > 0.0 && d <= max_depth_m) levels.push_back(d);
  }
  // Beyond the list: every 500 m (counted in integers, not by adding to a float).
  for (int n = 1; kGliderDepthLevelsM.back() + 500.0 * n <= max_depth_m; ++n) {
    levels.push_back(kGliderDepthLevelsM.back() + 500.0 * n);
  }
  return levels;
}

std::vector<double> ResampleColumn(std::span<const double> level_depth_m,
                                   std::span<const double> values, double floor_depth_m,
                                   std::span<const double> target_depth_m,
                                   double deepest_tolerance_m) {
  std::vector<double> out(target_depth_m.size(), kNaN);
  const auto finite = [](double d) { return std::isfinite(d); };
  if (level_depth_m.empty() || values.size() != level_depth_m.size() ||
      !std::all_of(level_depth_m.begin(), level_depth_m.end(), finite) ||
      !std::isfinite(floor_depth_m)) {
    return out;
  }
  // Level indices from the shallowest to the deepest.
  std::vector<std::size_t> order(level_depth_m.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return level_depth_m[a] < level_depth_m[b]; });
  const double top = level_depth_m[order.front()];
  const double deepest = level_depth_m[order.back()];
  for (std::size_t n = 0; n < target_depth_m.size(); ++n) {
    const double d = target_depth_m[n];
    if (!std::isfinite(d) || d > floor_depth_m || d > deepest + deepest_tolerance_m) continue;
    if (d <= top) {
      out[n] = values[order.front()];  // well-mixed surface layer: the top value
      continue;
    }
    if (d >= deepest) {
      out[n] = values[order.back()];
      continue;
    }
    // First level strictly deeper than d; top < d < deepest, so 1 <= upper < size.
    const auto upper = static_cast<std::size_t>(
        std::upper_bound(order.begin(), order.end(), d,
                         [&](double depth, std::size_t k) { return depth < level_depth_m[k]; }) -
        order.begin());
    const std::size_t a = order[upper - 1];
    const std::size_t b = order[upper];
    const double w = (d - level_depth_m[a]) / (level_depth_m[b] - level_depth_m[a]);
    out[n] = (1.0 - w) * values[a] + w * values[b];
  }
  return out;
}

}  // namespace zermelo::core
