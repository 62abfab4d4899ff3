// zermelo-plan's mission flags: smoothing, refinement, the corridor, a departure window, goals
// from a goto file, what to do past the forecast's end, and the files to write.
//
// BuildMissionRequest() turns a validated single-leg setup (plan_options.h, forecast_options.h)
// plus these flags into core's MissionRequest, which core::PlanMission() plans. Errors are
// INVALID_ARGUMENT whose message starts with the flag.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/mission/mission.h"
#include "plan/forecast_options.h"
#include "plan/plan_options.h"

namespace zermelo::plan {

// The flags as typed; empty optionals were not given.
struct MissionFlags {
  std::vector<std::string> extra_goals;  // --goal given more than once: the goals after the first
  bool smooth = false;
  bool refine = false;                          // implies smoothing first
  std::optional<std::string> refine_waypoints;  // the refinement's cap per leg, >= 2
  std::optional<std::string> corridor;       // --corridor W (analytic) or --corridor-m M (forecast)
  std::optional<std::string> depart_window;  // A,B: numbers, or RFC 3339 times for forecasts
  std::optional<std::string> depart_step;    // a number; for forecasts seconds, or 30min, 1h
  std::optional<std::string> goals_file;     // goto_lNN.ma: its waypoints are the goals
  std::optional<std::string> beyond_forecast;  // fail | hold-last
};

// The files to write, each optional.
struct OutputFlags {
  std::optional<std::string> goto_file;  // --write-goto goto_l10.ma (longer plans: l11, l12, ...)
  std::optional<std::string> geojson;
  std::optional<std::string> kml;
  std::optional<std::string> gpx;
  std::optional<std::string> csv;
  std::optional<std::string> targets;
  std::optional<std::string> svg;
};

core::Result<core::MissionRequest> BuildMissionRequest(const PlanSetup& setup,
                                                       const MissionFlags& flags);
core::Result<core::MissionRequest> BuildMissionRequest(const ForecastSetup& setup,
                                                       const MissionFlags& flags);

// A core mission error with its request field turned into the flag that set it:
// "goals[2]: ... is on land" -> "--goals-file: goal 3: ... is on land".
core::Status NameFlag(const core::Status& status, bool forecast_mode, bool goals_from_file);

}  // namespace zermelo::plan
