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

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace zermelo::core {

enum class AxisScheme { kNearest, kLinear, kCubic, kAkima };

std::string_view AxisSchemeName(AxisScheme scheme);  // "nearest", "linear", "cubic", "akima"
std::optional<AxisScheme> ParseAxisScheme(std::string_view name);
AxisScheme EffectiveScheme(AxisScheme scheme, std::size_t n_nodes);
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

// A strictly increasing axis, clamping queries to its ends.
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
  double inv_mean_step_ = 0.0;     // first guess of the cell on a uniform axis
};

}  // namespace zermelo::core
