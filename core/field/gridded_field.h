// GriddedCurrentField: a CurrentField over a forecast on a regular lon/lat grid (ForecastData) or
// a curvilinear one (CurvilinearForecastData), seen in a LocalFrame (metres, x east, y north at
// the frame's centre).
//
// A query is located in the grid by a GridLocator (a lattice in local metres, built at Create;
// no projection maths per call) and interpolated in the grid's index space, over the field's own
// copy of the velocities of the nodes it can reach (VelocityRecords: node-major, time innermost,
// so that one query reads a few adjacent floats per corner):
//   space  nearest (the nearest water node of the cell), bilinear, or bicubic (Catmull-Rom, which
//          reproduces quadratics; where any of its 16 nodes is land or off the grid, the cell
//          falls back to bilinear);
//   depth, time  nearest, linear, cubic or Akima (axis_interpolation.h), with the Hermite slopes
//          precomputed per node at Create.
// The field does not keep the forecast data alive: Create copies what it needs.
// Land-aware: a land node gets no weight and the bilinear weights are renormalised over the water
// nodes, so near the coast the value is a convex combination of water nodes, never pulled toward
// zero. Depth is clamped to the first and last level; where the deeper level of a pair has no
// water node (below the sea floor) the upper level alone is used; where the upper one has none
// the point is land (NaN). Velocities are returned in local (x, y) components: the file's east /
// north rotated (and scaled) by the locator's matrix, which turns by the meridian convergence
// away from the frame's centre. Gradients are the derivatives of that same interpolant with
// respect to local metres, rotation included.
//
// Outside the located area, outside Span() in time, or on land, Velocity() returns NaN
// components (the edge cost treats them as impassable) and VelocityAndGradient() NaN everywhere.
// Immutable after Create(); every method is const, allocation-free and safe to call from many
// threads at once.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/field/axis_interpolation.h"
#include "core/field/current_field.h"
#include "core/field/grid_locator.h"
#include "core/field/velocity_records.h"
#include "core/forecast/curvilinear_forecast_data.h"
#include "core/forecast/forecast_data.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {

enum class SpaceScheme { kNearest, kBilinear, kBicubic };
std::string_view SpaceSchemeName(SpaceScheme scheme);  // "nearest", "bilinear", "bicubic"
std::optional<SpaceScheme> ParseSpaceScheme(std::string_view name);

struct InterpolationOptions {
  SpaceScheme space = SpaceScheme::kBilinear;
  AxisScheme depth = AxisScheme::kLinear;
  AxisScheme time = AxisScheme::kLinear;
};

class GriddedCurrentField final : public CurrentField {
 public:
  // INVALID_ARGUMENT (naming the data's path) when data is null, has fewer than 2 x 2 cells, no
  // depth or time, non-increasing axes, or arrays that do not match the axes. With `area` (local
  // metres) the field covers only its overlap with the grid (GridLocator), which keeps the
  // locator and the copied velocities small when a mission uses a corner of a large file.
  static Result<GriddedCurrentField> Create(const std::shared_ptr<const ForecastData>& data,
                                            const LocalFrame& frame,
                                            const InterpolationOptions& options = {},
                                            const std::optional<Box>& area = std::nullopt);
  static Result<GriddedCurrentField> Create(
      const std::shared_ptr<const CurvilinearForecastData>& data, const LocalFrame& frame,
      const InterpolationOptions& options = {}, const std::optional<Box>& area = std::nullopt);

