// Proto requests -> core requests, checked at the edge: every error names the proto field and the
// reason ("goals[1].geo.lat_deg: must be finite (got nan)"), and the server's limits
// (ServerConfig) are enforced here before any work is queued.
#pragma once

#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/departure/departure_search.h"
#include "core/mission/mission.h"
#include "server/resolved_forecast.h"
#include "server/server_config.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::server {

// The mission of `request` over `forecast`. Positions must be `geo` for gridded forecasts and
// `frame` for analytic ones; lon/lat exports (goto, GeoJSON, KML, GPX, CSV, targets) need a
// gridded forecast. Defaults for unset fields are those documented in mission.proto.
core::Result<core::MissionRequest> ToCoreMission(const v1::MissionRequest& request,
                                                 const ResolvedForecast& forecast,
                                                 const ServerConfig& config);

// The departure window; checks its sample count against config.max_departure_samples.
core::Result<core::DepartureWindow> ToCoreWindow(const v1::DepartureWindow& window,
                                                 const ResolvedForecast& forecast,
                                                 const ServerConfig& config);

// A Time or TimeSpan in the forecast's terms: seconds since the Unix epoch (UTC) for gridded
// forecasts, the field's own time for analytic ones. `field` names it in errors.
core::Result<double> ToCoreTime(const v1::Time& time, bool analytic, std::string_view field);
core::Result<double> ToCoreSpan(const v1::TimeSpan& span, bool analytic, std::string_view field);

// (lon_deg, lat_deg) or (x, y).
core::Result<core::Vec2> ToCorePoint(const v1::Position& position, bool analytic,
                                     std::string_view field);

core::InterpolationOptions ToCoreInterpolation(const v1::Interpolation& interpolation);

}  // namespace zermelo::server
