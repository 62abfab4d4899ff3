#include "core/field/axis_interpolation.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <boost/math/interpolators/makima.hpp>

namespace zermelo::core {

std::string_view AxisSchemeName(AxisScheme scheme) {
  switch (scheme) {
    case AxisScheme::kNearest:
      return "nearest";
    case AxisScheme::kLinear:
      return "linear";
    case AxisScheme::kCubic:
      return "cubic";
    case AxisScheme::kAkima:
      return "akima";
  }
  return "unknown";
}

std::optional<AxisScheme> ParseAxisScheme(std::string_view name) {
  for (const AxisScheme scheme :
       {AxisScheme::kNearest, AxisScheme::kLinear, AxisScheme::kCubic, AxisScheme::kAkima}) {
    if (AxisSchemeName(scheme) == name) return scheme;
  }
  return std::nullopt;
}

void NodeSlopes(AxisScheme scheme, std::span<const double> x, std::span<const double> y,
                std::span<double> slopes) {
  const std::size_t n = x.size();
  std::fill(slopes.begin(), slopes.end(), 0.0);
  scheme = EffectiveScheme(scheme, n);
  if (scheme == AxisScheme::kAkima) {
    boost::math::interpolators::makima<std::vector<double>> akima(
        std::vector<double>(x.begin(), x.end()), std::vector<double>(y.begin(), y.end()));
    for (std::size_t i = 0; i < n; ++i) slopes[i] = akima.prime(x[i]);
    return;
  }
  if (scheme != AxisScheme::kCubic) return;
  // The slope at node `at` of the parabola through nodes i0, i0 + 1 and i0 + 2 (Newton form:
  // first divided difference m0 plus the second one, `curvature`, times the node offsets).
  const auto parabola_slope = [&](std::size_t i0, std::size_t at) {
    const double h0 = x[i0 + 1] - x[i0];
    const double h1 = x[i0 + 2] - x[i0 + 1];
    const double m0 = (y[i0 + 1] - y[i0]) / h0;
    const double m1 = (y[i0 + 2] - y[i0 + 1]) / h1;
    const double curvature = (m1 - m0) / (h0 + h1);  // half the second derivative
    if (at == i0) return m0 - curvature * h0;
    if (at == i0 + 1) return m0 + curvature * h0;
    return m1 + curvature * h1;
  };
  slopes[0] = parabola_slope(0, 0);
  for (std::size_t i = 1; i + 1 < n; ++i) slopes[i] = parabola_slope(i - 1, i);
  slopes[n - 1] = parabola_slope(n - 3, n - 1);
}

InterpolationAxis::InterpolationAxis(std::vector<double> values) : values_(std::move(values)) {
  if (values_.size() < 2) {
    inv_width_.push_back(0.0);
    bin_cell_.push_back(0);
    return;
  }
  inv_width_.reserve(values_.size() - 1);
  double smallest = values_.back() - values_.front();
  for (std::size_t i = 0; i + 1 < values_.size(); ++i) {
    inv_width_.push_back(1.0 / (values_[i + 1] - values_[i]));
    smallest = std::min(smallest, values_[i + 1] - values_[i]);
  }
  // Bins no wider than the smallest cell, so that each bin's first cell is at most one cell
  // from the answer (a bin meets at most two cells), up to kMaxBins.
  const double span = values_.back() - values_.front();
  const double bins = std::min(std::ceil(span / smallest), static_cast<double>(kMaxBins));
  inv_bin_width_ = bins / span;
  const auto n_bins = static_cast<std::size_t>(bins);
  bin_cell_.resize(n_bins + 1);
  std::size_t cell = 0;
  for (std::size_t b = 0; b <= n_bins; ++b) {
    const double x = values_.front() + static_cast<double>(b) / inv_bin_width_;
    while (cell + 2 < values_.size() && x >= values_[cell + 1]) ++cell;
    bin_cell_[b] = static_cast<std::uint32_t>(cell);
  }
}

double InterpolationAxis::WidestCellAt(std::size_t i) const {
  if (values_.size() < 2) return 0.0;
  double widest = 0.0;
  if (i > 0) widest = values_[i] - values_[i - 1];
  if (i + 1 < values_.size()) widest = std::max(widest, values_[i + 1] - values_[i]);
  return widest;
}

}  // namespace zermelo::core
