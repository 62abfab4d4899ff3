#include "server/planner_service.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

#include <spdlog/spdlog.h>

#include "core/common/safe_text.h"
#include "core/common/status_macros.h"
#include "core/field/analytic_fields.h"
#include "core/mission/mission.h"
#include "core/mission/mission_spread.h"
#include "core/mission/sample_currents.h"
#include "server/compare_forecasts.h"
#include "server/error_details.h"
#include "server/forecast_description.h"
#include "server/forecast_pages.h"
#include "server/log_format.h"
#include "server/message_limits.h"
#include "server/request_conversion.h"
#include "server/request_id.h"
#include "server/result_conversion.h"
#include "server/status_mapping.h"
#include "server/stream_reactor.h"
#include "server/unary_reactor.h"

namespace zermelo::server {

using Clock = std::chrono::steady_clock;

struct PlannerService::CallInfo {
  const char* method = "";
  const google::protobuf::Message* request = nullptr;  // where error details look fields up
  std::string request_id;
  std::string peer;
  Clock::time_point started;
  Clock::time_point deadline;  // the client's, capped by config.max_deadline_s
};

namespace {

// The fields of every line logged about a call, from any thread.
std::vector<LogField> CallFields(const char* method, const std::string& request_id) {
  return {LogField::Text("method", method), LogField::Text("request_id", request_id)};
}

// The call's one info line. The formatter escapes the fields: the status message echoes client
// input (ids, file names), which must not forge a line.
void LogCall(const char* method, const std::string& request_id, const std::string& peer,
             Clock::time_point started, const grpc::Status& status) {
  std::vector<LogField> fields = CallFields(method, request_id);
  fields.push_back(LogField::Text("code", std::string(CodeName(status.error_code()))));
  fields.push_back(LogField::Number(
      "duration_ms", std::chrono::duration<double, std::milli>(Clock::now() - started).count(), 1));
  fields.push_back(LogField::Text("peer", peer));
  if (!status.ok()) fields.push_back(LogField::Text("error", status.error_message()));
  const ScopedLogFields scope(std::move(fields));
  spdlog::info("rpc");
}

// gRPC cancels a call whose deadline passed, so a cancellation at the deadline is the deadline.
grpc::Status StopStatus(const core::StopCondition& stop, Clock::time_point deadline) {
  if (stop.Cancelled() && Clock::now() < deadline) {
    return {grpc::StatusCode::CANCELLED, "the call was cancelled"};
  }
  return {grpc::StatusCode::DEADLINE_EXCEEDED, "the deadline passed before the work was done"};
}

// A core error as the client sees it; a stop that core reports as INVALID or INTERNAL is not.
grpc::Status FromCore(const core::Status& status, const core::StopCondition& stop,
                      Clock::time_point deadline) {
  if ((status.code() == core::StatusCode::kCancelled ||
       status.code() == core::StatusCode::kDeadlineExceeded) &&
      stop.ShouldStop()) {
    return StopStatus(stop, deadline);
  }
  return ToGrpcStatus(status);
}

// Runs a worker's body (within its call's log fields); an escaping exception is a bug:
// INTERNAL, logged, never sent.
grpc::Status Guarded(const std::function<grpc::Status()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    spdlog::error("rpc threw: {}", core::EscapeText(e.what(), 4096));
  } catch (...) {
    spdlog::error("rpc threw a non-standard exception");
  }
  return {grpc::StatusCode::INTERNAL, "internal error (logged by the server)"};
}

void SetElapsed(Clock::time_point started, v1::Progress* progress) {
  *progress->mutable_elapsed() =
      ToDuration(std::chrono::duration<double>(Clock::now() - started).count());
}

template <typename Event>
void PostStage(StreamReactor<Event>* reactor, v1::Stage stage, Clock::time_point started,
               const std::string& detail, double fraction = 0.0) {
  Event event;
  event.mutable_progress()->set_stage(stage);
  event.mutable_progress()->set_fraction(fraction);
  event.mutable_progress()->set_detail(detail);
  SetElapsed(started, event.mutable_progress());
  reactor->Post(std::move(event), true);
}

// What a final event may hold: the send bound less room for the event's own framing.
constexpr std::size_t kResultBytes = kMaxSendMessageBytes - 1024;

grpc::Status Busy(const WorkQueue& queue) {
  return WithErrorDetails(
      {grpc::StatusCode::RESOURCE_EXHAUSTED,
       "the server is busy: " + std::to_string(queue.running()) + " running and " +
           std::to_string(queue.queued()) + " queued of " +
           std::to_string(queue.threads() + queue.queue_capacity()) + " (retry later)"},
      nullptr, kQueueFullReason);
}

double FirstTime(const ResolvedForecast& forecast) {
  if (forecast.analytic()) {
    const core::TimeWindow span = forecast.builtin->field->Span();
    return span.Contains(0.0) ? 0.0 : span.begin;
  }
  return core::TimeSteps(forecast.gridded->grid).front();
}

// Core and load errors name a forecast file by its path on the server; the client named it by id
// or file name, and the server's layout is none of its business: the directory is cut out.
grpc::Status WithoutServerPaths(const grpc::Status& status,
                                const std::vector<std::string>& directories) {
  if (status.ok()) return status;
  std::string message = status.error_message();
  for (const std::string& directory : directories) {
    if (directory.size() < 2 || directory.front() != '/') continue;  // "/", relative: not a path
    for (const auto& [from, to] : {std::pair{directory + "/", std::string()},
                                   std::pair{directory, std::string("the forecast directory")}}) {
      for (std::size_t at = message.find(from); at != std::string::npos;
           at = message.find(from, at + to.size())) {
        message.replace(at, from.size(), to);
      }
    }
  }
  return {status.error_code(), message};
}

core::MissionSource SourceOf(const ResolvedForecast& forecast,
                             const core::InterpolationOptions& interpolation) {
  if (forecast.analytic()) {
    return core::AnalyticSource{forecast.id, forecast.builtin->field, nullptr};
  }
  return core::ForecastSource{forecast.id, forecast.gridded->grid, interpolation};
}

}  // namespace

