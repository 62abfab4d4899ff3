// Path smoothing in a time-varying flow (paper section 4): merging legs of a graph path.
//
// A graph path zig-zags along the stencil's few directions. From the last kept waypoint A the
// smoother flies straight to the waypoints after the next one, in order (II, III); a merge A -> P
// is accepted while it arrives at P no later than the current path does (IV) and, flying the rest
// of the current path on from there, reaches the goal no later (V): in a time-varying flow an
// earlier arrival at P can still mean a later one at the goal. At the first refused merge the
// waypoint before P is kept and merging restarts from it (VI). Passes repeat until the number of
// waypoints stops changing (I). Every time is a re-flight (core/route/leg_flight.h), never the
// graph's own, and a merged leg that touches an obstacle is infeasible.
//
// Comparisons allow 1e-2 x the edge tolerance x the travel time (1e-7 relative by default) for
// integration noise, so that collinear waypoints merge although EdgeCost times the one long leg and
// the two short ones a few 1e-8 apart; the result is never later than the input beyond that
// (a bound over all merges, not per merge).
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/termination.h"
#include "core/route/leg_flight.h"
#include "core/search/search.h"

namespace zermelo::core {

struct SmoothingStats {
  int passes = 0;
  std::uint64_t legs_flown = 0;           // EdgeCost calls
  std::uint64_t current_model_calls = 0;  // CMC
  // kDeadline / kCancelled when `stop` fired: the path is the one merged until then.
  Termination termination = Termination::kCompleted;
};

struct SmoothedPath {
  std::vector<PathPoint> path;  // a subset of the input's points, with re-flown arrival times
  SmoothingStats stats;
};

// Merges legs of a graph path (start and goal inclusive, times = arrival times as the search
// returns them) while the merged leg arrives sooner (checks III/IV) and the goal is reached no
// later (check V), until the waypoint count stops changing; merged legs never touch an obstacle.
// The result is never slower than `path` (re-flown in `context`). INVALID_ARGUMENT for a path with
// fewer than 2 points, non-finite points, a path that cannot be flown in `context`, or a bad
// context. When `stop` fires it returns the path merged so far (stats.termination says so): every
// accepted merge keeps the path consistent and no later at the goal, so it is always flyable
// (the input itself, re-flown, when no merge was made). Only path.front().time is used: the other
// times are re-flown.
Result<SmoothedPath> SmoothPath(const std::vector<PathPoint>& path, const FlightContext& context,
                                const StopCondition& stop = {});

// Shared by smoothing and refinement: the checks on an input path, and the stop status.
Status ValidatePathToFly(const std::vector<PathPoint>& path, const FlightContext& context);
Status StopStatus(const StopCondition& stop);

}  // namespace zermelo::core
