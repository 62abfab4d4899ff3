// What zermelo-plan prints in forecast mode: one JSON object (--json) or a table for a pilot.
#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

#include "core/search/search.h"
#include "plan/forecast_options.h"

namespace zermelo::plan {

// Keys in a stable order: method, forecast {path, grid, nx, ny, depths, times, bytes, load_s,
// interpolation}, start and goal {lon, lat}, depart (RFC 3339), speed, grid_m, sectors, dive
// (null or {climb_to_m, dive_to_m}), tolerance, outcome, travel_time (seconds, null unless
// reached), arrival (RFC 3339 or null), waypoints (list of {lon, lat, time}, time the RFC 3339
// arrival with milliseconds, plus x_m, y_m in the mission's local frame and t the Unix time in
// seconds), stats {cfc, cmc, settled, wall_s, zermelo_fallback}.
nlohmann::ordered_json ForecastPlanToJson(const ForecastSetup& setup,
                                          const core::SearchResult& result);

// A waypoint table in degrees and UTC, then one summary line.
void WriteForecastPlanTable(std::ostream& out, const ForecastSetup& setup,
                            const core::SearchResult& result);

}  // namespace zermelo::plan