PlannerService::PlannerService(ServerConfig config, ForecastCatalog catalog, ForecastCache* cache,
                               WorkQueue* queue, Metrics* metrics)
    : config_(std::move(config)),
      catalog_(std::move(catalog)),
      cache_(cache),
      queue_(queue),
      metrics_(metrics) {
  // Canonical first: it is the longer one when the configured path is relative or a symlink.
  server_dirs_ = {catalog_.directory().string(), config_.forecast_dir};
  if (config_.builtins) {
    builtins_.push_back({"jet",
                         "the meandering jet of DESIGN.md (dimensionless; x 0..10, y -4..4; "
                         "speed 1, grid 0.4)",
                         std::make_shared<core::MeanderingJet>()});
  }
}

PlannerService::CallInfo PlannerService::StartCall(grpc::CallbackServerContext* context,
                                                   const char* method,
                                                   const google::protobuf::Message* request) const {
  CallInfo call;
  call.method = method;
  call.request = request;
  RequestId request_id = TakeRequestId(context->client_metadata());
  call.request_id = std::move(request_id.id);
  // Before any Finish: the id reaches the client with the status, so that its error message can
  // name the log lines about the call.
  context->AddTrailingMetadata(kRequestIdKey, call.request_id);
  call.peer = context->peer();
  if (!request_id.refused.empty()) {
    const ScopedLogFields scope(CallFields(method, call.request_id));
    spdlog::warn("{}; using a generated id", request_id.refused);
  }
  call.started = Clock::now();
  const auto cap = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.max_deadline_s));
  const auto client_deadline = context->deadline();
  Clock::duration remaining = cap;
  if (client_deadline != std::chrono::system_clock::time_point::max()) {
    const auto left = std::chrono::duration_cast<Clock::duration>(client_deadline -
                                                                  std::chrono::system_clock::now());
    // Planning stops a little before the client's deadline, so that the route found until then
    // (an OUTCOME_APPROXIMATE answer) is converted and sent before gRPC cancels the call.
    remaining = std::min(cap, left - std::min<Clock::duration>(left / 20, std::chrono::seconds(1)));
  }
  call.deadline = call.started + remaining;
  return call;
}

