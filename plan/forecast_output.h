// What zermelo-plan prints in forecast mode: one JSON object (--json). The table is
// WriteMissionTable (mission_output.h).
#pragma once

#include <nlohmann/json.hpp>

#include "core/mission/mission.h"
#include "plan/forecast_options.h"

namespace zermelo::plan {

// Keys in a stable order: method, forecast {path, grid, nx, ny, depths, times, bytes, load_s,
// interpolation}, start, goal (the last) and goals {lon, lat}, depart (RFC 3339), speed, grid_m,
// sectors, dive (null or {climb_to_m, dive_to_m}), tolerance, smooth, refine, corridor_m,
// beyond_forecast, then AddMissionJson's keys (mission_output.h).
nlohmann::ordered_json ForecastPlanToJson(const ForecastSetup& setup,
                                          const core::MissionRequest& request,
                                          const core::MissionResult& result);

}  // namespace zermelo::plan
