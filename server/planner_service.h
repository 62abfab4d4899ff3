// PlannerService: the zermelo.v1.Planner API over core (gRPC callback API, STYLE.md section 5).
//
// Reactions never block: anything that may take time (sampling, planning) runs as a job on the
// bounded WorkQueue, and a full queue answers RESOURCE_EXHAUSTED at once. A call whose forecast
// must be read first holds its queue slot, not a worker, while the cache's loader threads read it.
// Each call's deadline (capped by config.max_deadline_s, which also applies to calls without
// one; planning stops 5 % of a client's deadline, at most 1 s, before it, to send an approximate
// answer in time) and its cancellation become the core::StopCondition the search polls, so a
// cancelled plan frees its worker promptly. Forecasts come from the ForecastCache (loaded once,
// shared, immutable) or are built in ("jet"). One info log line per call: method, request id, code,
// duration_ms, peer (server/log_format.h), and for a planned mission one "plan" line with its
// outcome, termination and stage; lines logged by a call's work carry its method and
// request id. Each call's request id (the client's x-request-id, or a new one: request_id.h) is
// returned in its trailing metadata. Thread-safe; must outlive the grpc::Server it is
// registered with.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/forecast/bathymetry.h"
#include "server/forecast_cache.h"
#include "server/forecast_catalog.h"
#include "server/metrics.h"
#include "server/resolved_forecast.h"
#include "server/server_config.h"
#include "server/work_queue.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::server {

template <typename Event>
class StreamReactor;
class UnaryReactor;

class PlannerService final : public v1::Planner::CallbackService {
 public:
  // `cache`, `queue` and `metrics` (calls, refusals, cache lookups, plans) must outlive the
  // service.
  PlannerService(ServerConfig config, ForecastCatalog catalog, ForecastCache* cache,
                 WorkQueue* queue, Metrics* metrics = &NoMetrics());

  // New calls are refused with UNAVAILABLE from now on; calls under way go on.
  void BeginShutdown() { shutting_down_ = true; }

  // The forecast a request names: a built-in, or a file of the catalog through the cache (which
  // may load it and waits for that: startup and tests only, never a reaction or a worker).
  // `field` names it in errors.
  core::Result<ResolvedForecast> Resolve(const std::string& id, std::string_view field);
  // Resolve without waiting: `ready` gets its answer at once on this thread when no load is
  // needed, else on one of the cache's loader threads when the load ends (`reload` reads the file
  // again). Never blocks, so reactions may call it.
  using Resolved = core::Result<ResolvedForecast>;
  using ResolvedCallback = std::function<void(Resolved)>;
  void ResolveAsync(const std::string& id, std::string_view field, bool reload,
                    ResolvedCallback ready);
  bool IsLoaded(const std::string& id);  // a built-in, or in the cache now
  // The bathymetry file a request's `bathymetry` names, by id or file name in the forecast
  // directory (the catalog's rules: no paths, no "..", no symlink out of it), read afresh (not
  // cached) within the cache's byte bound. Errors name the field `bathymetry` and the file by its
  // file name. Reads a file: call it from a worker, not a reaction.
  core::Result<std::shared_ptr<const core::Bathymetry>> LoadBathymetry(const std::string& id) const;
  // Every forecast the server knows (built in, loaded, or a file it can load), by id.
  std::map<std::string, v1::Forecast> AllForecasts();
  const std::vector<BuiltinField>& builtins() const { return builtins_; }

