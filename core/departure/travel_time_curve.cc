#include "core/departure/travel_time_curve.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>

namespace zermelo::core {
namespace {

constexpr int kMinMakimaSamples = 4;  // makima's own minimum

std::size_t Index(int i) {
  return static_cast<std::size_t>(i);
}

}  // namespace

TravelTimeCurve::TravelTimeCurve(std::span<const double> depart_times,
                                 std::span<const std::optional<double>> travel_times)
    : times_(depart_times.begin(), depart_times.end()),
      values_(travel_times.begin(), travel_times.end()) {
  assert(times_.size() == values_.size());
  const int n = static_cast<int>(times_.size());
  for (int i = 0; i < n; ++i) {
    assert(i == 0 || times_[Index(i)] > times_[Index(i - 1)]);
    assert(!values_[Index(i)] || std::isfinite(*values_[Index(i)]));
    if (!values_[Index(i)]) continue;
    if (i > 0 && values_[Index(i - 1)]) {
      runs_.back().last = i;
    } else {
      runs_.push_back({i, i});
    }
  }
  for (const Run& run : runs_) {
    if (run.last - run.first + 1 < kMinMakimaSamples) {
      makima_.emplace_back();
      continue;
    }
    std::vector<double> x(times_.begin() + run.first, times_.begin() + run.last + 1);
    std::vector<double> y;
    y.reserve(x.size());
    for (int i = run.first; i <= run.last; ++i) y.push_back(*values_[Index(i)]);
    makima_.emplace_back(Makima(std::move(x), std::move(y)));
  }
}

double TravelTimeCurve::Evaluate(int run_index, double depart_time) const {
  const Run& run = runs_[Index(run_index)];
  // Clamp: grid points computed in floating point may fall an ulp outside the run, and makima
  // refuses to extrapolate.
  const double t = std::clamp(depart_time, times_[Index(run.first)], times_[Index(run.last)]);
  if (const std::optional<Makima>& makima = makima_[Index(run_index)]) return (*makima)(t);
  if (run.first == run.last) return *values_[Index(run.first)];
  const auto upper = std::upper_bound(times_.begin() + run.first, times_.begin() + run.last, t);
  const auto i = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(run.first, static_cast<std::ptrdiff_t>(upper - times_.begin()) - 1));
  const double t0 = times_[i];
  const double t1 = times_[i + 1];
  const double y0 = *values_[i];
  const double y1 = *values_[i + 1];
  return y0 + (y1 - y0) * (t - t0) / (t1 - t0);
}

std::optional<double> TravelTimeCurve::operator()(double depart_time) const {
  for (int r = 0; r < static_cast<int>(runs_.size()); ++r) {
    const Run& run = runs_[Index(r)];
    if (depart_time >= times_[Index(run.first)] && depart_time <= times_[Index(run.last)]) {
      return Evaluate(r, depart_time);
    }
  }
  return std::nullopt;
}

std::vector<double> TravelTimeCurve::Grid(int run_index, int points_per_interval) const {
  const Run& run = runs_[Index(run_index)];
  std::vector<double> grid;
  grid.push_back(times_[Index(run.first)]);
  for (int i = run.first; i < run.last; ++i) {
    const double t0 = times_[Index(i)];
    const double t1 = times_[Index(i + 1)];
    for (int k = 1; k < points_per_interval; ++k) {
      grid.push_back(t0 + (t1 - t0) * k / points_per_interval);
    }
    grid.push_back(t1);  // the sample itself, exactly
  }
  return grid;
}

std::vector<TravelTimeCurve::Minimum> TravelTimeCurve::LocalMinima(int points_per_interval) const {
  assert(points_per_interval >= 1);
  std::vector<Minimum> minima;
  for (int r = 0; r < static_cast<int>(runs_.size()); ++r) {
    const Run& run = runs_[Index(r)];
    const std::vector<double> grid = Grid(r, points_per_interval);
    std::vector<double> values;
    values.reserve(grid.size());
    for (double t : grid) values.push_back(Evaluate(r, t));
    const std::size_t m = grid.size();
    for (std::size_t i = 0; i < m; ++i) {
      // Strict on the left, loose on the right: a flat bottom counts once, at its left end.
      const bool left = i == 0 || values[i] < values[i - 1];
      const bool right = i + 1 == m || values[i] <= values[i + 1];
      if (!left || !right) continue;
      Minimum minimum{.depart_time = grid[i], .travel_time = values[i], .run = r};
      int nearest = run.first;
      for (int s = run.first; s <= run.last; ++s) {
        if (std::abs(times_[Index(s)] - grid[i]) < std::abs(times_[Index(nearest)] - grid[i])) {
          nearest = s;
        }
      }
      minimum.nearest_sample = nearest;
      minima.push_back(minimum);
    }
  }
  std::stable_sort(minima.begin(), minima.end(), [](const Minimum& a, const Minimum& b) {
    return a.travel_time < b.travel_time;
  });
  return minima;
}

std::vector<std::pair<double, double>> TravelTimeCurve::Plot(int points_per_interval) const {
  assert(points_per_interval >= 1);
  std::vector<std::pair<double, double>> points;
  for (int r = 0; r < static_cast<int>(runs_.size()); ++r) {
    for (double t : Grid(r, points_per_interval)) points.emplace_back(t, Evaluate(r, t));
  }
  return points;
}

}  // namespace zermelo::core
