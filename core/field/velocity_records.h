// VelocityRecords: a gridded field's own copy of the forecast's velocities over the window of
// grid nodes its mission can reach, laid out for the interpolation hot path.
//
// Why a copy: the files (and ForecastData) are time-major, [time][depth][y][x] with u and v in
// separate arrays, so one bilinear-in-space, linear-in-time query touches 16 cache lines (two
// time planes by two rows by u and v, at each of two levels). Here every node (x, y) holds, per
// level k, its time series of records, and a record is u, v and the Hermite slopes in use
// (du/dt, dv/dt when time is cubic or Akima, du/dz, dv/dz when depth is): index
// ((y * n_x + x) * n_depth + k) * n_time + n, times stride() floats; the time slopes come
// first when both are present (GriddedCurrentField's blend relies on that order). The two time
// steps a query blends are then adjacent, and one corner at one level is one or two cache lines.
// The window is what the GridLocator can reach (its IndexBox, plus a margin for the bicubic
// stencil), so a mission in a corner of a large file copies only its neighbourhood. The land mask
// is copied over the same window, [depth][y][x].
//
// Slopes: in time per node and level (over every time step); in depth per node and time over
// the column's water levels from the surface down (below the first land level the column has
// ended, and those levels keep zero slopes). Two water levels get the secant as both slopes, so
// that the Hermite blend is the straight line there. Immutable after construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/field/axis_interpolation.h"

namespace zermelo::core {

// The forecast's arrays: u, v [time][depth][y][x] (NaN on land), mask [depth][y][x] (1 water).
struct VelocitySource {
  std::size_t n_x = 0;
  std::size_t n_y = 0;
  const std::vector<double>* depth_m = nullptr;
  const std::vector<double>* time_s = nullptr;
  const float* u = nullptr;
  const float* v = nullptr;
  const std::uint8_t* mask = nullptr;
};

// Grid nodes [x0, x0 + n_x) x [y0, y0 + n_y).
struct GridWindow {
  std::size_t x0 = 0;
  std::size_t y0 = 0;
  std::size_t n_x = 0;
  std::size_t n_y = 0;
};

class VelocityRecords {
 public:
  VelocityRecords() = default;
  // depth and time: the effective schemes (EffectiveScheme); window inside the source grid.
  VelocityRecords(const VelocitySource& source, const GridWindow& window, AxisScheme depth,
                  AxisScheme time);

  const GridWindow& window() const { return window_; }
  std::size_t n_depth() const { return n_depth_; }
  std::size_t n_time() const { return n_time_; }
  // Floats per record: 2, 4 or 6.
  std::size_t stride() const { return stride_; }
  // Offsets of (du/dt, dv/dt) and (du/dz, dv/dz) in a record; 0 when the scheme has none.
  std::size_t time_slope_at() const { return time_slope_at_; }
  std::size_t depth_slope_at() const { return depth_slope_at_; }
  // Floats between one level's series and the next, and between node (x, y) and (x + 1, y).
  std::size_t level_stride() const { return level_stride_; }
  std::size_t node_stride() const { return node_stride_; }

  // The record of window node (x, y) at level k and time step n.
  const float* At(std::size_t x, std::size_t y, std::size_t k, std::size_t n) const {
    return records_.data() + Offset(x, y, k, n);
  }
  // The mask at window node (x, y), level k; the next node along x is n_depth() bytes on, along
  // y n_x * n_depth() (the levels of one node are adjacent, as a depth blend reads two of them).
  const std::uint8_t* MaskAt(std::size_t x, std::size_t y, std::size_t k) const {
    return mask_.data() + (y * window_.n_x + x) * n_depth_ + k;
  }
  bool IsWater(std::size_t k, std::size_t x, std::size_t y) const { return *MaskAt(x, y, k) != 0; }
  std::size_t BytesHeld() const {
    return records_.capacity() * sizeof(float) + mask_.capacity() * sizeof(std::uint8_t);
  }

 private:
  void ComputeTimeSlopes(AxisScheme scheme, const std::vector<double>& time_s);
  void ComputeDepthSlopes(AxisScheme scheme, const std::vector<double>& depth_m);
  float* MutableAt(std::size_t x, std::size_t y, std::size_t k, std::size_t n) {
    return records_.data() + Offset(x, y, k, n);
  }
  std::size_t Offset(std::size_t x, std::size_t y, std::size_t k, std::size_t n) const {
    return (y * window_.n_x + x) * node_stride_ + k * level_stride_ + n * stride_;
  }

  GridWindow window_;
  std::size_t n_depth_ = 0;
  std::size_t n_time_ = 0;
  std::size_t stride_ = 2;
  std::size_t time_slope_at_ = 0;
  std::size_t depth_slope_at_ = 0;
  std::size_t level_stride_ = 0;
  std::size_t node_stride_ = 0;
  std::vector<float> records_;
  std::vector<std::uint8_t> mask_;
};

}  // namespace zermelo::core
