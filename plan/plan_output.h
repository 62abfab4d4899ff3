// What zermelo-plan prints: one JSON object (--json) or a table for a person.
#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

#include "core/search/search.h"
#include "plan/plan_options.h"

namespace zermelo::plan {

// The result with an echo of the inputs, keys in a stable order: method, field, start, goal, t0,
// grid, sectors, speed, tolerance, outcome, travel_time (null unless reached), waypoints (list of
// {x, y, t}, t the arrival time; empty unless reached), stats {cfc, cmc, settled, wall_s,
// zermelo_fallback}. Doubles keep full precision.
nlohmann::ordered_json PlanToJson(const PlanSetup& setup, const core::SearchResult& result);

// A table of waypoints and one summary line (outcome, travel time, CFC, CMC, wall time).
void WritePlanTable(std::ostream& out, const core::SearchResult& result);

}  // namespace zermelo::plan
