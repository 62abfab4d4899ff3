// Straight legs from a continuous optimal trajectory: what a glider can fly of it.
//
// A glider holds a heading per leg, so the optimal trajectory (core/control/zermelo_shooting.h)
// becomes a polyline through some of its own points. The waypoints go where the trajectory turns:
// adaptively, each new one at the trajectory point furthest from the chord of the leg it lies on
// (Douglas-Peucker, greediest first), until every point lies within `tolerance` of its leg or the
// polyline has `max_waypoints` points. Legs of a trajectory that swings back across its own chord
// are split there as well, since the furthest point decides regardless of side.
#pragma once

#include <cstddef>
#include <vector>

#include "core/common/vec2.h"
#include "core/control/zermelo_shooting.h"

namespace zermelo::core {

// The polyline's points as increasing indices into `trajectory`, its first and last points
// included (so start and goal); 2 when the trajectory has 2 or more points, at most
// max(2, max_waypoints). `tolerance` is a distance in the trajectory's units, >= 0 (0: use every
// waypoint the cap allows, where any point strays from its leg). Empty for an empty trajectory.
std::vector<std::size_t> TrajectoryWaypoints(const std::vector<TrajectoryPoint>& trajectory,
                                             int max_waypoints, double tolerance);

// Splits leg k of `indices` (between indices[k] and indices[k + 1]) at the trajectory point
// midway in time; false when no trajectory point lies strictly between its ends.
bool SplitTrajectoryLeg(const std::vector<TrajectoryPoint>& trajectory,
                        std::vector<std::size_t>& indices, std::size_t k);

}  // namespace zermelo::core
