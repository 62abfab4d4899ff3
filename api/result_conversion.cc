#include "api/result_conversion.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <google/protobuf/util/time_util.h>

#include "api/request_conversion.h"
#include "core/formats/csv.h"
#include "core/formats/geojson.h"
#include "core/formats/gpx.h"
#include "core/formats/kml.h"
#include "core/formats/seaglider_targets.h"
#include "core/formats/slocum_goto.h"
#include "core/mission/mission_map.h"

namespace zermelo::api {
namespace {

void SetPosition(const core::PlanWaypoint& w, bool analytic, v1::Position* out) {
  if (analytic) {
    out->mutable_frame()->set_x(w.lon_lat.lon_deg);
    out->mutable_frame()->set_y(w.lon_lat.lat_deg);
  } else {
    out->mutable_geo()->set_lon_deg(w.lon_lat.lon_deg);
    out->mutable_geo()->set_lat_deg(w.lon_lat.lat_deg);
  }
}

core::Status AddFile(v1::ExportFormat format, std::string name, core::Result<std::string> text,
                     int index, v1::PlanResult* out) {
  if (!text.ok()) {
    return core::InvalidArgument("exports[" + std::to_string(index) +
                                 "]: " + text.status().message());
  }
  v1::ExportedFile* file = out->add_exports();
  file->set_format(format);
  file->set_file_name(std::move(name));
  file->set_content(std::move(*text));
  return core::OkStatus();
}

core::Status AddGotoFiles(const v1::MissionRequest& request, const core::Plan& plan, int index,
                          v1::PlanResult* out) {
  core::Result<core::GotoListOptions> options = ToGotoOptions(request.goto_options());
  if (!options.ok()) return options.status();
  core::Result<std::vector<core::GotoFile>> files = core::WriteGotoLists(plan, *options);
  if (!files.ok()) {
    return core::InvalidArgument("exports[" + std::to_string(index) +
                                 "]: " + files.status().message());
  }
  for (core::GotoFile& f : *files) {
    v1::ExportedFile* file = out->add_exports();
    file->set_format(v1::EXPORT_FORMAT_SLOCUM_GOTO);
    file->set_file_name(f.file_name);
    file->set_content(std::move(f.text));
  }
  return core::OkStatus();
}

core::Status AddExport(const v1::MissionRequest& request, const core::MissionResult& result,
                       int index, v1::PlanResult* out) {
  const v1::ExportFormat format = request.exports(index);
  const core::Plan& plan = result.plan;
  switch (format) {
    case v1::EXPORT_FORMAT_SLOCUM_GOTO:
      return AddGotoFiles(request, plan, index, out);
    case v1::EXPORT_FORMAT_GEOJSON:
      return AddFile(format, "plan.geojson", core::WriteGeoJson(plan), index, out);
    case v1::EXPORT_FORMAT_KML:
      return AddFile(format, "plan.kml", core::WriteKml(plan), index, out);
    case v1::EXPORT_FORMAT_GPX:
      return AddFile(format, "plan.gpx", core::WriteGpx(plan), index, out);
    case v1::EXPORT_FORMAT_CSV:
      return AddFile(format, "plan.csv", core::WriteCsv(plan), index, out);
    case v1::EXPORT_FORMAT_SEAGLIDER_TARGETS:
      return AddFile(format, "targets", core::WriteSeagliderTargets(plan, {}), index, out);
    case v1::EXPORT_FORMAT_SVG: {
      core::SvgMapOptions options;
      options.title = request.title();
      return AddFile(format, "plan.svg", core::RenderMissionMap(result, options), index, out);
    }
    default:
      break;
  }
  return core::InvalidArgument("exports[" + std::to_string(index) + "]: unknown format");
}

core::Status TooLarge(const std::string& field, std::size_t bytes, std::size_t max_bytes) {
  return core::InvalidArgument(field + ": the result would be " + std::to_string(bytes) +
                               " bytes or more, above the " + std::to_string(max_bytes) +
                               " bytes this server sends in one message (ask for fewer exports "
                               "or a shorter plan)");
}

}  // namespace

// Exhaustive switches without `default:`: -Wswitch names an enumerator added to core.
v1::Stage ToStage(core::MissionStage stage) {
  switch (stage) {
    case core::MissionStage::kPreparing:
      return v1::STAGE_PREPARING;
    case core::MissionStage::kSearching:
      return v1::STAGE_SEARCHING;
    case core::MissionStage::kSmoothing:
      return v1::STAGE_SMOOTHING;
    case core::MissionStage::kRefining:
      return v1::STAGE_REFINING;
    case core::MissionStage::kDeparture:
      return v1::STAGE_DEPARTURE;
  }
  return v1::STAGE_UNSPECIFIED;
}

v1::Outcome ToProtoOutcome(core::MissionOutcome outcome) {
  switch (outcome) {
    case core::MissionOutcome::kReached:
      return v1::OUTCOME_REACHED;
    case core::MissionOutcome::kApproximate:
      return v1::OUTCOME_APPROXIMATE;
    case core::MissionOutcome::kUnreachable:
      return v1::OUTCOME_UNREACHABLE;
  }
  return v1::OUTCOME_UNSPECIFIED;
}

v1::Termination ToProtoTermination(core::Termination termination) {
  switch (termination) {
    case core::Termination::kCompleted:
      return v1::TERMINATION_COMPLETED;
    case core::Termination::kIterationCap:
      return v1::TERMINATION_ITERATION_CAP;
    case core::Termination::kDeadline:
      return v1::TERMINATION_DEADLINE;
    case core::Termination::kCancelled:
      return v1::TERMINATION_CANCELLED;
  }
  return v1::TERMINATION_UNSPECIFIED;
}

void SetTime(double t, bool analytic, v1::Time* out) {
  if (analytic) {
    out->set_field_time(t);
    return;
  }
  *out->mutable_utc() = google::protobuf::util::TimeUtil::NanosecondsToTimestamp(
      static_cast<std::int64_t>(std::llround(t * 1e9)));
}

google::protobuf::Duration ToDuration(double seconds) {
  return google::protobuf::util::TimeUtil::NanosecondsToDuration(
      static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

void SetSpan(double dt, bool analytic, v1::TimeSpan* out) {
  if (analytic) {
    out->set_field_time(dt);
    return;
  }
  *out->mutable_duration() = ToDuration(dt);
}

v1::ReferenceTimeSource ToProtoReferenceSource(core::ReferenceTimeSource source) {
  switch (source) {
    case core::ReferenceTimeSource::kCfVariable:
      return v1::REFERENCE_TIME_SOURCE_CF_VARIABLE;
    case core::ReferenceTimeSource::kGlobalAttribute:
      return v1::REFERENCE_TIME_SOURCE_GLOBAL_ATTRIBUTE;
    case core::ReferenceTimeSource::kGradsStart:
      return v1::REFERENCE_TIME_SOURCE_GRADS_START;
    case core::ReferenceTimeSource::kTimeUnitsOrigin:
      return v1::REFERENCE_TIME_SOURCE_TIME_UNITS_ORIGIN;
    case core::ReferenceTimeSource::kFileName:
      return v1::REFERENCE_TIME_SOURCE_FILE_NAME;
    case core::ReferenceTimeSource::kUnknown:
      break;
  }
  return v1::REFERENCE_TIME_SOURCE_UNSPECIFIED;
}

void ToProtoCycle(const core::ReferenceTime& reference,
                  const std::optional<core::FileIdentity>& file, v1::ForecastCycle* out) {
  if (reference.unix_s) {
    *out->mutable_reference_time() = google::protobuf::util::TimeUtil::NanosecondsToTimestamp(
        static_cast<std::int64_t>(std::llround(*reference.unix_s * 1e9)));
  }
  out->set_source(ToProtoReferenceSource(reference.source));
  out->set_source_detail(reference.detail);
  if (file) {
    v1::FileVersion* version = out->mutable_file();
    version->set_size_bytes(static_cast<std::uint64_t>(file->size));
    *version->mutable_modified() =
        google::protobuf::util::TimeUtil::NanosecondsToTimestamp(file->modified_ns);
    version->set_inode(file->inode);
    version->set_device(file->device);
  }
}

void ToProtoPlan(const core::Plan& plan, bool analytic, v1::Plan* out) {
  out->set_forecast_id(plan.field);
  for (const core::PlanWaypoint& w : plan.waypoints) {
    v1::Waypoint* waypoint = out->add_waypoints();
    SetPosition(w, analytic, waypoint->mutable_position());
    SetTime(w.time, analytic, waypoint->mutable_arrival());
    waypoint->set_is_goal(w.is_goal);
  }
  for (const core::PlanLeg& l : plan.legs) {
    v1::Leg* leg = out->add_legs();
    SetSpan(l.duration, analytic, leg->mutable_duration());
    leg->set_distance_m(l.distance);
    leg->set_heading_deg(l.heading_deg);
    leg->set_course_deg(l.course_deg);
    leg->set_current_east_mps(l.mean_current.x());
    leg->set_current_north_mps(l.mean_current.y());
  }
  SetTime(plan.depart_time, analytic, out->mutable_depart());
  SetTime(plan.arrival_time(), analytic, out->mutable_arrival());
  SetSpan(plan.travel_time, analytic, out->mutable_travel_time());
  out->set_speed_mps(plan.speed);
  for (const std::string& warning : plan.warnings) out->add_warnings(warning);
  v1::PlanStats* stats = out->mutable_stats();
  stats->set_searches(static_cast<std::int64_t>(plan.stats.searches));
  stats->set_graph_waypoints(static_cast<std::int64_t>(plan.stats.graph_waypoints));
  SetSpan(plan.stats.graph_travel_time, analytic, stats->mutable_graph_travel_time());
  stats->set_cost_function_calls(static_cast<std::int64_t>(plan.stats.cost_function_calls));
  stats->set_current_model_calls(static_cast<std::int64_t>(plan.stats.current_model_calls));
  stats->set_settled_vertices(static_cast<std::int64_t>(plan.stats.settled_vertices));
  *stats->mutable_wall_time() = ToDuration(plan.stats.wall_s);
  stats->set_smoothed_waypoints(static_cast<std::int64_t>(plan.stats.smoothed_waypoints));
  if (plan.stats.smoothed_waypoints > 0) {
    SetSpan(plan.stats.smoothed_travel_time, analytic, stats->mutable_smoothed_travel_time());
  }
  stats->set_refined_waypoints(static_cast<std::int64_t>(plan.stats.refined_waypoints));
  if (plan.stats.refined_waypoints > 0) {
    SetSpan(plan.stats.refined_travel_time, analytic, stats->mutable_refined_travel_time());
  }
  if (plan.stats.optimal_control_travel_time) {
    SetSpan(*plan.stats.optimal_control_travel_time, analytic,
            stats->mutable_optimal_control_travel_time());
  }
  for (const std::string& control : plan.stats.refinement_control) {
    stats->add_refinement_control(control);
  }
  stats->set_termination(ToProtoTermination(plan.stats.termination));
  stats->set_termination_stage(ToStage(plan.stats.termination_stage));
}

void ToProtoProgress(const core::MissionProgress& progress, v1::Progress* out) {
  out->set_stage(ToStage(progress.stage));
  out->set_fraction(progress.fraction);
  out->set_settled_vertices(static_cast<std::int64_t>(progress.settled_vertices));
  out->set_detail(progress.detail);
}

void ToProtoSample(const core::DepartureSample& sample, bool analytic, bool refinement,
                   v1::DepartureSample* out) {
  SetTime(sample.depart_time, analytic, out->mutable_depart());
  if (sample.travel_time) SetSpan(*sample.travel_time, analytic, out->mutable_travel_time());
  out->set_excluded_reason(sample.excluded_reason);
  out->set_refinement(refinement);
}

void ToProtoEtaSpread(const core::EtaSpread& spread, bool analytic, v1::EtaSpread* out) {
  const core::ArrivalSummary& a = spread.arrival;
  out->set_members(spread.members);
  out->set_finished(spread.finished);
  out->set_cannot_fly(a.failed);
  out->set_cannot_fly_fraction(spread.failed_fraction());
  out->set_seed(spread.seed);
  const auto quantile = [&](const std::optional<double>& t, v1::Time* arrival,
                            v1::TimeSpan* travel) {
    if (!t) return;
    SetTime(*t, analytic, arrival);
    SetSpan(*t - spread.depart_time, analytic, travel);
  };
  quantile(a.p10, out->mutable_arrival_p10(), out->mutable_travel_p10());
  quantile(a.p50, out->mutable_arrival_p50(), out->mutable_travel_p50());
  quantile(a.p90, out->mutable_arrival_p90(), out->mutable_travel_p90());
  // Absent quantiles leave their messages unset (mutable_ above is only reached when set).
  if (a.mean) SetTime(*a.mean, analytic, out->mutable_arrival_mean());
  if (a.min) SetTime(*a.min, analytic, out->mutable_arrival_min());
  if (a.max) SetTime(*a.max, analytic, out->mutable_arrival_max());
  SetTime(spread.plan_arrival, analytic, out->mutable_plan_arrival());
  out->set_termination(ToProtoTermination(spread.termination));
}

core::Status ToProtoResult(const v1::MissionRequest& request, const core::MissionResult& result,
                           bool analytic, const core::StopCondition& stop, std::size_t max_bytes,
                           v1::PlanResult* out) {
  out->set_outcome(ToProtoOutcome(result.outcome));
  out->set_reason(result.reason);
  ToProtoPlan(result.plan, analytic, out->mutable_plan());
  // The cycle and file version the mission's world was built from (the copy it started with).
  if (!analytic && result.world != nullptr) {
    ToProtoCycle(result.world->reference, result.world->file,
                 out->mutable_plan()->mutable_forecast_cycle());
  }
  if (out->ByteSizeLong() > max_bytes) return TooLarge("plan", out->ByteSizeLong(), max_bytes);
  if (result.outcome == core::MissionOutcome::kUnreachable) return core::OkStatus();
  if (result.eta_spread) ToProtoEtaSpread(*result.eta_spread, analytic, out->mutable_eta_spread());
  // An approximate plan, or one whose ETA spread was cut short, was stopped already: its exports
  // are what makes it usable, so they are written although `stop` has fired.
  const bool stopped_already = result.outcome == core::MissionOutcome::kApproximate ||
                               (result.eta_spread && core::IsStop(result.eta_spread->termination));
  for (int k = 0; k < request.exports_size(); ++k) {
    if (!stopped_already && stop.ShouldStop()) {
      return {stop.Cancelled() ? core::StatusCode::kCancelled : core::StatusCode::kDeadlineExceeded,
              "stopped while writing the exports"};
    }
    if (core::Status s = AddExport(request, result, k, out); !s.ok()) return s;
    if (out->ByteSizeLong() > max_bytes) {
      return TooLarge("exports[" + std::to_string(k) + "]", out->ByteSizeLong(), max_bytes);
    }
  }
  return core::OkStatus();
}

void ToProtoDeparture(const core::DepartureResult& departure, bool analytic,
                      v1::DepartureResult* out) {
  SetTime(departure.best_depart_time, analytic, out->mutable_best_depart());
  SetSpan(departure.best_travel_time, analytic, out->mutable_best_travel_time());
  for (const core::DepartureSample& s : departure.samples) {
    ToProtoSample(s, analytic, false, out->add_samples());
  }
  for (const core::DepartureSample& s : departure.refinements) {
    ToProtoSample(s, analytic, true, out->add_samples());
  }
  for (const auto& [depart, travel] : departure.interpolant) {
    v1::CurvePoint* point = out->add_curve();
    SetTime(depart, analytic, point->mutable_depart());
    SetSpan(travel, analytic, point->mutable_travel_time());
  }
  out->set_searches(departure.searches);
  out->set_samples_planned(departure.samples_planned);
}

}  // namespace zermelo::api