void PlannerService::CallDone(const CallInfo& call, const grpc::Status& status) {
  LogCall(call.method, call.request_id, call.peer, call.started, status);
  metrics_->CallDone(call.method, status.error_code(),
                     std::chrono::duration<double>(Clock::now() - call.started).count());
}

UnaryReactor* PlannerService::NewUnaryReactor(grpc::CallbackServerContext* context,
                                              const CallInfo& call) {
  return new UnaryReactor(context, call.request,
                          [this, call](const grpc::Status& status) { CallDone(call, status); });
}

grpc::Status PlannerService::Admit(const grpc::Status& refusal) {
  if (shutting_down_) {
    metrics_->Refused(Refusal::kShuttingDown);
    return {grpc::StatusCode::UNAVAILABLE, "the server is shutting down"};
  }
  if (!refusal.ok()) return refusal;
  if (!queue_->TryReserve()) {
    metrics_->Refused(Refusal::kQueueFull);
    return Busy(*queue_);
  }
  return grpc::Status::OK;
}

grpc::ServerUnaryReactor* PlannerService::SubmitUnary(
    grpc::CallbackServerContext* context, const char* method,
    const google::protobuf::Message* request, const grpc::Status& refusal, const ForecastNeed& need,
    std::function<grpc::Status(const Resolved&)> job) {
  const CallInfo call = StartCall(context, method, request);
  UnaryReactor* reactor = NewUnaryReactor(context, call);
  if (const grpc::Status admitted = Admit(refusal); !admitted.ok()) {
    reactor->Complete(admitted);
    return reactor;
  }
  // The slot is held, not a worker, while the forecast loads.
  ResolveAsync(need.id, need.field, need.reload,
               [this, queue = queue_, reactor, call, job = std::move(job)](Resolved forecast) {
                 queue->SubmitReserved([this, reactor, call, job, forecast = std::move(forecast)] {
                   const ScopedLogFields fields(CallFields(call.method, call.request_id));
                   // A call that waited past its deadline, or was cancelled, does no work.
                   const core::StopCondition stop(reactor->stop_token(), call.deadline);
                   reactor->Complete(stop.ShouldStop() ? StopStatus(stop, call.deadline)
                                                       : WithoutServerPaths(
                                                             Guarded([&] { return job(forecast); }),
                                                             server_dirs_));
                 });
               });
  return reactor;
}

template <typename Event>
grpc::ServerWriteReactor<Event>* PlannerService::SubmitStream(
    grpc::CallbackServerContext* context, const char* method,
    const google::protobuf::Message* request, const grpc::Status& refusal, const ForecastNeed& need,
    std::function<grpc::Status(StreamReactor<Event>*, const CallInfo&, const Resolved&)> job) {
  const CallInfo call = StartCall(context, method, request);
  auto* reactor = new StreamReactor<Event>(
      context, request, [this, call](const grpc::Status& status) { CallDone(call, status); });
  if (const grpc::Status admitted = Admit(refusal); !admitted.ok()) {
    reactor->Complete(admitted);
    return reactor;
  }
  if (!IsLoaded(need.id)) PostStage(reactor, v1::STAGE_LOADING, call.started, need.id);
  // The slot is held, not a worker, while the forecast loads.
  ResolveAsync(need.id, need.field, need.reload,
               [this, queue = queue_, reactor, call, job = std::move(job)](Resolved forecast) {
                 queue->SubmitReserved([this, reactor, call, job, forecast = std::move(forecast)] {
                   const ScopedLogFields fields(CallFields(call.method, call.request_id));
                   reactor->Complete(WithoutServerPaths(
                       Guarded([&] { return job(reactor, call, forecast); }), server_dirs_));
                 });
               });
  return reactor;
}

