// The optimal-control reference solver for Zermelo's problem: the exact minimum travel time from a
// start to a goal through a time-varying CurrentField, at constant speed through the water.
//
// Every time-optimal path is an extremal of Zermelo's heading law
// (core/control/zermelo_dynamics.h), so the solver shoots on the initial heading theta0 alone. Each
// shot integrates x, y and theta with a controlled Dormand-Prince 5(4) stepper (Boost.Odeint) and
// its dense output, and records the trajectory's closest approach to the goal: the time, the
// distance and a signed miss (positive when the goal lies to the left of the motion over ground
// there). A shot through the goal is a zero of the signed miss.
//
// Jet-riding extremals are extremely sensitive to theta0, so a uniform scan alone misses them.
// After the first scan, heading intervals are bisected (breadth first) while the closest-approach
// points of their two ends lie far apart (`split_distance_fraction`), or while the ends pass near
// the goal and their points move by more than the smaller miss (a fold that may hide two roots),
// down to `min_heading_interval_rad`. Each bracketed sign change of the signed miss is then solved
// with TOMS 748 and kept only if its miss really goes below `goal_tolerance`: a sign change can
// also be a discontinuity, the closest approach jumping from one loop of the trajectory to another.
// The fastest hit wins.
//
// The closest-approach map grows more intricate with the horizon (more loops, more jumps), and so
// does the refinement's work, while every extremal that arrives within a horizon is a root of that
// horizon's miss. So the horizon starts at twice the lower bound |goal - start| / (V + speed bound)
// and doubles up to max_time, stopping at the first horizon with a hit: the same answer as one
// search over max_time, at a fraction of the cost. On the jet cases of DESIGN.md it reproduces T*
// to about 3e-10 with the default options (tests/core/zermelo_shooting_test.cc).
//
// Thread-safe for concurrent calls (no shared state; the field is only read).
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/vec2.h"
#include "core/field/current_field.h"

namespace zermelo::core {

struct ShootingOptions {
  double speed = 0.5;                    // through the water (field units / time unit), > 0
  double max_time = 100.0;               // give up on a heading after this long, > 0
  double depth_m = 0.0;                  // depth at which the field is sampled, >= 0
  int initial_headings = 256;            // first uniform scan over [0, 2 pi), >= 4
  double goal_tolerance = 1e-9;          // miss distance accepted as a hit (field units), > 0
  double integration_tolerance = 1e-11;  // relative and absolute tolerance of the stepper
  // The scan and the refinement only decide where to look, so they fly with this looser tolerance
  // (about four times fewer steps); every bracket is re-flown and solved at integration_tolerance.
  double exploration_tolerance = 1e-8;  // never tighter than integration_tolerance
  // Refinement: bisect an interval while its ends' closest-approach points are further apart than
  // this fraction of |goal - start| (or the sign of the miss changes across a jump, or a fold may
  // hide a root), down to `min_heading_interval_rad` or `max_refinement_depth` bisections below the
  // first scan. Depth 0 turns refinement off: only the scan's own sign changes are solved.
  double split_distance_fraction = 0.02;
  double min_heading_interval_rad = 1e-10;
  int max_refinement_depth = 48;
  // A budget on the number of shots (scan, refinement and root solving together). When refinement
  // exhausts it, the brackets found so far are still solved and the result says it is incomplete.
  std::int64_t max_trajectories = 200000;

  // INVALID_ARGUMENT naming the first bad field.
  Status Validate() const;
};

struct TrajectoryPoint {
  double t = 0.0;  // absolute time, in the field's time frame
  Vec2 position = Vec2::Zero();
  double heading_rad = 0.0;  // through the water, counter-clockwise from +x
};

struct OptimalTrajectory {
  double travel_time = 0.0;  // arrival minus departure
  double initial_heading_rad = 0.0;
  double miss_distance = 0.0;  // distance from the goal at arrival (<= goal_tolerance)
  // Every accepted step of the stepper from departure to arrival; the last point is the arrival.
  std::vector<TrajectoryPoint> points;
  int extremals_found = 0;  // distinct headings that hit the goal within the final horizon
  std::int64_t trajectories_flown = 0;  // shots integrated, for budgets and tests
  bool refinement_complete = true;      // false when max_trajectories cut the refinement short
};

// The fastest extremal from `start` at `depart_time` to `goal`, in the field's frame and units.
// INVALID_ARGUMENT for bad options or non-finite inputs (naming the field); OUT_OF_RANGE when start
// or goal lies outside field.Domain() or depart_time outside field.Span(); NOT_FOUND when no
// heading reaches the goal within max_time; DEADLINE_EXCEEDED or CANCELLED when `stop` fires
// (polled during every shot), since a partial search cannot vouch for optimality. start == goal is
// a zero-time hit.
Result<OptimalTrajectory> SolveZermelo(const CurrentField& field, const Vec2& start,
                                       const Vec2& goal, double depart_time,
                                       const ShootingOptions& options,
                                       const StopCondition& stop = {});

}  // namespace zermelo::core
