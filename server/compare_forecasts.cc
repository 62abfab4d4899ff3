#include "server/compare_forecasts.h"

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include <google/protobuf/util/time_util.h>

#include "core/common/format.h"
#include "core/common/safe_text.h"
#include "core/common/stop_condition.h"
#include "core/common/utc_time.h"
#include "core/compare/model_comparison.h"
#include "core/mission/mission_map.h"
#include "server/forecast_description.h"
#include "server/message_limits.h"
#include "server/request_conversion.h"
#include "server/result_conversion.h"
#include "server/status_mapping.h"

namespace zermelo::server {
namespace {

using Clock = std::chrono::steady_clock;

// What a final event may hold: the send bound less room for the event's own framing.
constexpr std::size_t kResultBytes = kMaxSendMessageBytes - 1024;

std::string IdsField(int k) {
  return "forecast_ids[" + std::to_string(k) + "]";
}

// A model's failure as the client sees it: a stop that core reports is the call's stop.
grpc::Status ModelStatus(const core::Status& status, const core::StopCondition& stop,
                         Clock::time_point deadline) {
  if ((status.code() == core::StatusCode::kCancelled ||
       status.code() == core::StatusCode::kDeadlineExceeded) &&
      stop.ShouldStop()) {
    return stop.Cancelled() && Clock::now() < deadline
               ? grpc::Status(grpc::StatusCode::CANCELLED, "the call was cancelled")
               : grpc::Status(grpc::StatusCode::DEADLINE_EXCEEDED,
                              "the deadline passed before this model's route was found");
  }
  return ToGrpcStatus(status);
}

// (lon, lat) or (x, y) of a position; nullopt for an unset one.
std::optional<std::pair<double, double>> PointOf(const v1::Position& p) {
  if (p.has_geo()) return std::pair{p.geo().lon_deg(), p.geo().lat_deg()};
  if (p.has_frame()) return std::pair{p.frame().x(), p.frame().y()};
  return std::nullopt;
}

std::string PointText(const std::pair<double, double>& p) {
  return "(" + core::FormatNumber(p.first) + ", " + core::FormatNumber(p.second) + ")";
}

bool InsideArea(const std::pair<double, double>& p, const v1::Area& area, bool geographic) {
  double x = p.first;
  if (geographic) {
    // Longitudes compared on the circle, from the area's west edge.
    x = area.west_deg() + std::fmod(std::fmod(x - area.west_deg(), 360.0) + 360.0, 360.0);
  }
  return x >= area.west_deg() && x <= area.east_deg() && p.second >= area.south_deg() &&
         p.second <= area.north_deg();
}

// Seconds (or field time) of a Time; nullopt when unset.
std::optional<double> Seconds(const v1::Time& t) {
  if (t.has_utc()) {
    return static_cast<double>(google::protobuf::util::TimeUtil::TimestampToNanoseconds(t.utc())) *
           1e-9;
  }
  if (t.kind_case() == v1::Time::kFieldTime) return t.field_time();
  return std::nullopt;
}

void Describe(const ResolvedForecast& forecast, v1::Forecast* out) {
  if (forecast.analytic()) {
    DescribeBuiltin(*forecast.builtin, out);
  } else {
    DescribeLoaded(*forecast.gridded, out);
  }
}

std::string Joined(const std::vector<std::string>& lines, const char* separator) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : separator) + line;
  return out;
}

}  // namespace

core::Status CheckCompareRequest(const v1::CompareForecastsRequest& request) {
  if (!request.has_mission()) return core::InvalidArgument("mission: missing");
  const v1::MissionRequest& mission = request.mission();
  if (!mission.forecast_id().empty()) {
    return core::InvalidArgument(
        "mission.forecast_id: must be empty: a comparison names its forecasts in forecast_ids");
  }
  if (!mission.has_depart()) {
    return core::InvalidArgument(
        "mission.depart: missing: the models are compared from one "
        "departure");
  }
  std::set<int> formats;
  for (int k = 0; k < mission.exports_size(); ++k) {
    const std::string field = "mission.exports[" + std::to_string(k) + "]";
    if (mission.exports(k) != v1::EXPORT_FORMAT_SVG) {
      return core::InvalidArgument(field +
                                   ": a comparison returns only EXPORT_FORMAT_SVG (the routes "
                                   "overlaid on one map)");
    }
    if (!formats.insert(mission.exports(k)).second) {
      return core::InvalidArgument(field + ": EXPORT_FORMAT_SVG is asked for twice");
    }
  }
  if (static_cast<std::size_t>(request.forecast_ids_size()) > kMaxComparedForecasts) {
    return core::InvalidArgument("forecast_ids: at most " + std::to_string(kMaxComparedForecasts) +
                                 " forecasts per comparison (got " +
                                 std::to_string(request.forecast_ids_size()) + ")");
  }
  std::map<std::string, int> seen;
  for (int k = 0; k < request.forecast_ids_size(); ++k) {
    const std::string& id = request.forecast_ids(k);
    if (id.empty()) return core::InvalidArgument(IdsField(k) + ": empty");
    if (core::Status s = CheckForecastId(id, IdsField(k)); !s.ok()) return s;
    const auto [at, inserted] = seen.emplace(id, k);
    if (!inserted) {
      return core::InvalidArgument(IdsField(k) + ": " + core::QuoteText(id) + " repeats " +
                                   IdsField(at->second));
    }
  }
  return core::OkStatus();
}

