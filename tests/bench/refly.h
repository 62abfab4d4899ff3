// Re-flying a route with an integrator that shares nothing with core's EdgeCost.
//
// Each straight leg is flown at constant speed through the water, the ground speed coming from the
// line-circle formula s = e.w + sqrt((e.w)^2 + V^2 - |w|^2) with w taken straight from the field;
// dt/ds = 1/s is integrated by Boost.Odeint's controlled Dormand-Prince 5(4) stepper.
#pragma once

#include <vector>

#include "core/field/current_field.h"
#include "core/search/search.h"

namespace zermelo::bench {

// Arrival time at the last point of `path` when leaving its first point at path.front().time and
// holding every leg, or NaN when some leg cannot be held (or the path has fewer than two points).
double ReflyArrivalTime(const core::CurrentField& field, const std::vector<core::PathPoint>& path,
                        double speed, double tolerance = 1e-12);

// The same flight, with the arrival time at every point of `path` (the first is its own time):
// element n equals ReflyArrivalTime of the path's first n + 1 points, in one pass. From the first
// leg that cannot be held on, the times are NaN.
std::vector<double> ReflyArrivalTimes(const core::CurrentField& field,
                                      const std::vector<core::PathPoint>& path, double speed,
                                      double tolerance = 1e-12);

}  // namespace zermelo::bench
