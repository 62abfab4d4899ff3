// CompareForecasts' work: which forecasts a comparison plans through, the checks of its request,
// and the comparison itself (core/compare/model_comparison.h) streamed as zermelo.v1 events.
//
// The request is checked before any work (INVALID_ARGUMENT naming the field, planner.proto). The
// forecasts are named, or every one whose description (area, time span) holds the mission's
// points and departure; each model's plan runs as one item of the pool's ParallelFor and its
// ModelResult is posted as it ends, a failed one with its status; then the final CompareResult
// with the matrix (and the overlaid SVG map when asked). The call's deadline and cancellation
// stop every plan under way through `stop`.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "server/metrics.h"
#include "server/planner_service.h"
#include "server/server_config.h"
#include "server/stream_reactor.h"
#include "server/work_queue.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::server {

// The most forecasts one comparison plans through (named, or covering the mission): one colour
// each on the overlaid map, and n * n re-flights.
inline constexpr std::size_t kMaxComparedForecasts = 8;

// The request's own checks, before any forecast is looked at (planner.proto's list).
core::Status CheckCompareRequest(const v1::CompareForecastsRequest& request);

// The forecasts to resolve: the named ones, or (none named) every forecast `all` lists of the
// mission's kind (gridded for lon/lat positions, analytic for frame ones).
std::vector<std::string> ForecastsToResolve(const v1::CompareForecastsRequest& request,
                                            const std::map<std::string, v1::Forecast>& all);

// Why `forecast` does not cover `mission` (a point outside its area, the departure outside its
// time span), or nullopt when it does.
std::optional<std::string> NotCovering(const v1::MissionRequest& mission,
                                       const v1::Forecast& forecast);

// What the comparison needs of the call and the service.
struct ComparisonCall {
  const ServerConfig* config = nullptr;
  WorkQueue* queue = nullptr;
  Metrics* metrics = nullptr;
  std::chrono::steady_clock::time_point started;
  std::chrono::steady_clock::time_point deadline;
  // A status as the client may see it (server paths cut out).
  std::function<grpc::Status(const grpc::Status&)> scrub;
};

// The comparison over `forecasts` (ForecastsToResolve's ids, resolved in that order): events to
// `reactor`, the final one included; the status ends the call.
grpc::Status RunComparison(const v1::CompareForecastsRequest& request,
                           const std::vector<std::string>& ids,
                           const std::vector<PlannerService::Resolved>& forecasts,
                           const ComparisonCall& call,
                           StreamReactor<v1::CompareForecastsEvent>* reactor);

}  // namespace zermelo::server
