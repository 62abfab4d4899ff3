#include "tests/bench/forecast_setup.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "tests/bench/flag_parsing.h"

namespace zermelo::bench {
namespace {

using core::Result;
using core::Status;
using core::Vec2;

// Grid margin around the start-goal box: half their distance, and at least this many metres,
// so that a route can swing wide of the straight line (into a favourable current, round land).
constexpr double kMinMarginM = 20e3;

// The start-goal box widened by the margin: the graph's extent and the field's.
core::Box MissionArea(const Vec2& start, const Vec2& goal) {
  const double margin = std::max(0.5 * (goal - start).norm(), kMinMarginM);
  return {start.cwiseMin(goal) - Vec2::Constant(margin),
          start.cwiseMax(goal) + Vec2::Constant(margin)};
}

std::string FormatLonLat(const core::LonLat& p) {
  return "(" + FormatNumber(p.lon_deg) + ", " + FormatNumber(p.lat_deg) + ")";
}

Result<core::LonLat> ParseLonLatFlag(std::string_view flag, std::string_view text) {
  const std::optional<Vec2> point = ParsePoint(text);
  if (!point) {
    return FlagError(flag, "expected LON,LAT in decimal degrees (got " + Quote(text) + ")");
  }
  if (!(point->y() > -90.0 && point->y() < 90.0) || std::abs(point->x()) > 360.0) {
    return FlagError(flag, "latitude must be inside (-90, 90) and longitude within +-360 (got " +
                               Quote(text) + ")");
  }
  const double lon = std::remainder(point->x(), 360.0);  // -180..180, as the readers store it
  return core::LonLat{lon, point->y()};
}

Result<core::InterpolationOptions> ParseInterpolationFlag(std::string_view text) {
  std::vector<std::string_view> parts;
  std::string_view rest = text;
  while (true) {
    const std::size_t comma = rest.find(',');
    parts.push_back(rest.substr(0, comma));
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  const auto space = parts.size() == 3 ? core::ParseSpaceScheme(parts[0]) : std::nullopt;
  const auto depth = parts.size() == 3 ? core::ParseAxisScheme(parts[1]) : std::nullopt;
  const auto time = parts.size() == 3 ? core::ParseAxisScheme(parts[2]) : std::nullopt;
  if (!space || !depth || !time) {
    return FlagError("--interp",
                     "expected SPACE,DEPTH,TIME with SPACE nearest, bilinear or "
                     "bicubic and DEPTH, TIME nearest, linear, cubic or akima (got " +
                         Quote(text) + ")");
  }
  return core::InterpolationOptions{*space, *depth, *time};
}

Result<std::optional<core::DiveProfile>> ParseDiveFlags(const ForecastFlags& flags) {
  if (!flags.dive_to) {
    if (flags.climb_to) return FlagError("--climb-to", "needs --dive-to");
    return std::optional<core::DiveProfile>();
  }
  core::DiveProfile dive;
  ASSIGN_OR_RETURN(const double dive_to, ParseNumberFlag("--dive-to", *flags.dive_to));
  dive.dive_to_m = dive_to;
  if (flags.climb_to) {
    ASSIGN_OR_RETURN(const double climb_to, ParseNumberFlag("--climb-to", *flags.climb_to));
    dive.climb_to_m = climb_to;
  }
  if (Status s = dive.Validate(); !s.ok()) {
    const bool climb = s.message().find("climb_to") != std::string::npos &&
                       s.message().find("dive_to") == std::string::npos;
    return FlagError(climb ? "--climb-to" : "--dive-to", s.message());
  }
  return std::optional<core::DiveProfile>(dive);
}

std::string FileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// Start and goal must be water inside the forecast, at the depth the glider uses.
Status CheckEndpoint(std::string_view flag, const core::LonLat& ll, const Vec2& p,
                     const ForecastSetup& setup) {
  double fx = 0.0;
  double fy = 0.0;
  if (!setup.field->LocateIndex(p, fx, fy)) {
    return FlagError(flag,
                     FormatLonLat(ll) + " is outside the forecast area of " + FileName(setup.path));
  }
  if (setup.land->PointBlocked(p)) {
    return FlagError(flag, FormatLonLat(ll) + " is on land in " + FileName(setup.path));
  }
  return core::OkStatus();
}

Status SetDeparture(const ForecastFlags& flags, ForecastSetup& setup) {
  const core::TimeWindow span = setup.field->Span();
  if (!flags.depart) {
    setup.problem.depart_time = span.begin;
    return core::OkStatus();
  }
  const std::optional<double> depart = core::ParseRfc3339(*flags.depart);
  if (!depart) {
    return FlagError("--depart", "expected an RFC 3339 time such as 2024-10-28T06:00:00Z (got " +
                                     Quote(*flags.depart) + ")");
  }
  if (!span.Contains(*depart)) {
    return FlagError("--depart", core::FormatRfc3339(*depart) + " is outside the forecast's " +
                                     core::FormatRfc3339(span.begin) + " to " +
                                     core::FormatRfc3339(span.end));
  }
  setup.problem.depart_time = *depart;
  return core::OkStatus();
}

Status MakeGraph(const ForecastFlags& flags, const Vec2& start, const Vec2& goal,
                 ForecastSetup& setup) {
  ASSIGN_OR_RETURN(const double grid, ParsePositiveFlag("--grid-m", flags.grid_m));
  ASSIGN_OR_RETURN(const int sectors, ParseSectorsFlag(flags.sectors));
  const core::Box domain = setup.field->Domain();
  core::Box box = MissionArea(start, goal);
  box.min = box.min.cwiseMax(domain.min);
  box.max = box.max.cwiseMin(domain.max);
  const Vec2 size = box.max - box.min;
  const double vertices = (size.x() / grid + 1.0) * (size.y() / grid + 1.0);
  if (vertices > kMaxForecastVertices) {
    return FlagError("--grid-m", FormatNumber(grid) + " m gives " + FormatNumber(vertices) +
                                     " vertices over the mission area; the limit is " +
                                     FormatNumber(kMaxForecastVertices));
  }
  Result<core::GridGraph> graph = core::GridGraph::Create(box, grid, sectors);
  if (!graph.ok()) return FlagError("--grid-m", graph.status().message());
  setup.graph = std::make_unique<const core::GridGraph>(std::move(graph).value());
  for (const auto& [flag, p] : {std::pair{"--start", start}, std::pair{"--goal", goal}}) {
    if (!setup.graph->Bounds().Contains(p)) {
      return FlagError(flag, "lies beyond the last grid vertex; use a --grid-m that fits");
    }
  }
  return core::OkStatus();
}

Status SetSearch(const ForecastFlags& flags, ForecastSetup& setup) {
  ASSIGN_OR_RETURN(const double speed, ParsePositiveFlag("--speed", flags.speed));
  setup.problem.cost.speed = speed;
  return ApplySearchFlags(flags.tolerance, flags.method, flags.timeout_s, setup.problem.cost,
                          setup.options, setup.timeout_s);
}

// Reads the file (and averages it over the dive band) into setup.forecast.
Status LoadInto(const ForecastFlags& flags, ForecastSetup& setup) {
  if (flags.u_variable.has_value() != flags.v_variable.has_value()) {
    return FlagError(flags.u_variable ? "--v-var" : "--u-var", "set --u-var and --v-var together");
  }
  core::ReadOptions read;
  read.u_variable = flags.u_variable.value_or("");
  read.v_variable = flags.v_variable.value_or("");
  Result<core::ForecastGrid> loaded = core::LoadForecast(flags.forecast, read);
  if (!loaded.ok()) {
    return {loaded.status().code(), "--forecast: " + loaded.status().message()};
  }
  setup.forecast = std::move(loaded).value();
  if (setup.dive) {
    Result<core::ForecastGrid> averaged = core::AverageOverDiveBand(setup.forecast, *setup.dive);
    if (!averaged.ok()) return FlagError("--dive-to", averaged.status().message());
    setup.forecast = std::move(averaged).value();
  }
  return core::OkStatus();
}

}  // namespace

Result<ForecastSetup> BuildForecastSetup(const ForecastFlags& flags) {
  ForecastSetup setup;
  setup.path = flags.forecast;
  ASSIGN_OR_RETURN(const core::LonLat start, ParseLonLatFlag("--start", flags.start));
  ASSIGN_OR_RETURN(const core::LonLat goal, ParseLonLatFlag("--goal", flags.goal));
  setup.start = start;
  setup.goal = goal;
  ASSIGN_OR_RETURN(const core::InterpolationOptions interpolation,
                   ParseInterpolationFlag(flags.interpolation));
  ASSIGN_OR_RETURN(std::optional<core::DiveProfile> dive, ParseDiveFlags(flags));
  setup.dive = dive;
  RETURN_IF_ERROR(SetSearch(flags, setup));

  const auto load_begin = std::chrono::steady_clock::now();
  RETURN_IF_ERROR(LoadInto(flags, setup));
  // The frame's centre: the middle of the mission, where its distances are most exact.
  const core::LocalFrame frame(
      {setup.start.lon_deg + 0.5 * std::remainder(setup.goal.lon_deg - setup.start.lon_deg, 360.0),
       0.5 * (setup.start.lat_deg + setup.goal.lat_deg)});
  const Vec2 start_m = frame.ToLocal(setup.start);
  const Vec2 goal_m = frame.ToLocal(setup.goal);
  const core::Box area = MissionArea(start_m, goal_m);
  Result<core::GriddedCurrentField> field = std::visit(
      [&](const auto& data) {
        return core::GriddedCurrentField::Create(data, frame, interpolation, area);
      },
      setup.forecast);
  if (!field.ok()) return Status(field.status().code(), "--forecast: " + field.status().message());
  setup.field = std::make_unique<const core::GriddedCurrentField>(std::move(field).value());
  setup.load_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - load_begin).count();
  // Surface flight samples the top level; a dive band has been averaged into one level.
  setup.problem.depth_m = setup.field->depths_m().front();
  setup.land = std::make_unique<const core::LandObstacles>(*setup.field, setup.problem.depth_m);

  RETURN_IF_ERROR(CheckEndpoint("--start", setup.start, start_m, setup));
  RETURN_IF_ERROR(CheckEndpoint("--goal", setup.goal, goal_m, setup));
  RETURN_IF_ERROR(SetDeparture(flags, setup));
  RETURN_IF_ERROR(MakeGraph(flags, start_m, goal_m, setup));
  setup.problem.start = start_m;
  setup.problem.goal = goal_m;
  setup.problem.field = setup.field.get();
  setup.problem.graph = setup.graph.get();
  setup.problem.obstacles = setup.land.get();
  return setup;
}

}  // namespace zermelo::bench
