// GriddedCurrentField: a CurrentField over a forecast on a regular lon/lat grid (ForecastData),
// seen in a LocalFrame (metres, x east, y north).
//
// Interpolation: bilinear in (lon, lat), then linear in depth and in time. Land-aware: a land
// corner (water_mask 0) gets no weight, and the bilinear weights are renormalised over the water
// corners, so next to the coast the value is a convex combination of the water corners (never
// pulled toward the zero or NaN of land). Depth is clamped to the first and last level; between
// a water level and a deeper level where all four corners are land (below the sea floor) the water
// level alone is used; where the upper level has no water corner the point is land (NaN). Velocity
// components are east/north (m/s) as in the file, not rotated into the local axes. Gradients are
// the exact derivatives of that same interpolant with respect to local metres (analytic derivative
// of the renormalised bilinear form, chain rule through the exact Jacobian of the inverse
// projection, LocalFrame::ToGeographicWithJacobian).
//
// Outside the grid horizontally (beyond 1e-9 of its span, for round-off), outside Span() in time,
// or where no corner is water, Velocity() returns NaN components and VelocityAndGradient() NaN
// everywhere: the caller validates against Domain(), Span() and IsWater(). Immutable after
// Create(); every method is const, allocation-free and safe to call from many threads at once.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/common/status.h"
#include "core/field/current_field.h"
#include "core/forecast/forecast_data.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {

class GriddedCurrentField final : public CurrentField {
 public:
  // INVALID_ARGUMENT (naming data->path) when data is null, has fewer than 2 longitudes or
  // latitudes, no depth or time, non-increasing axes, or arrays that do not match the axes.
  static Result<GriddedCurrentField> Create(std::shared_ptr<const ForecastData> data,
                                            const LocalFrame& frame);

  Vec2 Velocity(const Vec2& p, double depth_m, double t) const override;
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override;
  // The largest |(u, v)| over the grid nodes of every cell that touches `area` (its boundary
  // sampled in lon/lat, widened by one cell for the curvature of its edges), at every depth and
  // at the time steps bracketing `window` (clamped to Span()). An upper bound of the interpolant,
  // which is a convex combination of those nodes.
  double SpeedBound(const Box& area, const TimeWindow& window) const override;
  // The largest local-frame box inside the grid's image (its edges sampled at 64 points).
  Box Domain() const override { return domain_; }
  // First and last time step.
  TimeWindow Span() const override;

  // Whether the grid cell nearest to (lon_deg, lat_deg) at the level nearest to depth_m is
  // water; false outside the grid.
  bool IsWater(double lon_deg, double lat_deg, double depth_m) const;

  const ForecastData& data() const { return *data_; }
  const LocalFrame& frame() const { return frame_; }

 private:
  // A strictly increasing axis with what the hot path needs precomputed.
  struct Axis {
    std::vector<double> values;
    std::vector<double> inv_width;  // 1 / (values[i + 1] - values[i])
    double inv_mean_step = 0.0;     // (n - 1) / (back - front): the first guess of the cell
    double lower = 0.0;
    double upper = 0.0;

    // The cell [i, i + 1] holding x (clamped to the ends) and the fraction of x along it, in
    // [0, 1]. A one-value axis gives (0, 0).
    void Locate(double x, std::size_t& i, double& fraction) const;
    // Inside [front, back] widened by 1e-9 of the span, so that a grid node on the edge survives
    // the round-off of a ToLocal / ToGeographic round trip.
    bool Contains(double x) const { return x >= lower && x <= upper; }
    std::size_t Nearest(double x) const;
  };

  GriddedCurrentField(std::shared_ptr<const ForecastData> data, const LocalFrame& frame);
  static Axis MakeAxis(const std::vector<double>& values);
  // The one interpolation routine behind Velocity() and VelocityAndGradient().
  template <bool kWithGradient>
  CurrentSample Sample(const Vec2& p, double depth_m, double t) const;

  std::shared_ptr<const ForecastData> data_;
  LocalFrame frame_;
  Axis lon_;
  Axis lat_;
  Axis depth_;
  Axis time_;
  Box domain_;
};

}  // namespace zermelo::core
