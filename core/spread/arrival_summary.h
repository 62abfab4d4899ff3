// The statistics of a Monte Carlo spread's arrivals: quantiles, mean and extremes.
//
// A member that cannot fly the route never arrives: it ranks after every arrival (as +inf), so
// the share that cannot fly pushes the quantiles later instead of vanishing from them. Quantiles
// are the linear interpolation between order statistics (Hyndman and Fan's type 7, R's and
// NumPy's default): Q(p) = x[j] + g (x[j+1] - x[j]) with h = (n - 1) p, j = floor(h), g = h - j.
// A quantile that touches a member that cannot fly is unset: the route is not flown that often.
#pragma once

#include <optional>
#include <span>

namespace zermelo::core {

struct ArrivalSummary {
  int count = 0;   // members summarised
  int failed = 0;  // of them, +inf: cannot fly the route
  std::optional<double> p10, p50, p90;
  std::optional<double> mean, min, max;  // over the members that arrived
};

// `arrivals`: one per member, +inf for one that cannot fly; NaN is not allowed (asserted).
ArrivalSummary SummarizeArrivals(std::span<const double> arrivals);

// Q(p) of `sorted` (ascending, +inf allowed) as above; nullopt when empty or touching +inf.
std::optional<double> SortedQuantile(std::span<const double> sorted, double p);

}  // namespace zermelo::core