  grpc::ServerUnaryReactor* ListForecasts(grpc::CallbackServerContext* context,
                                          const v1::ListForecastsRequest* request,
                                          v1::ListForecastsResponse* response) override;
  grpc::ServerUnaryReactor* GetForecast(grpc::CallbackServerContext* context,
                                        const v1::GetForecastRequest* request,
                                        v1::Forecast* response) override;
  grpc::ServerUnaryReactor* LoadForecast(grpc::CallbackServerContext* context,
                                         const v1::LoadForecastRequest* request,
                                         v1::LoadForecastResponse* response) override;
  grpc::ServerUnaryReactor* SampleCurrents(grpc::CallbackServerContext* context,
                                           const v1::SampleCurrentsRequest* request,
                                           v1::SampleCurrentsResponse* response) override;
  grpc::ServerWriteReactor<v1::PlanMissionEvent>* PlanMission(
      grpc::CallbackServerContext* context, const v1::PlanMissionRequest* request) override;
  grpc::ServerWriteReactor<v1::OptimizeDepartureEvent>* OptimizeDeparture(
      grpc::CallbackServerContext* context, const v1::OptimizeDepartureRequest* request) override;
  // The work is server/compare_forecasts.h's.
  grpc::ServerWriteReactor<v1::CompareForecastsEvent>* CompareForecasts(
      grpc::CallbackServerContext* context, const v1::CompareForecastsRequest* request) override;

 private:
  struct CallInfo;
  CallInfo StartCall(grpc::CallbackServerContext* context, const char* method,
                     const google::protobuf::Message* request) const;
  // A reactor that logs and counts the call (with the status the client saw) when it is over.
  UnaryReactor* NewUnaryReactor(grpc::CallbackServerContext* context, const CallInfo& call);
  // The per-call log line and metrics.
  void CallDone(const CallInfo& call, const grpc::Status& status);
  // Whether a call may start: UNAVAILABLE while shutting down, then `refusal` when it is not OK,
  // then RESOURCE_EXHAUSTED when the queue is full (each counted); OK with a queue slot reserved.
  grpc::Status Admit(const grpc::Status& refusal);
  // Resolve's answer when it needs no read (an error, a built-in, or a loaded forecast unless
  // `reload`); nullopt, with `entry` set, when the catalog's file must be read.
  std::optional<Resolved> ResolveWithoutLoading(const std::string& id, std::string_view field,
                                                bool reload, CatalogEntry& entry);
  // The forecast a call works on: its id, the request field that names it, and whether to read
  // the file again.
  struct ForecastNeed {
    std::string id;
    const char* field = "";
    bool reload = false;
  };
  // A call's work as a job on the queue. Refused at once (UNAVAILABLE while shutting down, then
  // `refusal` when it is not OK, RESOURCE_EXHAUSTED when the queue is full); otherwise its slot is
  // held while `need` is resolved (ResolveAsync: a load runs on the cache's loader threads and
  // holds no worker), then `job` runs on a worker with the resolution (an error included), an
  // exception escaping it becomes INTERNAL, and its status finishes the call.
  grpc::ServerUnaryReactor* SubmitUnary(grpc::CallbackServerContext* context, const char* method,
                                        const google::protobuf::Message* request,
                                        const grpc::Status& refusal, const ForecastNeed& need,
                                        std::function<grpc::Status(const Resolved&)> job);
  template <typename Event>
  grpc::ServerWriteReactor<Event>* SubmitStream(
      grpc::CallbackServerContext* context, const char* method,
      const google::protobuf::Message* request, const grpc::Status& refusal,
      const ForecastNeed& need,
      std::function<grpc::Status(StreamReactor<Event>*, const CallInfo&, const Resolved&)> job);

  // SubmitStream over several forecasts: the slot is held while every one of `ids` is resolved
  // (in parallel, on the cache's loader threads; `field` then "[k]" names each in errors), then
  // `job` runs on a worker with the resolutions in the order of `ids`.
  using ResolvedList = std::vector<Resolved>;
  template <typename Event>
  grpc::ServerWriteReactor<Event>* SubmitStreamOverMany(
      grpc::CallbackServerContext* context, const char* method,
      const google::protobuf::Message* request, const grpc::Status& refusal,
      std::vector<std::string> ids, const std::string& field,
      std::function<grpc::Status(StreamReactor<Event>*, const CallInfo&, const ResolvedList&)> job);

  ServerConfig config_;
  ForecastCatalog catalog_;
  ForecastCache* cache_;
  WorkQueue* queue_;
  Metrics* metrics_;
  std::vector<BuiltinField> builtins_;
  std::vector<std::string> server_dirs_;  // the forecast directory's names, cut from statuses
  std::atomic<bool> shutting_down_{false};
};

}  // namespace zermelo::server
