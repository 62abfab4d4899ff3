#include "core/spread/arrival_summary.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace zermelo::core {

std::optional<double> SortedQuantile(std::span<const double> sorted, double p) {
  if (sorted.empty()) return std::nullopt;
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto j = static_cast<std::size_t>(std::floor(h));
  const double g = h - static_cast<double>(j);
  const double lo = sorted[j];
  const double hi = j + 1 < sorted.size() ? sorted[j + 1] : lo;
  if (!std::isfinite(lo) || (g > 0.0 && !std::isfinite(hi))) return std::nullopt;
  return g > 0.0 ? lo + g * (hi - lo) : lo;
}

ArrivalSummary SummarizeArrivals(std::span<const double> arrivals) {
  ArrivalSummary out;
  std::vector<double> sorted(arrivals.begin(), arrivals.end());
  std::sort(sorted.begin(), sorted.end());
  out.count = static_cast<int>(sorted.size());
  double sum = 0.0;
  int arrived = 0;
  for (const double t : sorted) {
    assert(!std::isnan(t));
    if (!std::isfinite(t)) {
      ++out.failed;
      continue;
    }
    sum += t;
    ++arrived;
  }
  if (arrived > 0) {
    out.mean = sum / arrived;
    out.min = sorted.front();
    out.max = sorted[static_cast<std::size_t>(arrived - 1)];
  }
  out.p10 = SortedQuantile(sorted, 0.1);
  out.p50 = SortedQuantile(sorted, 0.5);
  out.p90 = SortedQuantile(sorted, 0.9);
  return out;
}

}  // namespace zermelo::core
