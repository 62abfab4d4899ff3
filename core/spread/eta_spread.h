// The ETA spread: how late or early a plan's glider arrives when the ocean and the glider are not
// what the forecast and the plan assumed. N Monte Carlo members each re-fly the plan's final route
// (its waypoints, steered to in turn: each straight leg held at constant speed through the water,
// timed by EdgeCost exactly as the plan's legs are, core/route/leg_flight.h) through their own
// ocean under the error model of core/spread/error_model.h.
//
// Where a member cannot hold a leg (the current across it is too strong) it homes on the leg's
// waypoint as a Slocum does (core/spread/homing.h): it steers for the waypoint from wherever it is
// pushed, until within capture_radius, and flies the next leg from there. A member cannot fly the
// route when it leaves the forecast (its domain, or the end of its span), hits land or an
// obstacle, or takes longer than time_cap_factor times the plan's travel time. Members run in
// parallel on the caller's pool (and the calling thread); each draws from its own stream seeded by
// (seed, member index), so the result depends on the seed alone, not on the pool's size or the
// order the members finish. A StopCondition that fires ends the spread after the members already
// running: the result says how many finished and why it stopped, and summarises those (a spread of
// the first members, not a biased subset: members are started in index order).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/termination.h"
#include "core/common/thread_pool.h"
#include "core/common/vec2.h"
#include "core/route/leg_flight.h"
#include "core/spread/arrival_summary.h"
#include "core/spread/error_model.h"

namespace zermelo::core {

struct EtaSpreadOptions {
  int members = 100;  // N, >= 1 (a caller's cap is its own: the service's is 1000)
  std::uint64_t seed = 1;
  EtaErrorModel model;
  // A member taking longer than this times the plan's travel time cannot fly the route: > 1.
  double time_cap_factor = 3.0;
  // A homing member has reached its waypoint within this distance (planar units: metres for
  // forecasts; 100 m is the Slocum goto file's default): > 0.
  double capture_radius = 100.0;

  // INVALID_ARGUMENT naming the field (members, time_cap_factor, capture_radius, or the
  // model's field).
  Status Validate() const;
};

struct EtaSpread {
  int members = 0;   // asked for
  int finished = 0;  // flown to the end (all of them unless stopped)
  std::uint64_t seed = 0;
  double depart_time = 0.0;
  double plan_arrival = 0.0;  // the plan's own arrival, for comparison
  ArrivalSummary arrival;     // over the finished members; failed = those that cannot fly
  Termination termination = Termination::kCompleted;  // kDeadline / kCancelled when stopped
  // Per member index: the arrival, +inf when it cannot fly the route, NaN when not flown.
  std::vector<double> member_arrivals;

  double failed_fraction() const {
    return finished > 0 ? static_cast<double>(arrival.failed) / finished : 0.0;
  }
};

// The spread of flying `route` (planar points, at least 2) from depart_time, where the plan
// itself arrives at plan_arrival > depart_time, through `context` (the plan's field, obstacles,
// speed and tolerance: ValidateFlightContext). INVALID_ARGUMENT for bad options or inputs.
Result<EtaSpread> FlyEtaSpread(const std::vector<Vec2>& route, double depart_time,
                               double plan_arrival, const FlightContext& context,
                               const EtaSpreadOptions& options, ThreadPool* pool,
                               const StopCondition& stop = {});

}  // namespace zermelo::core