template <typename Event>
grpc::ServerWriteReactor<Event>* PlannerService::SubmitStreamOverMany(
    grpc::CallbackServerContext* context, const char* method,
    const google::protobuf::Message* request, const grpc::Status& refusal,
    std::vector<std::string> ids, const std::string& field,
    std::function<grpc::Status(StreamReactor<Event>*, const CallInfo&, const ResolvedList&)> job) {
  const CallInfo call = StartCall(context, method, request);
  auto* reactor = new StreamReactor<Event>(
      context, request, [this, call](const grpc::Status& status) { CallDone(call, status); });
  if (const grpc::Status admitted = Admit(refusal); !admitted.ok()) {
    reactor->Complete(admitted);
    return reactor;
  }
  // Every resolution lands here, on whichever thread answers it; the last one submits the job.
  struct Pending {
    std::mutex mutex;
    std::vector<std::optional<Resolved>> resolved;
    std::size_t left = 0;
  };
  auto pending = std::make_shared<Pending>();
  pending->resolved.resize(ids.size());
  pending->left = ids.size();
  const auto run = [this, reactor, call, job = std::move(job)](ResolvedList forecasts) {
    queue_->SubmitReserved([this, reactor, call, job, forecasts = std::move(forecasts)] {
      const ScopedLogFields fields(CallFields(call.method, call.request_id));
      reactor->Complete(
          WithoutServerPaths(Guarded([&] { return job(reactor, call, forecasts); }), server_dirs_));
    });
  };
  if (ids.empty()) {
    run({});
    return reactor;
  }
  if (std::any_of(ids.begin(), ids.end(),
                  [this](const std::string& id) { return !IsLoaded(id); })) {
    PostStage(reactor, v1::STAGE_LOADING, call.started, "");
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    ResolveAsync(ids[k], field + "[" + std::to_string(k) + "]", false,
                 [pending, k, run](Resolved forecast) {
                   ResolvedList all;
                   {
                     const std::lock_guard lock(pending->mutex);
                     pending->resolved[k] = std::move(forecast);
                     if (--pending->left > 0) return;
                     for (std::optional<Resolved>& r : pending->resolved) {
                       all.push_back(std::move(*r));
                     }
                   }
                   run(std::move(all));
                 });
  }
  return reactor;
}

bool PlannerService::IsLoaded(const std::string& id) {
  const bool builtin = std::any_of(builtins_.begin(), builtins_.end(),
                                   [&](const BuiltinField& b) { return b.id == id; });
  return builtin || cache_->FindCurrent(id) != nullptr;
}

std::optional<PlannerService::Resolved> PlannerService::ResolveWithoutLoading(
    const std::string& id, std::string_view field, bool reload, CatalogEntry& entry) {
  if (id.empty()) {
    return core::InvalidArgument(std::string(field) +
                                 ": missing (ListForecasts lists the forecasts)");
  }
  if (core::Status s = CheckForecastId(id, field); !s.ok()) return s;
  for (const BuiltinField& builtin : builtins_) {
    if (builtin.id == id) return ResolvedForecast{id, nullptr, &builtin, false, {}};
  }
  if (!reload) {
    // A file replaced on disk (a new cycle) is not served from the cache: the Get below reads it.
    if (std::shared_ptr<const CachedForecast> loaded = cache_->FindCurrent(id)) {
      metrics_->CacheLookup(true);
      return ResolvedForecast{id, std::move(loaded), nullptr, false, {}};
    }
  }
  if (!catalog_.configured()) {
    return core::NotFound(std::string(field) + ": no forecast " + core::QuoteText(id) +
                          " (this server has no forecast directory; ListForecasts lists the "
                          "built-in ones)");
  }
  core::Result<CatalogEntry> found = catalog_.Resolve(id, field);
  if (!found.ok()) return found.status();
  entry = std::move(found).value();
  return std::nullopt;
}

