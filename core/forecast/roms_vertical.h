// ROMS terrain-following (sigma / s-coordinate) levels to depths, and the resampling of a water
// column from its rho levels onto fixed depth levels common to all columns. Pure functions (no
// netCDF), so the curvilinear reader's vertical step is unit-testable on its own.
//
// Depths here are metres positive down below the instantaneous sea surface: depth = zeta - z,
// where z is the ROMS height (positive up, 0 at mean sea level) and zeta the free surface.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/common/status.h"

namespace zermelo::core {

// The vertical grid of a ROMS file: the s-coordinate s_rho and stretching curve Cs_r of each rho
// level (file order, usually bottom first), the critical depth hc and the transform equation.
struct RomsSigmaGrid {
  int vtransform = 2;         // ROMS Vtransform: 1 (Song & Haidvogel 1994) or 2 (Shchepetkin 2005)
  double hc_m = 0.0;          // critical depth
  std::vector<double> s_rho;  // -1 (bottom) .. 0 (surface), one per rho level
  std::vector<double> cs_r;   // C(s), -1 .. 0, same size as s_rho
};

// OK, or FAILED_PRECONDITION for a Vtransform other than 1 or 2, or INVALID_ARGUMENT for empty or
// mismatched s_rho/Cs_r, values outside -1..0 or not finite, or a negative or non-finite hc.
Status ValidateRomsSigmaGrid(const RomsSigmaGrid& grid);

// Depth (m, positive down, below the instantaneous surface) of each rho level of a column with
// bathymetry `h_m` (> 0, positive down to the sea floor at rest) and free surface `zeta_m`
// (positive up), in the order of grid.s_rho. With S = (hc s + h C) / (hc + h) (Vtransform 2),
// z = zeta + (zeta + h) S; with S0 = hc (s - C) + h C (Vtransform 1), z = S0 + zeta (1 + S0 / h).
// All NaN when h or zeta is not finite or h <= 0 (land or no data). `grid` must be valid.
std::vector<double> RomsRhoDepths(const RomsSigmaGrid& grid, double h_m, double zeta_m);

// The fixed depth levels (m, positive down, increasing) that sigma files are resampled to:
// every level of kGliderDepthLevelsM not deeper than `max_depth_m` (at least {0}), then every
// 500 m beyond the list's 1000 m. Dense near the surface, where shear is strongest and where
// coastal gliders spend their time; 5-10 m apart over the top 30 m, 25-50 m apart to 300 m (the
// range of shallow Slocum gliders), then coarser down to 1000 m (deep Slocum, Seaglider, Spray).
std::vector<double> GliderDepthLevels(double max_depth_m);
// Metres, positive down.
inline constexpr std::array<double, 18> kGliderDepthLevelsM = {
    0, 5, 10, 20, 30, 50, 75, 100, 125, 150, 200, 250, 300, 400, 500, 600, 800, 1000};

// How far (m) below a column's deepest rho point a target level still takes that point's value.
inline constexpr double kDeepestRhoToleranceM = 1.0;

// Resamples one column given at `level_depth_m` (strictly monotonic, either order, as from
// RomsRhoDepths) with `values` (same size) onto `target_depth_m` (any order), linearly in depth:
// - a target deeper than `floor_depth_m` (the sea floor below the instantaneous surface, h +
//   zeta) or more than `deepest_tolerance_m` below the deepest level is land: NaN;
// - a target above the top level takes the top value: the surface layer is well mixed, so the
//   top rho point (at most a few decimetres down on a sigma grid) stands for the layer above it;
// - a target between the deepest level and its tolerance takes the deepest value.
// NaN in `values` propagates to the targets that read it; any NaN depth makes the column land.
std::vector<double> ResampleColumn(std::span<const double> level_depth_m,
                                   std::span<const double> values, double floor_depth_m,
                                   std::span<const double> target_depth_m,
                                   double deepest_tolerance_m = kDeepestRhoToleranceM);

}  // namespace zermelo::core
