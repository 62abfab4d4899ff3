// The ETA spread of a planned mission: request.eta_spread's members re-fly result.plan's route
// through the world it was planned in (result.world: the same field, held past its end when the
// plan was, the same obstacles, depth and integration tolerance), at request.speed. The service
// and zermelo-plan call it after PlanMission, before the result is converted.
#pragma once

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/thread_pool.h"
#include "core/mission/mission.h"

namespace zermelo::core {

// Sets result.eta_spread when request.eta_spread is set and the plan has a route (reached or
// approximate); an unreachable plan gets none. A stop during the spread is no error: the spread
// says how many members finished (core/spread/eta_spread.h). INVALID_ARGUMENT naming
// "eta_spread.<field>" for bad options, INTERNAL when the result has no world.
Status AddEtaSpread(const MissionRequest& request, MissionResult& result, ThreadPool* pool,
                    const StopCondition& stop);

}  // namespace zermelo::core