core::Result<std::shared_ptr<const core::Bathymetry>> PlannerService::LoadBathymetry(
    const std::string& id) const {
  if (core::Status s = CheckForecastId(id, "bathymetry"); !s.ok()) return s;
  if (!catalog_.configured()) {
    return core::NotFound("bathymetry: no file " + core::QuoteText(id) +
                          " (this server has no forecast directory)");
  }
  core::Result<CatalogEntry> entry = catalog_.Resolve(id, "bathymetry");
  if (!entry.ok()) return entry.status();
  core::Result<core::Bathymetry> read =
      core::LoadBathymetry(entry->path.string(), entry->file_name, config_.cache_bytes);
  if (!read.ok()) {
    return core::Status(read.status().code(), "bathymetry: " + read.status().message());
  }
  return std::make_shared<const core::Bathymetry>(std::move(read).value());
}

namespace {

PlannerService::Resolved FromCache(const std::string& id, core::Result<CacheGetResult> got) {
  if (!got.ok()) return got.status();
  return ResolvedForecast{id, std::move(got->forecast), nullptr, got->loaded_now,
                          std::move(got->evicted)};
}

}  // namespace

core::Result<ResolvedForecast> PlannerService::Resolve(const std::string& id,
                                                       std::string_view field) {
  CatalogEntry entry;
  if (std::optional<Resolved> known = ResolveWithoutLoading(id, field, false, entry)) {
    return std::move(*known);
  }
  core::Result<CacheGetResult> got = cache_->Get(entry);
  metrics_->CacheLookup(got.ok() && !got->loaded_now);
  return FromCache(entry.id, std::move(got));
}

void PlannerService::ResolveAsync(const std::string& id, std::string_view field, bool reload,
                                  ResolvedCallback ready) {
  CatalogEntry entry;
  if (std::optional<Resolved> known = ResolveWithoutLoading(id, field, reload, entry)) {
    ready(std::move(*known));
    return;
  }
  cache_->GetAsync(
      entry, reload,
      [this, id = entry.id, ready = std::move(ready)](core::Result<CacheGetResult> got) {
        metrics_->CacheLookup(got.ok() && !got->loaded_now);
        ready(FromCache(id, std::move(got)));
      });
}

// Built-ins first, then what is loaded, then the directory's files: the first description of an
// id wins (a loaded file is described as loaded, unless its file changed since: then it is the
// directory's file, not loaded, until its next use reads it).
std::map<std::string, v1::Forecast> PlannerService::AllForecasts() {
  std::map<std::string, v1::Forecast> all;
  for (const BuiltinField& builtin : builtins_) DescribeBuiltin(builtin, &all[builtin.id]);
  for (const auto& forecast : cache_->Loaded()) {
    if (!all.contains(forecast->id) && cache_->FindCurrent(forecast->id, false) != nullptr) {
      DescribeLoaded(*forecast, &all[forecast->id]);
    }
  }
  if (catalog_.configured()) {
    for (const CatalogEntry& entry : catalog_.List()) {
      if (!all.contains(entry.id)) DescribeLoadable(entry, &all[entry.id]);
    }
  }
  return all;
}

grpc::ServerUnaryReactor* PlannerService::ListForecasts(grpc::CallbackServerContext* context,
                                                        const v1::ListForecastsRequest* request,
                                                        v1::ListForecastsResponse* response) {
  const CallInfo call = StartCall(context, "ListForecasts", request);
  UnaryReactor* reactor = NewUnaryReactor(context, call);
  const core::Status page =
      FillForecastPage(AllForecasts(), request->page_size(), request->page_token(), response);
  if (!page.ok()) {
    response->Clear();
    reactor->Complete(ToGrpcStatus(page));
    return reactor;
  }
  response->set_cache_bytes_used(cache_->bytes_used());
  response->set_cache_bytes_limit(cache_->byte_limit());
  reactor->Complete(grpc::Status::OK);
  return reactor;
}

