// One mission planned through several forecasts (models) at once, and each model's route re-flown
// through every other model: the cross matrix a pilot reads to see how robust a route is.
//
// Each model's PlanMission runs as one item of ParallelFor on the caller's pool (the calling
// thread works too), so N models take about the time of the slowest when the pool has N workers.
// A model's failure (its request refused, a point outside it, a stop before its route) is its
// own: the others go on. The matrix is flown once every plan is done, its cells in parallel too;
// a model with no route has a row of "cannot fly", a model with no world (it failed before
// building one) a column of them. Thread-safe over shared forecasts, like PlanMission.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/thread_pool.h"
#include "core/compare/route_reflight.h"
#include "core/mission/mission.h"

namespace zermelo::core {

struct ModelComparison {
  std::vector<Result<MissionResult>> models;     // one per request, in order
  std::vector<std::vector<RouteFlight>> matrix;  // [route][field]
};

// Called once per model as its plan ends (or at once for a refused request), with its index;
// under a lock: never two at once, from the calling thread or the pool's.
using ModelDoneCallback = std::function<void(std::size_t, const Result<MissionResult>&)>;

// `requests`: each model's mission, or why it could not be made (that model's failure). A stop
// fires in every plan under way (each keeps what PlanMission keeps); cells not flown when it
// fires say "not re-flown: stopped".
ModelComparison CompareModels(const std::vector<Result<MissionRequest>>& requests, ThreadPool* pool,
                              const ModelDoneCallback& done = {}, const StopCondition& stop = {});

}  // namespace zermelo::core
