#include "plan/mission_flags.h"

#include <array>
#include <filesystem>
#include <string_view>
#include <utility>

#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "plan/flag_parsing.h"

namespace zermelo::plan {
namespace {

using core::Result;
using core::Status;
using core::Vec2;

// "A,B" split at its one comma.
std::optional<std::pair<std::string_view, std::string_view>> SplitPair(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos || text.find(',', comma + 1) != std::string_view::npos) {
    return std::nullopt;
  }
  return std::pair{text.substr(0, comma), text.substr(comma + 1)};
}

// A forecast's step: seconds, or a number with the unit s, min or h.
std::optional<double> ParseDuration(std::string_view text) {
  for (const auto& [unit, seconds] :
       {std::pair{std::string_view("min"), 60.0}, std::pair{std::string_view("h"), 3600.0},
        std::pair{std::string_view("s"), 1.0}}) {
    if (text.size() > unit.size() && text.substr(text.size() - unit.size()) == unit) {
      const std::optional<double> value =
          ParseFiniteNumber(text.substr(0, text.size() - unit.size()));
      if (value) return *value * seconds;
      return std::nullopt;
    }
  }
  return ParseFiniteNumber(text);
}

Result<core::DepartureWindow> ParseWindow(const MissionFlags& flags, bool forecast_mode) {
  if (!flags.depart_step) return FlagError("--depart-window", "needs --depart-step");
  const auto pair = SplitPair(*flags.depart_window);
  const auto parse = [&](std::string_view text) {
    return forecast_mode ? core::ParseRfc3339(text) : ParseFiniteNumber(text);
  };
  const std::optional<double> begin = pair ? parse(pair->first) : std::nullopt;
  const std::optional<double> end = pair ? parse(pair->second) : std::nullopt;
  if (!begin || !end) {
    return FlagError("--depart-window",
                     std::string(forecast_mode ? "expected A,B with two RFC 3339 times"
                                               : "expected A,B with two finite numbers") +
                         " (got " + Quote(*flags.depart_window) + ")");
  }
  if (*end < *begin) return FlagError("--depart-window", "B is before A");
  const std::optional<double> step =
      forecast_mode ? ParseDuration(*flags.depart_step) : ParseFiniteNumber(*flags.depart_step);
  if (!step || !(*step > 0.0)) {
    return FlagError("--depart-step", std::string("must be positive") +
                                          (forecast_mode ? " (seconds, or 30min, 1h)" : "") +
                                          " (got " + Quote(*flags.depart_step) + ")");
  }
  core::DepartureWindow window;
  window.begin = *begin;
  window.end = *end;
  window.step = *step;
  return window;
}

// What both modes share: smoothing, refinement, corridor, window and past-the-end.
Status ApplyMissionFlags(const MissionFlags& flags, bool forecast_mode,
                         core::MissionRequest& request) {
  request.smooth = flags.smooth || flags.refine;
  request.refine = flags.refine;
  if (flags.refine_waypoints) {
    if (!flags.refine) return FlagError("--refine-waypoints", "needs --refine");
    const std::optional<int> cap = ParseInt(*flags.refine_waypoints);
    if (!cap || *cap < 2 || *cap > core::kMaxRefinementWaypoints) {
      return FlagError("--refine-waypoints", "must be a whole number from 2 to " +
                                                 std::to_string(core::kMaxRefinementWaypoints) +
                                                 " (got " + Quote(*flags.refine_waypoints) + ")");
    }
    request.refinement.max_waypoints = *cap;
  }
  if (flags.corridor) {
    ASSIGN_OR_RETURN(
        const double width,
        ParsePositiveFlag(forecast_mode ? "--corridor-m" : "--corridor", *flags.corridor));
    request.corridor_width = width;
  }
  if (flags.depart_step && !flags.depart_window) {
    return FlagError("--depart-step", "needs --depart-window");
  }
  if (flags.depart_window) {
    ASSIGN_OR_RETURN(const core::DepartureWindow window, ParseWindow(flags, forecast_mode));
    request.departure_window = window;
    request.depart_time.reset();
  }
  if (flags.beyond_forecast) {
    const std::optional<core::BeyondForecast> beyond =
        core::ParseBeyondForecast(*flags.beyond_forecast);
    if (!beyond) {
      return FlagError("--beyond-forecast",
                       "expected fail or hold-last (got " + Quote(*flags.beyond_forecast) + ")");
    }
    request.beyond_forecast = *beyond;
  }
  return core::OkStatus();
}

Result<std::vector<Vec2>> ParseExtraGoals(const MissionFlags& flags, bool forecast_mode) {
  std::vector<Vec2> goals;
  for (const std::string& text : flags.extra_goals) {
    const std::optional<Vec2> p = ParsePoint(text);
    if (!p) {
      return FlagError("--goal", std::string("expected ") + (forecast_mode ? "LON,LAT" : "X,Y") +
                                     " with two finite numbers (got " + Quote(text) + ")");
    }
    goals.push_back(*p);
  }
  return goals;
}

}  // namespace