grpc::ServerUnaryReactor* PlannerService::GetForecast(grpc::CallbackServerContext* context,
                                                      const v1::GetForecastRequest* request,
                                                      v1::Forecast* response) {
  const CallInfo call = StartCall(context, "GetForecast", request);
  UnaryReactor* reactor = NewUnaryReactor(context, call);
  reactor->Complete(ToGrpcStatus([&]() -> core::Status {
    const std::string& id = request->id();
    if (id.empty()) return core::InvalidArgument("id: missing (ListForecasts lists the forecasts)");
    RETURN_IF_ERROR(CheckForecastId(id, "id"));
    for (const BuiltinField& builtin : builtins_) {
      if (builtin.id == id) {
        DescribeBuiltin(builtin, response);
        return core::OkStatus();
      }
    }
    if (const std::shared_ptr<const CachedForecast> loaded = cache_->FindCurrent(id)) {
      DescribeLoaded(*loaded, response);
      return core::OkStatus();
    }
    if (!catalog_.configured()) {
      return core::NotFound("id: no forecast " + core::QuoteText(id) +
                            " (this server has no forecast directory; ListForecasts lists the "
                            "built-in ones)");
    }
    ASSIGN_OR_RETURN(const CatalogEntry entry, catalog_.Resolve(id, "id"));
    if (const std::shared_ptr<const CachedForecast> loaded = cache_->FindCurrent(entry.id)) {
      DescribeLoaded(*loaded, response);  // named by its file name
    } else {
      DescribeLoadable(entry, response);
    }
    return core::OkStatus();
  }()));
  return reactor;
}

grpc::ServerUnaryReactor* PlannerService::LoadForecast(grpc::CallbackServerContext* context,
                                                       const v1::LoadForecastRequest* request,
                                                       v1::LoadForecastResponse* response) {
  return SubmitUnary(
      context, "LoadForecast", request, ToGrpcStatus(CheckForecastId(request->id(), "id")),
      {request->id(), "id", request->reload()}, [response](const Resolved& forecast) {
        if (!forecast.ok()) return ToGrpcStatus(forecast.status());
        if (forecast->analytic()) {
          DescribeBuiltin(*forecast->builtin, response->mutable_forecast());
          return grpc::Status::OK;
        }
        DescribeLoaded(*forecast->gridded, response->mutable_forecast());
        if (forecast->loaded_now) {
          *response->mutable_load_time() = ToDuration(forecast->gridded->load_s);
        }
        for (const std::string& id : forecast->evicted) response->add_evicted(id);
        return grpc::Status::OK;
      });
}

grpc::ServerUnaryReactor* PlannerService::SampleCurrents(grpc::CallbackServerContext* context,
                                                         const v1::SampleCurrentsRequest* request,
                                                         v1::SampleCurrentsResponse* response) {
  grpc::Status refusal = grpc::Status::OK;
  if (request->points_size() > config_.max_sample_points) {
    refusal = {grpc::StatusCode::INVALID_ARGUMENT,
               "points: at most " + std::to_string(config_.max_sample_points) +
                   " per call on this server (got " + std::to_string(request->points_size()) + ")"};
  }
  return SubmitUnary(
      context, "SampleCurrents", request, refusal, {request->forecast_id(), "forecast_id"},
      [request, response](const Resolved& forecast) {
        if (!forecast.ok()) return ToGrpcStatus(forecast.status());
        const bool analytic = forecast->analytic();
        std::vector<core::Vec2> points;
        points.reserve(static_cast<std::size_t>(request->points_size()));
        for (int k = 0; k < request->points_size(); ++k) {
          core::Result<core::Vec2> p =
              ToCorePoint(request->points(k), analytic, "points[" + std::to_string(k) + "]");
          if (!p.ok()) return ToGrpcStatus(p.status());
          points.push_back(*p);
        }
        core::Result<core::InterpolationOptions> interpolation =
            ToCoreInterpolation(request->interpolation(), "interpolation");
        if (!interpolation.ok()) return ToGrpcStatus(interpolation.status());
        double time = FirstTime(*forecast);
        if (request->has_time()) {
          core::Result<double> t = ToCoreTime(request->time(), analytic, "time");
          if (!t.ok()) return ToGrpcStatus(t.status());
          time = *t;
        }
        core::Result<std::vector<core::CurrentAtPoint>> samples = core::SampleCurrents(
            SourceOf(*forecast, *interpolation), points, time, request->depth_m());
        if (!samples.ok()) return ToGrpcStatus(samples.status());
        for (std::size_t k = 0; k < samples->size(); ++k) {
          v1::CurrentSample* out = response->add_samples();
          *out->mutable_point() = request->points(static_cast<int>(k));
          out->set_valid((*samples)[k].valid);
          out->set_east_mps((*samples)[k].east);
          out->set_north_mps((*samples)[k].north);
        }
        return grpc::Status::OK;
      });
}

