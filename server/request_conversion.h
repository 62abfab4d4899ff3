// Proto requests -> core requests, checked at the edge: every error names the proto field and the
// reason ("goals[1].geo.lat_deg: must be finite (got nan)"), and the server's limits
// (ServerConfig) are enforced here before any work is queued.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/departure/departure_search.h"
#include "core/formats/slocum_goto.h"
#include "core/mission/mission.h"
#include "server/resolved_forecast.h"
#include "server/server_config.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::server {

// Limits of a request that the API documents (mission.proto).
inline constexpr std::size_t kMaxTitleBytes = 200;     // MissionRequest.title
inline constexpr std::size_t kMaxFileNameBytes = 255;  // GotoText.file_name (a file name's limit)
inline constexpr int kMaxSectors = 3;                  // MissionRequest.sectors: 1, 2 or 3
inline constexpr double kMaxTolerance = 0.1;           // MissionRequest.tolerance, below this

// A forecast id as a request gives it: INVALID_ARGUMENT naming `field` when it is longer than a
// file name (255 bytes), is not UTF-8 or holds control characters (no forecast has such an id,
// and echoing one would forge log lines). An empty id is left to the caller (it means "missing").
core::Status CheckForecastId(std::string_view id, std::string_view field);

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

// INVALID_ARGUMENT naming `field`.space/.depth/.time for a value the enum does not define.
core::Result<core::InterpolationOptions> ToCoreInterpolation(const v1::Interpolation& interpolation,
                                                             std::string_view field);

// The Slocum goto settings with the defaults mission.proto documents; INVALID_ARGUMENT naming
// the goto_options field otherwise.
core::Result<core::GotoListOptions> ToGotoOptions(const v1::GotoOptions& requested);

}  // namespace zermelo::server
