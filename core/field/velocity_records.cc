#include "core/field/velocity_records.h"

#include <span>

namespace zermelo::core {

VelocityRecords::VelocityRecords(const VelocitySource& source, const GridWindow& window,
                                 AxisScheme depth, AxisScheme time)
    : window_(window), n_depth_(source.depth_m->size()), n_time_(source.time_s->size()) {
  if (IsHermite(time)) {
    time_slope_at_ = stride_;
    stride_ += 2;
  }
  if (IsHermite(depth)) {
    depth_slope_at_ = stride_;
    stride_ += 2;
  }
  level_stride_ = n_time_ * stride_;
  node_stride_ = n_depth_ * level_stride_;
  const std::size_t plane = source.n_x * source.n_y;
  records_.assign(window_.n_x * window_.n_y * node_stride(), 0.0F);
  mask_.resize(n_depth_ * window_.n_x * window_.n_y);
  for (std::size_t y = 0; y < window_.n_y; ++y) {
    for (std::size_t x = 0; x < window_.n_x; ++x) {
      const std::size_t cell = (window_.y0 + y) * source.n_x + window_.x0 + x;
      for (std::size_t k = 0; k < n_depth_; ++k) {
        const std::uint8_t water = source.mask[k * plane + cell];
        mask_[(y * window_.n_x + x) * n_depth_ + k] = water;
        if (water == 0) continue;  // land keeps zeros, so a zero weight on it adds nothing
        for (std::size_t n = 0; n < n_time_; ++n) {
          float* record = MutableAt(x, y, k, n);
          const std::size_t at = (n * n_depth_ + k) * plane + cell;
          record[0] = source.u[at];
          record[1] = source.v[at];
        }
      }
    }
  }
  if (time_slope_at_ != 0) ComputeTimeSlopes(time, *source.time_s);
  if (depth_slope_at_ != 0) ComputeDepthSlopes(depth, *source.depth_m);
}

void VelocityRecords::ComputeTimeSlopes(AxisScheme scheme, const std::vector<double>& time_s) {
  std::vector<double> series(n_time_);
  std::vector<double> slopes(n_time_);
  for (std::size_t y = 0; y < window_.n_y; ++y) {
    for (std::size_t x = 0; x < window_.n_x; ++x) {
      for (std::size_t k = 0; k < n_depth_; ++k) {
        if (!IsWater(k, x, y)) continue;
        for (std::size_t component = 0; component < 2; ++component) {
          for (std::size_t n = 0; n < n_time_; ++n) series[n] = At(x, y, k, n)[component];
          NodeSlopes(scheme, time_s, series, slopes);
          for (std::size_t n = 0; n < n_time_; ++n) {
            MutableAt(x, y, k, n)[time_slope_at_ + component] = static_cast<float>(slopes[n]);
          }
        }
      }
    }
  }
}

void VelocityRecords::ComputeDepthSlopes(AxisScheme scheme, const std::vector<double>& depth_m) {
  std::vector<double> series;
  std::vector<double> slopes;
  for (std::size_t y = 0; y < window_.n_y; ++y) {
    for (std::size_t x = 0; x < window_.n_x; ++x) {
      std::size_t levels = 0;
      while (levels < n_depth_ && IsWater(levels, x, y)) ++levels;
      if (levels < 2) continue;
      const std::span<const double> depths(depth_m.data(), levels);
      series.resize(levels);
      slopes.resize(levels);
      for (std::size_t n = 0; n < n_time_; ++n) {
        for (std::size_t component = 0; component < 2; ++component) {
          for (std::size_t k = 0; k < levels; ++k) series[k] = At(x, y, k, n)[component];
          NodeSlopes(scheme, depths, series, slopes);
          if (levels == 2) {
            // NodeSlopes gives zeros on two nodes, but the Hermite weights are in use: with both
            // slopes equal to the secant they are the straight line, as a two-node axis is.
            const double secant = (series[1] - series[0]) / (depths[1] - depths[0]);
            slopes[0] = secant;
            slopes[1] = secant;
          }
          for (std::size_t k = 0; k < levels; ++k) {
            MutableAt(x, y, k, n)[depth_slope_at_ + component] = static_cast<float>(slopes[k]);
          }
        }
      }
    }
  }
}

}  // namespace zermelo::core