namespace {

// The shared body of PlanMission and OptimizeDeparture: resolve, convert, plan, convert back.
// `window` is set for OptimizeDeparture. Events go to `reactor`; the final one is built by
// `finish` from the mission result.
using BathymetryLoader =
    std::function<core::Result<std::shared_ptr<const core::Bathymetry>>(const std::string&)>;

template <typename Event>
grpc::Status RunMission(const core::Result<ResolvedForecast>& forecast, const ServerConfig& config,
                        const BathymetryLoader& load_bathymetry, WorkQueue& queue, Metrics& metrics,
                        const v1::MissionRequest& request, const v1::DepartureWindow* window,
                        Clock::time_point started, Clock::time_point deadline,
                        StreamReactor<Event>* reactor,
                        const std::function<grpc::Status(const core::MissionResult&, bool,
                                                         const core::StopCondition&)>& finish) {
  const core::StopCondition stop(reactor->stop_token(), deadline);
  if (stop.ShouldStop()) return StopStatus(stop, deadline);
  if (!forecast.ok()) return FromCore(forecast.status(), stop, deadline);
  api::MissionForecast view = ToMissionForecast(*forecast);
  if (!request.bathymetry().empty() && !forecast->analytic()) {
    core::Result<std::shared_ptr<const core::Bathymetry>> bathymetry =
        load_bathymetry(request.bathymetry());
    if (!bathymetry.ok()) return FromCore(bathymetry.status(), stop, deadline);
    view.bathymetry = *bathymetry;
  }
  core::Result<core::MissionRequest> mission =
      api::ToCoreMission(request, view, ToMissionLimits(config));
  if (!mission.ok()) return FromCore(mission.status(), stop, deadline);
  const bool analytic = forecast->analytic();
  if (window != nullptr) {
    core::Result<core::DepartureWindow> w = ToCoreWindow(*window, *forecast, config);
    if (!w.ok()) return FromCore(w.status(), stop, deadline);
    mission->departure_window = *w;
    mission->depart_time.reset();
  }
  const core::MissionProgressCallback progress = [&](const core::MissionProgress& p) {
    if constexpr (std::is_same_v<Event, v1::OptimizeDepartureEvent>) {
      if (p.departure) {
        Event sample;
        ToProtoSample(p.departure->sample, analytic,
                      p.departure->stage == core::DepartureStage::kRefining,
                      sample.mutable_sample());
        reactor->Post(std::move(sample), false);
      }
    }
    Event event;
    ToProtoProgress(p, event.mutable_progress());
    SetElapsed(started, event.mutable_progress());
    reactor->Post(std::move(event), true);
  };
  core::Result<core::MissionResult> result =
      core::PlanMission(*mission, queue.pool(), progress, stop);
  if (!result.ok()) return FromCore(result.status(), stop, deadline);
  // The ETA spread re-flies the plan's route on the same pool; a stop cuts it short, saying so.
  if (core::Status s = core::AddEtaSpread(*mission, *result, queue.pool(), stop); !s.ok()) {
    return FromCore(s, stop, deadline);
  }
  metrics.PlanDone(*result);
  {
    const core::PlanStats& stats = result->plan.stats;
    const ScopedLogFields fields(
        {LogField::Text("outcome", std::string(core::MissionOutcomeName(result->outcome))),
         LogField::Text("termination", std::string(core::TerminationName(stats.termination))),
         LogField::Text("stage", std::string(core::MissionStageName(stats.termination_stage)))});
    spdlog::info("plan");
  }
  PostStage(reactor, v1::STAGE_EXPORTING, started, "", 1.0);
  return finish(*result, analytic, stop);
}

}  // namespace