  Vec2 Velocity(const Vec2& p, double depth_m, double t) const override;
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override;
  // The largest speed the interpolant can reach over the grid nodes of every cell that touches
  // `area` (widened by two cells), at every depth and at the time steps bracketing `window`: the
  // node speeds plus the Hermite slope terms, times the bicubic weights' largest absolute sum
  // and the largest norm of the locator's velocity matrix. An upper bound, never below the
  // interpolant.
  double SpeedBound(const Box& area, const TimeWindow& window) const override;
  // The bounding box of the located area: points inside it may still be off the grid or on land
  // (check IsWater).
  Box Domain() const override { return locator_.Bounds(); }
  // First and last time step.
  TimeWindow Span() const override { return {time_.front(), time_.back()}; }
  // The time steps (linear, cubic, Akima) or the midpoints between them (nearest).
  std::span<const double> TimeBreaks() const override { return time_breaks_; }
  // Where a -> b crosses a cell boundary (bilinear, bicubic) or a line halfway between nodes
  // (nearest), in index space; nothing when an end is off the grid.
  void SpaceBreaks(const Vec2& a, const Vec2& b, std::vector<double>& fractions) const override;

  // Whether the grid node nearest to p (in index space), at the level nearest to depth_m, is
  // water; false off the grid. The land model of the planner (see LandObstacles).
  bool IsWater(const Vec2& p, double depth_m) const;
  // p's fractional (column, row) in the grid; false off the grid.
  bool LocateIndex(const Vec2& p, double& fx, double& fy) const;
  // Whether grid node (x, y) is water at `level`; false outside the nodes the field holds (which
  // include every node of every cell a located point lies in).
  bool IsWaterNode(std::size_t level, std::size_t x, std::size_t y) const;
  std::size_t NearestLevel(double depth_m) const { return depth_.Nearest(depth_m); }
  std::size_t n_x() const { return n_x_; }
  // The grid nodes the field holds (IsWaterNode is false outside them).
  const GridWindow& NodeWindow() const { return records_.window(); }
  std::size_t n_y() const { return n_y_; }

  const std::string& path() const { return path_; }
  const LocalFrame& frame() const { return frame_; }
  const std::vector<double>& depths_m() const { return depth_.values(); }
  // The schemes in use after the fall-backs for short axes (Akima on 3 time steps is cubic).
  const InterpolationOptions& interpolation() const { return options_; }
  // Heap bytes the field holds: the locator lattice and its velocity records.
  std::size_t BytesHeld() const;

 private:
  // The arrays of either data type, [time][depth][y][x] and [depth][y][x].
  struct Arrays {
    std::string path;
    std::size_t n_x = 0;
    std::size_t n_y = 0;
    const std::vector<double>* depth_m = nullptr;
    const std::vector<double>* time_unix_s = nullptr;
    const std::vector<float>* u = nullptr;
    const std::vector<float>* v = nullptr;
    const std::vector<std::uint8_t>* mask = nullptr;
  };
  static Result<GriddedCurrentField> Build(const Arrays& arrays, Result<GridLocator> locator,
                                           const LocalFrame& frame,
                                           const InterpolationOptions& options);
  GriddedCurrentField(const Arrays& arrays, GridLocator locator, const LocalFrame& frame,
                      const InterpolationOptions& options);
  template <bool kWithGradient>
  CurrentSample Sample(const Vec2& p, double depth_m, double t) const;
  template <bool kWithGradient, bool kTimeSlopes, bool kDepthSlopes>
  CurrentSample Sample(const Vec2& p, double depth_m, double t) const;

  std::string path_;
  std::size_t n_x_ = 0;  // the file's grid
  std::size_t n_y_ = 0;
  LocalFrame frame_;
  GridLocator locator_;
  InterpolationOptions options_;
  InterpolationAxis depth_;
  InterpolationAxis time_;
  std::vector<double> time_breaks_;
  VelocityRecords records_;
  // Record offsets (floats) from a cell's (i, j) node to its 4 corners, (i, j), (i + 1, j),
  // (i, j + 1), (i + 1, j + 1), and to its 4 x 4 bicubic stencil from (i - 1, j - 1), row by row.
  struct CellOffsets {
    std::array<std::ptrdiff_t, 4> corners{};
    std::array<std::ptrdiff_t, 16> bicubic{};
  };
  CellOffsets offsets_;
  // The window's first node and last cell, in the types the hot path uses.
  Vec2 window_origin_ = Vec2::Zero();
  std::int64_t last_cell_x_ = 0;
  std::int64_t last_cell_y_ = 0;
};

}  // namespace zermelo::core