std::vector<std::string> ForecastsToResolve(const v1::CompareForecastsRequest& request,
                                            const std::map<std::string, v1::Forecast>& all) {
  if (request.forecast_ids_size() > 0) {
    return {request.forecast_ids().begin(), request.forecast_ids().end()};
  }
  const bool geographic = !request.mission().start().has_frame();
  std::vector<std::string> ids;
  for (const auto& [id, forecast] : all) {
    if ((forecast.kind() == v1::FORECAST_KIND_ANALYTIC) != geographic) ids.push_back(id);
  }
  return ids;
}

std::optional<std::string> NotCovering(const v1::MissionRequest& mission,
                                       const v1::Forecast& forecast) {
  const bool geographic = forecast.kind() != v1::FORECAST_KIND_ANALYTIC;
  const v1::Area& area = forecast.area();
  const std::string area_text = geographic ? core::FormatFixed(area.west_deg(), 2) + " to " +
                                                 core::FormatFixed(area.east_deg(), 2) + " E, " +
                                                 core::FormatFixed(area.south_deg(), 2) + " to " +
                                                 core::FormatFixed(area.north_deg(), 2) + " N"
                                           : "x " + core::FormatFixed(area.west_deg(), 2) + " to " +
                                                 core::FormatFixed(area.east_deg(), 2) + ", y " +
                                                 core::FormatFixed(area.south_deg(), 2) + " to " +
                                                 core::FormatFixed(area.north_deg(), 2);
  for (int k = -1; k < mission.goals_size(); ++k) {
    const v1::Position& position = k < 0 ? mission.start() : mission.goals(k);
    const std::string name = k < 0 ? "start" : "goals[" + std::to_string(k) + "]";
    const std::optional<std::pair<double, double>> p = PointOf(position);
    if (!p) return name + " is not set";
    if (position.has_geo() != geographic) {
      return name + " is " + (geographic ? "in a field's frame" : "a lon/lat position") +
             ", and the forecast is " + (geographic ? "geographic" : "analytic");
    }
    if (!InsideArea(*p, area, geographic)) {
      std::string why = name + " " + PointText(*p);
      why += " is outside its area (";
      why += area_text;
      why += ")";
      return why;
    }
  }
  const std::optional<double> depart = Seconds(mission.depart());
  const std::optional<double> first = Seconds(forecast.first_time());
  const std::optional<double> last = Seconds(forecast.last_time());
  const auto text = [&](double t) {
    return geographic ? core::FormatRfc3339(t) : core::FormatNumber(t);
  };
  if (depart && ((first && *depart < *first) || (last && *depart > *last))) {
    return "the departure " + text(*depart) + " is outside its time span (" +
           (first ? text(*first) : std::string("unbounded")) + " to " +
           (last ? text(*last) : std::string("unbounded")) + ")";
  }
  return std::nullopt;
}

