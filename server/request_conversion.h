// The server's side of api/request_conversion.h: a resolved forecast and the server's limits
// (ServerConfig) as the shared conversion takes them. The other conversions are api's own,
// named here too so the service and its tests speak of one set of names.
#pragma once

#include "api/request_conversion.h"
#include "core/common/status.h"
#include "core/departure/departure_search.h"
#include "core/mission/mission.h"
#include "server/resolved_forecast.h"
#include "server/server_config.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::server {

using api::CheckForecastId;
using api::kMaxFileNameBytes;
using api::kMaxSectors;
using api::kMaxTitleBytes;
using api::kMaxTolerance;
using api::ToCoreInterpolation;
using api::ToCorePoint;
using api::ToCoreSpan;
using api::ToCoreTime;
using api::ToGotoOptions;

// What api's conversion needs of a resolved forecast, and of the server's configuration.
api::MissionForecast ToMissionForecast(const ResolvedForecast& forecast);
api::MissionLimits ToMissionLimits(const ServerConfig& config);

// api::ToCoreMission / ToCoreWindow over `forecast` within `config`'s limits.
core::Result<core::MissionRequest> ToCoreMission(const v1::MissionRequest& request,
                                                 const ResolvedForecast& forecast,
                                                 const ServerConfig& config);
core::Result<core::DepartureWindow> ToCoreWindow(const v1::DepartureWindow& window,
                                                 const ResolvedForecast& forecast,
                                                 const ServerConfig& config);

}  // namespace zermelo::server
