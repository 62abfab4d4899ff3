// The part of zermelo-plan's output that both modes share: the mission's result.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/mission/mission.h"

namespace zermelo::plan {

// Adds to `out`, in this order: outcome ("reached", "approximate" or "unreachable"), reason (null
// when reached; where it stopped when approximate), termination {reason ("completed",
// "iteration-cap", "deadline", "cancelled"), stage}, travel_time (null when unreachable), arrival
// (forecasts: RFC 3339 or null), warnings, waypoints, legs, departure (null without a window:
// {best, best_travel_time, samples [{depart, travel_time, excluded}], refinements, searches,
// samples_planned, termination}), smoothing {graph_waypoints, graph_travel_time, waypoints,
// travel_time}, refinement (null unless refined: {waypoints, travel_time,
// optimal_control_travel_time (null unless the solver converged on every leg), control [per leg:
// used, not-faster, ...]}) and stats {cfc, cmc, settled, searches, wall_s, zermelo_fallback}.
// Waypoints are {x, y, t} for an analytic field, {lon, lat, time, x_m, y_m, t} for a forecast (time
// RFC 3339 with milliseconds, t the Unix time).
void AddMissionJson(nlohmann::ordered_json& out, const core::MissionResult& result);

// The time as the mission reads it: RFC 3339 for forecasts, the number otherwise.
nlohmann::ordered_json TimeJson(const core::MissionResult& result, double t);

// The waypoint table with each leg's heading, then one summary line "outcome reached, travel time
// ..." (hours and the ETA for forecasts; "outcome approximate (deadline during refining: the
// route found until then), travel time ..." for an approximate plan), for a refined plan a line
// "travel times: graph ..., smoothed ..., refined ..., optimal control ... (seed used)", any
// warnings, and the departure search's best.
void WriteMissionTable(std::ostream& out, const core::MissionResult& result);

}  // namespace zermelo::plan