grpc::Status RunComparison(const v1::CompareForecastsRequest& request,
                           const std::vector<std::string>& ids,
                           const std::vector<PlannerService::Resolved>& forecasts,
                           const ComparisonCall& call,
                           StreamReactor<v1::CompareForecastsEvent>* reactor) {
  const core::StopCondition stop(reactor->stop_token(), call.deadline);
  if (stop.ShouldStop()) {
    return ModelStatus(core::Status(core::StatusCode::kDeadlineExceeded, "stopped"), stop,
                       call.deadline);
  }
  const v1::MissionRequest& mission = request.mission();
  const bool named = request.forecast_ids_size() > 0;

  // The models: the named ones, or those whose description covers the mission.
  std::vector<std::size_t> chosen;
  v1::CompareForecastsEvent last;
  v1::CompareResult* result = last.mutable_result();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (named) {
      chosen.push_back(k);
      continue;
    }
    if (!forecasts[k].ok()) {
      result->add_not_covering(ids[k] + ": " +
                               call.scrub(ToGrpcStatus(forecasts[k].status())).error_message());
      continue;
    }
    v1::Forecast description;
    Describe(*forecasts[k], &description);
    if (const std::optional<std::string> why = NotCovering(mission, description)) {
      result->add_not_covering(ids[k] + ": " + *why);
    } else {
      chosen.push_back(k);
    }
  }
  if (chosen.empty()) {
    const std::vector<std::string> why(result->not_covering().begin(),
                                       result->not_covering().end());
    return {grpc::StatusCode::NOT_FOUND,
            "forecast_ids: empty, and no forecast covers the mission (start, goals and "
            "departure)" +
                (why.empty() ? std::string() : ": " + Joined(why, "; "))};
  }
  if (chosen.size() > kMaxComparedForecasts) {
    return {grpc::StatusCode::INVALID_ARGUMENT,
            "forecast_ids: empty, and " + std::to_string(chosen.size()) +
                " forecasts cover the mission, above the limit of " +
                std::to_string(kMaxComparedForecasts) + ": name the ones to compare"};
  }

  // Each model's request: the mission over its forecast, without the comparison's map.
  std::vector<v1::MissionRequest> protos;
  std::vector<core::Result<core::MissionRequest>> requests;
  std::vector<bool> analytic;
  for (const std::size_t k : chosen) {
    v1::MissionRequest proto = mission;
    proto.clear_exports();
    proto.set_forecast_id(ids[k]);
    result->add_forecast_ids(ids[k]);
    analytic.push_back(forecasts[k].ok() && forecasts[k]->analytic());
    requests.push_back(forecasts[k].ok()
                           ? ToCoreMission(proto, *forecasts[k], *call.config)
                           : core::Result<core::MissionRequest>(forecasts[k].status()));
    protos.push_back(std::move(proto));
  }

  const std::size_t n = chosen.size();
  std::size_t finished = 0;
  const auto progress = [&](const std::string& detail, double fraction) {
    v1::CompareForecastsEvent event;
    event.mutable_progress()->set_stage(v1::STAGE_SEARCHING);
    event.mutable_progress()->set_fraction(fraction);
    event.mutable_progress()->set_detail(detail);
    *event.mutable_progress()->mutable_elapsed() =
        ToDuration(std::chrono::duration<double>(Clock::now() - call.started).count());
    reactor->Post(std::move(event), true);
  };
  progress("planning " + std::to_string(n) + " models", 0.0);
  const core::ModelDoneCallback done = [&](std::size_t m,
                                           const core::Result<core::MissionResult>& planned) {
    v1::CompareForecastsEvent event;
    v1::ModelResult* out = event.mutable_model();
    out->set_index(static_cast<int>(m));
    out->set_forecast_id(protos[m].forecast_id());
    grpc::Status status = grpc::Status::OK;
    if (planned.ok()) {
      call.metrics->PlanDone(*planned);
      const core::Status s = ToProtoResult(protos[m], *planned, analytic[m], stop, kResultBytes,
                                           out->mutable_result());
      if (!s.ok()) status = ModelStatus(s, stop, call.deadline);
    } else {
      status = ModelStatus(planned.status(), stop, call.deadline);
    }
    if (!status.ok()) {
      status = call.scrub(status);
      out->clear_result();
      out->set_code(static_cast<int>(status.error_code()));
      out->set_error(status.error_message());
    }
    reactor->Post(std::move(event), false);
    ++finished;
    progress(std::to_string(finished) + " of " + std::to_string(n) + " models planned",
             0.9 * static_cast<double>(finished) / static_cast<double>(n));
  };
  const core::ModelComparison comparison =
      core::CompareModels(requests, call.queue->pool(), done, stop);

  // The matrix, row by row.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const core::RouteFlight& flight = comparison.matrix[i][j];
      v1::ReFlight* cell = result->add_matrix();
      cell->set_route(static_cast<int>(i));
      cell->set_field(static_cast<int>(j));
      if (flight.arrival) {
        const double depart = comparison.models[i]->plan.depart_time;
        SetTime(*flight.arrival, analytic[i], cell->mutable_arrival());
        SetSpan(*flight.arrival - depart, analytic[i], cell->mutable_travel_time());
      } else {
        cell->set_cannot_fly(
            call.scrub({grpc::StatusCode::UNKNOWN, flight.cannot_fly}).error_message());
      }
    }
  }

  if (mission.exports_size() > 0) {
    std::vector<const core::MissionResult*> routes;
    std::vector<std::string> labels;
    for (std::size_t m = 0; m < n; ++m) {
      const core::Result<core::MissionResult>& planned = comparison.models[m];
      if (planned.ok() && planned->plan.waypoints.size() >= 2) {
        routes.push_back(&*planned);
        labels.push_back(protos[m].forecast_id());
      }
    }
    if (!routes.empty()) {
      core::SvgMapOptions options;
      options.title = mission.title();
      core::Result<std::string> map = core::RenderComparisonMap(routes, labels, options);
      if (!map.ok()) return call.scrub(ToGrpcStatus(map.status()));
      result->mutable_map()->set_format(v1::EXPORT_FORMAT_SVG);
      result->mutable_map()->set_file_name("compare.svg");
      result->mutable_map()->set_content(std::move(map).value());
    }
  }
  if (last.ByteSizeLong() > kResultBytes) {
    return {grpc::StatusCode::INVALID_ARGUMENT,
            "mission.exports: the comparison's result with its map is " +
                std::to_string(last.ByteSizeLong()) + " bytes, above the limit of " +
                std::to_string(kResultBytes)};
  }
  progress("done", 1.0);
  reactor->Post(std::move(last), false);
  return grpc::Status::OK;
}

}  // namespace zermelo::server