grpc::ServerWriteReactor<v1::PlanMissionEvent>* PlannerService::PlanMission(
    grpc::CallbackServerContext* context, const v1::PlanMissionRequest* request) {
  return SubmitStream<v1::PlanMissionEvent>(
      context, "PlanMission", request, grpc::Status::OK,
      {request->mission().forecast_id(), "forecast_id"},
      [this, request](StreamReactor<v1::PlanMissionEvent>* reactor, const CallInfo& call,
                      const Resolved& forecast) {
        return RunMission<v1::PlanMissionEvent>(
            forecast, config_, [this](const std::string& id) { return LoadBathymetry(id); },
            *queue_, *metrics_, request->mission(), nullptr, call.started, call.deadline, reactor,
            [&](const core::MissionResult& result, bool analytic,
                const core::StopCondition& stop) -> grpc::Status {
              v1::PlanMissionEvent event;
              const core::Status s = ToProtoResult(request->mission(), result, analytic, stop,
                                                   kResultBytes, event.mutable_result());
              if (!s.ok()) return FromCore(s, stop, call.deadline);
              reactor->Post(std::move(event), false);
              return grpc::Status::OK;
            });
      });
}

grpc::ServerWriteReactor<v1::OptimizeDepartureEvent>* PlannerService::OptimizeDeparture(
    grpc::CallbackServerContext* context, const v1::OptimizeDepartureRequest* request) {
  const grpc::Status refusal =
      request->has_window() ? grpc::Status::OK
                            : grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "window: missing");
  return SubmitStream<v1::OptimizeDepartureEvent>(
      context, "OptimizeDeparture", request, refusal,
      {request->mission().forecast_id(), "forecast_id"},
      [this, request](StreamReactor<v1::OptimizeDepartureEvent>* reactor, const CallInfo& call,
                      const Resolved& forecast) {
        return RunMission<v1::OptimizeDepartureEvent>(
            forecast, config_, [this](const std::string& id) { return LoadBathymetry(id); },
            *queue_, *metrics_, request->mission(), &request->window(), call.started, call.deadline,
            reactor,
            [&](const core::MissionResult& result, bool analytic,
                const core::StopCondition& stop) -> grpc::Status {
              v1::OptimizeDepartureEvent event;
              v1::DepartureResult* departure = event.mutable_result();
              if (result.departure) ToProtoDeparture(*result.departure, analytic, departure);
              const std::size_t samples_bytes = departure->ByteSizeLong();
              const std::size_t budget =
                  kResultBytes > samples_bytes ? kResultBytes - samples_bytes : 0;
              const core::Status s = ToProtoResult(request->mission(), result, analytic, stop,
                                                   budget, departure->mutable_plan());
              if (!s.ok()) return FromCore(s, stop, call.deadline);
              reactor->Post(std::move(event), false);
              return grpc::Status::OK;
            });
      });
}

grpc::ServerWriteReactor<v1::CompareForecastsEvent>* PlannerService::CompareForecasts(
    grpc::CallbackServerContext* context, const v1::CompareForecastsRequest* request) {
  const grpc::Status refusal = ToGrpcStatus(CheckCompareRequest(*request));
  std::vector<std::string> ids;
  if (refusal.ok()) ids = ForecastsToResolve(*request, AllForecasts());
  return SubmitStreamOverMany<v1::CompareForecastsEvent>(
      context, "CompareForecasts", request, refusal, ids, "forecast_ids",
      [this, request, ids](StreamReactor<v1::CompareForecastsEvent>* reactor, const CallInfo& call,
                           const ResolvedList& forecasts) {
        const ComparisonCall work{&config_,
                                  queue_,
                                  metrics_,
                                  call.started,
                                  call.deadline,
                                  [this](const grpc::Status& status) {
                                    return WithoutServerPaths(status, server_dirs_);
                                  }};
        return RunComparison(*request, ids, forecasts, work, reactor);
      });
}

}  // namespace zermelo::server
