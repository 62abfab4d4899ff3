#include "core/compare/model_comparison.h"

#include <mutex>
#include <optional>
#include <string>
#include <utility>

namespace zermelo::core {

ModelComparison CompareModels(const std::vector<Result<MissionRequest>>& requests, ThreadPool* pool,
                              const ModelDoneCallback& done, const StopCondition& stop) {
  const std::size_t n = requests.size();
  std::vector<std::optional<Result<MissionResult>>> planned(n);
  std::mutex mutex;
  ParallelFor(static_cast<int>(n), pool, [&](int index) {
    const auto k = static_cast<std::size_t>(index);
    Result<MissionResult> result = requests[k].ok() ? PlanMission(*requests[k], nullptr, {}, stop)
                                                    : Result<MissionResult>(requests[k].status());
    const std::lock_guard lock(mutex);
    if (done) done(k, result);
    planned[k] = std::move(result);
    return true;
  });

  ModelComparison comparison;
  comparison.models.reserve(n);
  for (std::optional<Result<MissionResult>>& result : planned) {
    comparison.models.push_back(std::move(*result));
  }
  comparison.matrix.assign(n, std::vector<RouteFlight>(n));
  ParallelFor(static_cast<int>(n * n), pool, [&](int cell) {
    const std::size_t i = static_cast<std::size_t>(cell) / n;
    const std::size_t j = static_cast<std::size_t>(cell) % n;
    RouteFlight& out = comparison.matrix[i][j];
    const Result<MissionResult>& route = comparison.models[i];
    const Result<MissionResult>& field = comparison.models[j];
    if (!route.ok()) {
      out.cannot_fly = "no route: " + route.status().message();
    } else if (route->plan.waypoints.size() < 2) {
      out.cannot_fly = "no route: " + route->reason;
    } else if (!field.ok() || !field->world) {
      out.cannot_fly = "no field: " +
                       (field.ok() ? std::string("nothing was planned") : field.status().message());
    } else if (stop.ShouldStop()) {
      out.cannot_fly = "not re-flown: stopped";
    } else {
      EdgeCostOptions cost;
      cost.speed = requests[i]->speed;
      cost.relative_tolerance = requests[i]->tolerance;
      out = ReFlyRoute(route->plan, *field->world, cost);
    }
    return true;
  });
  return comparison;
}

}  // namespace zermelo::core
