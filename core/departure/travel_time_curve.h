// TravelTimeCurve: the travel time as a function of the departure time, interpolated through the
// feasible samples of a departure search (paper section 5, step 2).
//
// Excluded samples split the samples into runs of consecutive feasible ones, and each run is
// interpolated on its own: the curve never bridges an excluded sample, since nothing is known of
// the travel time there. A run of 4 or more samples is interpolated by Boost.Math's makima, the
// modified Akima interpolant (Boost 1.74, Debian bookworm's, has no plain Akima: makima is Akima's
// scheme with weights that also keep flat stretches flat, so it overshoots less between samples
// where the travel time stalls); a run of 2 or 3 samples linearly (too few for Akima's slopes);
// a lone sample is a single point.
#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <boost/math/interpolators/makima.hpp>

namespace zermelo::core {

class TravelTimeCurve {
 public:
  // A run of consecutive feasible samples, by index into the samples (inclusive).
  struct Run {
    int first = 0;
    int last = 0;
  };
  // A local minimum of the curve found on a fine grid.
  struct Minimum {
    double depart_time = 0.0;
    double travel_time = 0.0;
    int run = 0;             // index into runs()
    int nearest_sample = 0;  // the run's sample closest in time
  };

  // `depart_times` strictly increasing; `travel_times` the same size, empty where excluded and
  // finite elsewhere (asserted).
  TravelTimeCurve(std::span<const double> depart_times,
                  std::span<const std::optional<double>> travel_times);

  const std::vector<Run>& runs() const { return runs_; }
  // The curve's value, or nothing outside every run.
  std::optional<double> operator()(double depart_time) const;
  // Local minima (including a run's ends where the curve rises away from them, and lone samples),
  // on a grid of `points_per_interval` points per sample interval; lowest travel time first.
  std::vector<Minimum> LocalMinima(int points_per_interval) const;
  // (depart, travel time) on the same kind of grid, run after run, in time order.
  std::vector<std::pair<double, double>> Plot(int points_per_interval) const;

 private:
  using Makima = boost::math::interpolators::makima<std::vector<double>>;

  double Evaluate(int run, double depart_time) const;  // depart_time within the run
  std::vector<double> Grid(int run, int points_per_interval) const;

  std::vector<double> times_;
  std::vector<std::optional<double>> values_;
  std::vector<Run> runs_;
  std::vector<std::optional<Makima>> makima_;  // per run, for runs of 4 or more samples
};

}  // namespace zermelo::core
