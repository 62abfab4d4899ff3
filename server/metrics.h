// Metrics: what the server counts (calls, refusals, forecast cache, plans), recorded with one
// call per event. PlannerService and ForecastCache see only this interface: NoMetrics() does
// nothing (metrics off, and the default for tests), PrometheusMetrics (prometheus_metrics.h) keeps
// the figures /metrics serves. Implementations are thread-safe and never block for long: they are
// called from gRPC's reactions and from workers.
#pragma once

#include <cstddef>
#include <string_view>

#include <grpcpp/support/status.h>

#include "server/forecast_cache.h"

namespace zermelo::core {
struct MissionResult;
}  // namespace zermelo::core

namespace zermelo::server {

// Why a call was refused before any work was done.
enum class Refusal { kQueueFull, kShuttingDown };

class Metrics : public ForecastCacheObserver {
 public:
  // A call is over: its method ("PlanMission"), the status the client saw, and its latency.
  virtual void CallDone(std::string_view method, grpc::StatusCode code, double seconds) = 0;
  virtual void Refused(Refusal reason) = 0;
  // A request looked its forecast up in the cache: found loaded, or not (it read the file, or
  // waited for a read already under way, or the read failed).
  virtual void CacheLookup(bool hit) = 0;
  // A mission was planned to an outcome (reached, approximate, unreachable): its search figures,
  // and its departure search when it had a window.
  virtual void PlanDone(const core::MissionResult& result) = 0;
};

// The do-nothing Metrics (a process-wide instance: it has no state).
Metrics& NoMetrics();

}  // namespace zermelo::server
