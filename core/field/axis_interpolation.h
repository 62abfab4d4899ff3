// One-dimensional interpolation along a forecast axis (depth or time), and the schemes of the
// paper's section 3: nearest, linear, cubic and Akima.
//
// Cubic and Akima are piecewise cubic Hermite interpolants: value and slope at each node. The
// slopes depend only on the data, so they are computed once at load time (NodeSlopes) and a query
// is a fixed four-weight blend of two values and two slopes, as cheap as it can be.
//   kCubic  slopes of the parabola through each node and its two neighbours (non-uniform
//           spacing; at the ends the parabola of the first or last three nodes). Reproduces
//           quadratics exactly.
//   kAkima  Boost.Math's makima: Akima's 1970 weights as modified by Moler (2019), which keep
//           Akima's freedom from overshoot near steps and also stay flat where the data are flat.
//           Reproduces straight lines exactly.
// Too few nodes fall back, and EffectiveScheme says to what: Akima needs 4 nodes (else cubic),
// cubic 3 (else linear), linear 2 (else the single value).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace zermelo::core {

enum class AxisScheme { kNearest, kLinear, kCubic, kAkima };

std::string_view AxisSchemeName(AxisScheme scheme);  // "nearest", "linear", "cubic", "akima"
std::optional<AxisScheme> ParseAxisScheme(std::string_view name);
inline AxisScheme EffectiveScheme(AxisScheme scheme, std::size_t n_nodes) {
  if (scheme == AxisScheme::kAkima && n_nodes < 4) scheme = AxisScheme::kCubic;
  if (scheme == AxisScheme::kCubic && n_nodes < 3) scheme = AxisScheme::kLinear;
  if (scheme == AxisScheme::kLinear && n_nodes < 2) scheme = AxisScheme::kNearest;
  return scheme;
}
inline bool IsHermite(AxisScheme scheme) {
  return scheme == AxisScheme::kCubic || scheme == AxisScheme::kAkima;
}

// Writes into `slopes` the node slopes of `scheme` (cubic or Akima, after EffectiveScheme) for the
// series (x, y); x strictly increasing, all three of one size. Linear and nearest give zeros.
void NodeSlopes(AxisScheme scheme, std::span<const double> x, std::span<const double> y,
                std::span<double> slopes);

// How a query point blends the nodes of one axis: node `first` and, when `count` is 2, the next.
struct AxisStencil {
  std::size_t first = 0;
  int count = 1;
  std::array<double, 2> value_weight = {1.0, 0.0};
  std::array<double, 2> slope_weight = {0.0, 0.0};   // times the node slopes (Hermite schemes)
  std::array<double, 2> linear_weight = {1.0, 0.0};  // plain linear blend of the same nodes
};

// The cell [i, i + 1] holding x (in cell units, x >= 0, not NaN), at most last_cell, and the
// offset x - i. Signed conversions: x86 converts unsigned 64-bit integers in several
// instructions, and this runs a few times per current model call.
struct CellSplit {
  std::size_t i;
  double fraction;
};
inline CellSplit SplitCell(double x, std::int64_t last_cell) {
  const auto i = static_cast<std::int64_t>(std::min(x, static_cast<double>(last_cell)));
  return {static_cast<std::size_t>(i), x - static_cast<double>(i)};
}

// A strictly increasing axis, clamping queries to its ends. Locate and Stencil are defined below,
// inline: they run on every current model call.
class InterpolationAxis {
 public:
  InterpolationAxis() = default;
  explicit InterpolationAxis(std::vector<double> values);

  const std::vector<double>& values() const { return values_; }
  std::size_t size() const { return values_.size(); }
  double front() const { return values_.front(); }
  double back() const { return values_.back(); }

  // The cell [i, i + 1] holding x clamped to the axis, and the fraction along it in [0, 1].
  void Locate(double x, std::size_t& i, double& fraction) const;
  std::size_t Nearest(double x) const;
  AxisStencil Stencil(double x, AxisScheme scheme) const;
  double InverseWidth(std::size_t i) const { return inv_width_[i]; }
  // The widest cell next to node i (for bounding Hermite overshoot).
  double WidestCellAt(std::size_t i) const;

 private:
  std::vector<double> values_;
  std::vector<double> inv_width_;  // 1 / (values[i + 1] - values[i])
  // A table from equal bins of the axis to the first cell each meets: an O(1) first guess on
  // non-uniform axes too (ocean depth levels thicken with depth).
  static constexpr std::size_t kMaxBins = 4096;
  double inv_bin_width_ = 0.0;
  std::vector<std::uint32_t> bin_cell_;
};

inline void InterpolationAxis::Locate(double x, std::size_t& i, double& fraction) const {
  const std::size_t n = values_.size();
  if (n < 2) {
    i = 0;
    fraction = 0.0;
    return;
  }
  // The bin's first cell is exact or one short; the loops correct it (and clamp to the ends).
  double bin = (x - values_.front()) * inv_bin_width_;
  if (!(bin > 0.0)) bin = 0.0;  // also NaN: never cast NaN to an integer
  i = bin_cell_[SplitCell(bin, static_cast<std::int64_t>(bin_cell_.size() - 1)).i];
  while (i + 2 < n && x > values_[i + 1]) ++i;
  while (i > 0 && x < values_[i]) --i;
  fraction = std::clamp((x - values_[i]) * inv_width_[i], 0.0, 1.0);
}

inline std::size_t InterpolationAxis::Nearest(double x) const {
  std::size_t i = 0;
  double fraction = 0.0;
  Locate(x, i, fraction);
  return (values_.size() > 1 && fraction >= 0.5) ? i + 1 : i;
}

inline AxisStencil InterpolationAxis::Stencil(double x, AxisScheme scheme) const {
  AxisStencil stencil;
  scheme = EffectiveScheme(scheme, values_.size());
  if (scheme == AxisScheme::kNearest) {
    stencil.first = Nearest(x);
    return stencil;
  }
  double f = 0.0;
  Locate(x, stencil.first, f);
  stencil.count = 2;
  stencil.linear_weight = {1.0 - f, f};
  if (scheme == AxisScheme::kLinear) {
    stencil.value_weight = stencil.linear_weight;
    return stencil;
  }
  // Cubic Hermite basis on the cell, slopes scaled by its width.
  const double width = values_[stencil.first + 1] - values_[stencil.first];
  const double f2 = f * f;
  const double f3 = f2 * f;
  stencil.value_weight = {2.0 * f3 - 3.0 * f2 + 1.0, -2.0 * f3 + 3.0 * f2};
  stencil.slope_weight = {width * (f3 - 2.0 * f2 + f), width * (f3 - f2)};
  return stencil;
}

}  // namespace zermelo::core
