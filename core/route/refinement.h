// Refinement beyond the paper: from the smoothed path toward the true time optimum.
//
// The smoothed path can only use the graph's vertices. The refiner moves the interior waypoints
// continuously, minimising the honestly re-flown arrival time at the goal (LegFlyer, the same
// flights as FlyPolyline; an infeasible or blocked leg, or a waypoint outside the field's domain,
// costs +inf). Method: quasi-Newton (BFGS) on the 2(n - 2) coordinates with forward-difference
// gradients and an Armijo backtracking line search; a failed line search restarts from steepest
// descent, and a second failure means converged at this waypoint count. It works coarse to fine:
// once converged, it splits legs at their midpoints (longest duration first, at most doubling the
// count, up to max_waypoints) and optimises again, which costs nothing (a midpoint leaves the
// times as they were) and lets the polyline follow the curved optimum more closely.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/route/leg_flight.h"
#include "core/search/search.h"

namespace zermelo::core {

struct RefinementOptions {
  int max_waypoints = 16;    // including start and goal, >= 2
  int max_iterations = 200;  // > 0
  double relative_tolerance =
      1e-5;                 // stop when an iteration gains less than this fraction of the time, > 0
  Status Validate() const;  // INVALID_ARGUMENT naming the field
};

struct RefinementStats {
  int iterations = 0;  // quasi-Newton iterations (each one gradient and one line search)
  std::uint64_t legs_flown = 0;
  std::uint64_t current_model_calls = 0;
  int splits = 0;        // times legs were split to add waypoints
  bool stopped = false;  // `stop` fired: the path is the best found until then
};

struct RefinedPath {
  std::vector<PathPoint> path;  // re-flown arrival times
  RefinementStats stats;
};

// Never slower than `path` (it returns `path` re-flown when nothing better is found); at most
// max_waypoints points (when the input has more, it may keep the input's count); no leg touches an
// obstacle; start and goal unchanged. INVALID_ARGUMENT for bad options or context, a path of fewer
// than 2 points or one that cannot be flown. When `stop` fires it returns the best path so far
// (stats.stopped): the input is always a usable answer.
Result<RefinedPath> RefinePath(const std::vector<PathPoint>& path, const FlightContext& context,
                               const RefinementOptions& options, const StopCondition& stop = {});

}  // namespace zermelo::core
