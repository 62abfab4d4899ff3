// What zermelo-plan prints for an analytic field: one JSON object (--json). The table is
// WriteMissionTable (mission_output.h).
#pragma once

#include <nlohmann/json.hpp>

#include "core/mission/mission.h"
#include "plan/plan_options.h"

namespace zermelo::plan {

// The mission's result with an echo of the inputs, keys in a stable order: method, field, start,
// goal (the last), goals, t0, grid, sectors, speed, tolerance, smooth, refine, corridor, then
// AddMissionJson's keys (mission_output.h). Doubles keep full precision.
nlohmann::ordered_json PlanToJson(const PlanSetup& setup, const core::MissionRequest& request,
                                  const core::MissionResult& result);

}  // namespace zermelo::plan
