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
//
// Then it seeks the continuous optimum itself (optimal_control): core/control's shooting solves
// for the fastest extremal within the refined route's time (no faster route can take longer, so
// that bound is the horizon and keeps the solve cheap), the trajectory becomes straight legs with
// waypoints where it turns (core/control/trajectory_legs.h, up to max_waypoints), and the same
// BFGS polishes them on re-flown time. That route is kept only if it re-flies faster. A leg that
// cannot be flown (held, clear of obstacles, inside the domain) is split where the trajectory is
// midway along it. Where the trajectory itself touches an obstacle or leaves the field's domain,
// or no flyable polyline fits max_waypoints, or the solver finds no extremal, the refinement keeps
// the BFGS route and says why (stats.control).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/termination.h"
#include "core/route/leg_flight.h"
#include "core/search/search.h"

namespace zermelo::core {

// The largest waypoint cap the front ends accept: every one is a BFGS dimension pair.
inline constexpr int kMaxRefinementWaypoints = 256;

struct RefinementOptions {
  int max_waypoints = 16;    // including start and goal, in [2, kMaxRefinementWaypoints]
  int max_iterations = 200;  // > 0
  double relative_tolerance =
      1e-5;  // stop when an iteration gains less than this fraction of the time, > 0
  bool optimal_control = true;  // seed a second refinement from the optimal-control trajectory
  // Waypoints on the optimal trajectory: until every point of it lies within this fraction of
  // |goal - start| of its leg (or max_waypoints), in [0, 1).
  double control_deviation = 1e-4;
  std::int64_t control_max_trajectories = 20000;  // shooting budget, >= 256
  Status Validate() const;                        // INVALID_ARGUMENT naming the field
};

// What became of the optimal-control seed.
enum class ControlSeed {
  kOff,           // optimal_control off, or stopped before it
  kUsed,          // the polished control route re-flew fastest: it is the result
  kNotFaster,     // flown and polished, but no faster than the BFGS route
  kNotConverged,  // the solver found no extremal within the refined route's time (or failed)
  kBlocked,       // the trajectory touches an obstacle or leaves the domain
  kUnflyable,     // no polyline along it within max_waypoints has every leg flyable
};
std::string_view ControlSeedName(ControlSeed seed);  // "off", "used", "not-faster", ...

struct RefinementStats {
  int iterations = 0;  // quasi-Newton iterations (each one gradient and one line search)
  std::uint64_t legs_flown = 0;
  std::uint64_t current_model_calls = 0;
  int splits = 0;  // times legs were split to add waypoints
  // kDeadline / kCancelled when `stop` fired (the path is the best found until then);
  // kIterationCap when max_iterations ran out before convergence.
  Termination termination = Termination::kCompleted;
  ControlSeed control = ControlSeed::kOff;
  // The optimal-control trajectory's travel time, where the solver converged on one that keeps
  // clear of obstacles and inside the domain: a bound no route of straight legs can beat.
  std::optional<double> control_travel_time;
  std::int64_t control_trajectories = 0;  // shots the solver integrated
  std::string control_detail;             // the solver's message when kNotConverged
};

struct RefinedPath {
  std::vector<PathPoint> path;  // re-flown arrival times
  RefinementStats stats;
};

// Never slower than `path` (it returns `path` re-flown when nothing better is found); at most
// max_waypoints points (when the input has more, it may keep the input's count); no leg touches an
// obstacle; start and goal unchanged. INVALID_ARGUMENT for bad options or context, a path of fewer
// than 2 points or one that cannot be flown. When `stop` fires it returns the best path so far
// (stats.termination): the input is always a usable answer. Not slower than the BFGS route either:
// the control route replaces it only when it re-flies faster.
Result<RefinedPath> RefinePath(const std::vector<PathPoint>& path, const FlightContext& context,
                               const RefinementOptions& options, const StopCondition& stop = {});

}  // namespace zermelo::core
