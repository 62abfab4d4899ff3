// One model's route flown through another model's currents: how robust is model A's route if
// model B is right.
//
// The route's waypoints (lon/lat, put in the other world's frame) are flown leg by leg with
// core/route/leg_flight.h's LegFlyer, at the route's speed through the water and the mission's
// integration tolerance, leaving at the route's departure: exactly how a plan's own times are
// flown, so a route re-flown through its own world arrives when its plan says. When a leg cannot
// be flown the result says why in a pilot's words (a leg crossing the model's land or a keep-out
// zone, a waypoint outside its area, a leg the glider cannot hold against its current, an arrival
// after its last time). Pure function of its inputs; thread-safe over shared worlds.
#pragma once

#include <optional>
#include <string>

#include "core/cost/edge_cost.h"
#include "core/mission/mission.h"
#include "core/plan/plan.h"

namespace zermelo::core {

struct RouteFlight {
  std::optional<double> arrival;  // at the last waypoint, in the world's time; unset: cannot fly
  std::string cannot_fly;         // why, when it cannot
};

// `route` is a plan of at least two waypoints (else it cannot fly: "the route has no waypoints");
// `world` the other model's (MissionResult::world); `cost` the mission's speed and tolerance.
RouteFlight ReFlyRoute(const Plan& route, const MissionWorld& world, const EdgeCostOptions& cost);

}  // namespace zermelo::core
