// zermelo-plan's engine: a zermelo.v1 mission planned in-process, on a local forecast file or the
// analytic jet, through the conversions the server uses (api/): the same request gives the same
// plan as the server's PlanMission and OptimizeDeparture, and the answer is the same message.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "api/request_conversion.h"
#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/field/current_field.h"
#include "core/forecast/load_forecast.h"
#include "core/mission/mission.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::plan {

// What a mission's forecast_id names offline: "jet" (the meandering jet of DESIGN.md, as the
// server's built-in of that name) or the path of a forecast file, read whole and named, as the
// server's catalog names it, by its file name without the extension ("wa_RTOFS_global").
struct LocalForecast {
  std::string id;
  std::optional<core::ForecastGrid> grid;
  std::shared_ptr<const core::CurrentField> field;

  // The view api's conversion takes; valid while this object lives.
  api::MissionForecast View() const;
};

// The forecast `id` names: NOT_FOUND or the reader's error, naming `field` and the file.
core::Result<LocalForecast> OpenLocalForecast(const std::string& id, const std::string& field);

// `request` planned over `forecast` as PlanMission plans it (`window` unset), or as
// OptimizeDeparture does (`window` set: the best departure in it, `departure` filled when given).
// Within api::MissionLimits's defaults, the server's. The request's `bathymetry` is a local path,
// read here (errors name `bathymetry`). Errors name the proto field, as the server's
// do; `stop` ends the planning early (an approximate plan, or CANCELLED / DEADLINE_EXCEEDED before
// any route). `progress` may be empty.
core::Result<zermelo::v1::PlanResult> PlanLocally(
    const zermelo::v1::MissionRequest& request, const LocalForecast& forecast,
    const zermelo::v1::DepartureWindow* window, const core::StopCondition& stop,
    const core::MissionProgressCallback& progress = {},
    zermelo::v1::DepartureResult* departure = nullptr);

}  // namespace zermelo::plan
