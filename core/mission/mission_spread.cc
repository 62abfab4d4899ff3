#include "core/mission/mission_spread.h"

#include <utility>
#include <vector>

namespace zermelo::core {

Status AddEtaSpread(const MissionRequest& request, MissionResult& result, ThreadPool* pool,
                    const StopCondition& stop) {
  if (!request.eta_spread) return OkStatus();
  if (Status s = request.eta_spread->Validate(); !s.ok()) {
    return {s.code(), "eta_spread." + s.message()};
  }
  const Plan& plan = result.plan;
  if (result.outcome == MissionOutcome::kUnreachable || plan.waypoints.size() < 2) {
    return OkStatus();
  }
  if (!result.world) return Internal("eta_spread: the plan has no world to fly through");
  std::vector<Vec2> route;
  route.reserve(plan.waypoints.size());
  for (const PlanWaypoint& w : plan.waypoints) route.push_back(w.local);
  FlightContext context;
  context.field = result.world->field.get();
  context.obstacles = result.world->obstacles.get();
  context.cost.speed = request.speed;
  context.cost.relative_tolerance = request.tolerance;
  context.depth_m = result.world->depth_m;
  Result<EtaSpread> spread = FlyEtaSpread(route, plan.depart_time, plan.arrival_time(), context,
                                          *request.eta_spread, pool, stop);
  if (!spread.ok()) return spread.status();
  result.eta_spread = std::move(spread).value();
  return OkStatus();
}

}  // namespace zermelo::core
