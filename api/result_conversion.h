// Core results -> proto messages: plans, progress, departure samples and the files a request
// asked for. Times are UTC Timestamps for gridded forecasts and field times for analytic ones.
// gRPC-free: the server and zermelo-plan share it.
#pragma once

#include <cstddef>
#include <optional>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/departure/departure_search.h"
#include "core/mission/mission.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::api {

// The enums, one to one (the proto's names spell core's: OUTCOME_APPROXIMATE is "approximate").
v1::Outcome ToProtoOutcome(core::MissionOutcome outcome);
v1::Termination ToProtoTermination(core::Termination termination);
v1::Stage ToStage(core::MissionStage stage);

void SetTime(double t, bool analytic, v1::Time* out);
// Seconds as a protobuf Duration, to the nanosecond.
google::protobuf::Duration ToDuration(double seconds);
void SetSpan(double dt, bool analytic, v1::TimeSpan* out);

// A forecast's cycle and file version (reference time unset when unknown, file when nullopt).
v1::ReferenceTimeSource ToProtoReferenceSource(core::ReferenceTimeSource source);
void ToProtoCycle(const core::ReferenceTime& reference,
                  const std::optional<core::FileIdentity>& file, v1::ForecastCycle* out);
void ToProtoPlan(const core::Plan& plan, bool analytic, v1::Plan* out);
// The spread's counts, quantiles (absent where the route is not flown that often), mean and
// extremes of the arrival, the plan's own arrival and why it ended.
void ToProtoEtaSpread(const core::EtaSpread& spread, bool analytic, v1::EtaSpread* out);
void ToProtoProgress(const core::MissionProgress& progress, v1::Progress* out);
void ToProtoSample(const core::DepartureSample& sample, bool analytic, bool refinement,
                   v1::DepartureSample* out);

// Outcome, reason and plan, the ETA spread when the result has one, then the exports `request`
// lists (goto files with the request's GotoOptions, GeoJSON, KML, GPX, CSV, Seaglider targets, the
// SVG map), for a reached or an approximate plan. INVALID_ARGUMENT naming the export when a writer
// refuses the plan, and naming the plan or the export that takes the result past `max_bytes`;
// CANCELLED / DEADLINE_EXCEEDED when `stop` fires between the exports of a reached plan (an
// approximate one was stopped already: its exports are written).
core::Status ToProtoResult(const v1::MissionRequest& request, const core::MissionResult& result,
                           bool analytic, const core::StopCondition& stop, std::size_t max_bytes,
                           v1::PlanResult* out);

// The departure search's samples (then Brent's evaluations), curve and best departure; the plan
// is filled by ToProtoResult.
void ToProtoDeparture(const core::DepartureResult& departure, bool analytic,
                      v1::DepartureResult* out);

}  // namespace zermelo::api
