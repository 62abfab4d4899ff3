// Proto requests -> core requests, checked at the edge: every error names the proto field and the
// reason ("goals[1].geo.lat_deg: must be finite (got nan)"), and the caller's limits
// (MissionLimits: the server's configuration, or zermelo-plan's) are enforced here before any work
// starts. gRPC-free: the server and zermelo-plan share it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/departure/departure_search.h"
#include "core/field/current_field.h"
#include "core/forecast/load_forecast.h"
#include "core/formats/slocum_goto.h"
#include "core/mission/mission.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::api {

// Limits of a request that the API documents (mission.proto).
inline constexpr std::size_t kMaxTitleBytes = 200;     // MissionRequest.title
inline constexpr std::size_t kMaxFileNameBytes = 255;  // GotoText.file_name (a file name's limit)
inline constexpr int kMaxSectors = 3;                  // MissionRequest.sectors: 1, 2 or 3
inline constexpr double kMaxTolerance = 0.1;           // MissionRequest.tolerance, below this

// What a request's forecast_id names: a gridded forecast or an analytic field (exactly one set).
struct MissionForecast {
  std::string id;
  const core::ForecastGrid* grid = nullptr;         // gridded; the caller keeps it alive
  std::shared_ptr<const core::CurrentField> field;  // analytic, in its own frame
  // The bathymetry the request's `bathymetry` names, loaded by the caller (the server from its
  // forecast directory, zermelo-plan from a path); null when it names none.
  std::shared_ptr<const core::Bathymetry> bathymetry;

  bool analytic() const { return field != nullptr; }
};

// The limits a planner puts on one request: these defaults are zermelo-server's (ServerConfig
// starts from them; its flags change them) and zermelo-plan's.
struct MissionLimits {
  int max_goals = 100;
  double max_grid_vertices = 4.0e6;  // per leg graph (core MissionRequest::max_vertices)
  int max_departure_samples = 2000;  // (window length / step) + 1
  int max_spread_members = 1000;     // EtaSpreadOptions.members
};

// A forecast id as a request gives it: INVALID_ARGUMENT naming `field` when it is longer than a
// file name (255 bytes), is not UTF-8 or holds control characters (no forecast has such an id,
// and echoing one would forge log lines). An empty id is left to the caller (it means "missing").
core::Status CheckForecastId(std::string_view id, std::string_view field);

// The mission of `request` over `forecast`. Positions must be `geo` for gridded forecasts and
// `frame` for analytic ones; lon/lat exports (goto, GeoJSON, KML, GPX, CSV, targets) need a
// gridded forecast. Defaults for unset fields are those documented in mission.proto.
core::Result<core::MissionRequest> ToCoreMission(const v1::MissionRequest& request,
                                                 const MissionForecast& forecast,
                                                 const MissionLimits& limits);

// The departure window; checks its sample count against limits.max_departure_samples.
core::Result<core::DepartureWindow> ToCoreWindow(const v1::DepartureWindow& window,
                                                 const MissionForecast& forecast,
                                                 const MissionLimits& limits);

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

}  // namespace zermelo::api