namespace {

// What both modes take from their validated single-leg setup, then the mission flags. `request`
// arrives with its source, start and first goal set.
Result<core::MissionRequest> CompleteRequest(core::MissionRequest request,
                                             const core::SearchProblem& problem,
                                             const core::GridGraph& graph,
                                             const core::SearchOptions& options,
                                             const MissionFlags& flags, bool forecast_mode) {
  ASSIGN_OR_RETURN(const std::vector<Vec2> extra, ParseExtraGoals(flags, forecast_mode));
  request.goals.insert(request.goals.end(), extra.begin(), extra.end());
  request.depart_time = problem.depart_time;
  request.speed = problem.cost.speed;
  request.tolerance = problem.cost.relative_tolerance;
  request.grid_spacing = graph.spacing();
  request.sectors = graph.sectors();
  request.search = options;
  RETURN_IF_ERROR(ApplyMissionFlags(flags, forecast_mode, request));
  return request;
}

}  // namespace

Result<core::MissionRequest> BuildMissionRequest(const PlanSetup& setup,
                                                 const MissionFlags& flags) {
  core::MissionRequest request;
  request.source = core::AnalyticSource{setup.field_spec, setup.field, nullptr};
  request.start = setup.problem.start;
  request.goals = {setup.problem.goal};
  return CompleteRequest(std::move(request), setup.problem, *setup.graph, setup.options, flags,
                         false);
}

Result<core::MissionRequest> BuildMissionRequest(const ForecastSetup& setup,
                                                 const MissionFlags& flags) {
  core::MissionRequest request;
  // The setup's forecast is already averaged over the dive band: the request flies its one level.
  request.source = core::ForecastSource{std::filesystem::path(setup.path).filename().string(),
                                        setup.forecast, setup.field->interpolation()};
  request.start = {setup.start.lon_deg, setup.start.lat_deg};
  request.goals = {{setup.goal.lon_deg, setup.goal.lat_deg}};
  request.max_vertices = kMaxForecastVertices;
  return CompleteRequest(std::move(request), setup.problem, *setup.graph, setup.options, flags,
                         true);
}

Status NameFlag(const Status& status, bool forecast_mode, bool goals_from_file) {
  const std::string& message = status.message();
  const auto renamed = [&](std::string_view field, const std::string& flag) {
    return Status(status.code(), flag + message.substr(field.size()));
  };
  if (message.rfind("goals[", 0) == 0) {
    const std::size_t close = message.find("]: ");
    if (close != std::string::npos) {
      const int index = std::stoi(message.substr(6, close - 6));
      const std::string rest = message.substr(close + 3);
      if (goals_from_file) {
        return {status.code(), "--goals-file: goal " + std::to_string(index + 1) + ": " + rest};
      }
      return {status.code(), "--goal: " + rest};
    }
  }
  const std::array<std::pair<std::string_view, std::string>, 6> table = {{
      {"start:", "--start:"},
      {"depart_time:", forecast_mode ? "--depart:" : "--t0:"},
      {"grid_spacing:", forecast_mode ? "--grid-m:" : "--grid:"},
      {"departure_window:", "--depart-window:"},
      {"dive:", "--dive-to:"},
      {"beyond_forecast:", "--beyond-forecast:"},
  }};
  for (const auto& [field, flag] : table) {
    if (message.rfind(field, 0) == 0) return renamed(field, flag);
  }
  return status;
}

}  // namespace zermelo::plan
