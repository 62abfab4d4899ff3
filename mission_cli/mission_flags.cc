#include "mission_cli/mission_flags.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/mission/mission_defaults.h"
#include "mission_cli/position_text.h"
#include "mission_cli/time_text.h"
#include "mission_cli/usage_error.h"

namespace zermelo::mission_cli {
namespace {

namespace v1 = zermelo::v1;

const core::MissionDefaults& Defaults(FieldKind kind) {
  return kind == FieldKind::kAnalytic ? core::kAnalyticDefaults : core::kForecastDefaults;
}

// A default as the help shows it: 0.3, 2000.
std::string Shown(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

v1::SpaceScheme SpaceSchemeFor(const std::string& flag, const std::string& name) {
  if (name == "nearest") return v1::SPACE_SCHEME_NEAREST;
  if (name == "bilinear") return v1::SPACE_SCHEME_BILINEAR;
  if (name == "bicubic") return v1::SPACE_SCHEME_BICUBIC;
  throw UsageError(flag + ": horizontal scheme " + Quoted(name) +
                   " is not one of nearest, bilinear, bicubic");
}

v1::AxisScheme AxisSchemeFor(const std::string& flag, const std::string& name,
                             const std::string& axis) {
  if (name == "nearest") return v1::AXIS_SCHEME_NEAREST;
  if (name == "linear") return v1::AXIS_SCHEME_LINEAR;
  if (name == "cubic") return v1::AXIS_SCHEME_CUBIC;
  if (name == "akima") return v1::AXIS_SCHEME_AKIMA;
  throw UsageError(flag + ": " + axis + " scheme " + Quoted(name) +
                   " is not one of nearest, linear, cubic, akima");
}

google::protobuf::Timestamp NowUtc() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(since_epoch);
  google::protobuf::Timestamp now;
  now.set_seconds(seconds.count());
  now.set_nanos(static_cast<std::int32_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch - seconds).count()));
  return now;
}

v1::SearchMethod MethodFor(const std::string& name) {
  if (name.empty()) return v1::SEARCH_METHOD_UNSPECIFIED;
  if (name == "tve") return v1::SEARCH_METHOD_TVE;
  if (name == "itve") return v1::SEARCH_METHOD_ITVE;
  if (name == "atve") return v1::SEARCH_METHOD_ASTAR_TVE;
  if (name == "ztve") return v1::SEARCH_METHOD_ZTVE;
  if (name == "zatve") return v1::SEARCH_METHOD_ZASTAR_TVE;
  throw UsageError("--method: " + Quoted(name) + " is not one of tve, itve, atve, ztve, zatve");
}

v1::PathQuality PathFor(const std::string& name) {
  if (name.empty()) return v1::PATH_QUALITY_UNSPECIFIED;
  if (name == "graph") return v1::PATH_QUALITY_GRAPH;
  if (name == "smooth") return v1::PATH_QUALITY_SMOOTHED;
  if (name == "refine") return v1::PATH_QUALITY_REFINED;
  throw UsageError("--path: " + Quoted(name) + " is not one of graph, smooth, refine");
}

v1::BeyondForecast BeyondFor(const std::string& name) {
  if (name.empty()) return v1::BEYOND_FORECAST_UNSPECIFIED;
  if (name == "fail") return v1::BEYOND_FORECAST_FAIL;
  if (name == "hold-last") return v1::BEYOND_FORECAST_HOLD_LAST;
  throw UsageError("--beyond-forecast: " + Quoted(name) + " is not one of fail, hold-last");
}

// NN of a file named goto_lNN.ma, if -o names one.
std::optional<int> GotoListNumber(const std::string& path) {
  const std::string name = path.substr(path.find_last_of('/') + 1);
  if (name.size() < 10 || name.rfind("goto_l", 0) != 0 || name.substr(name.size() - 3) != ".ma") {
    return std::nullopt;
  }
  const std::string digits = name.substr(6, name.size() - 9);
  if (digits.empty() || digits.size() > 2) return std::nullopt;
  for (const char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  return std::stoi(digits);
}

}  // namespace

std::vector<std::string> SplitText(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return parts;
}

std::string Quoted(const std::string& text) {
  return "'" + text + "'";
}

double FlagNumber(const std::string& flag, const std::string& text, const std::string& what) {
  const std::optional<double> value = ParseNumber(text);
  if (!value) {
    throw UsageError(flag + ": " + Quoted(text) + " is not a finite number (" + what + ")");
  }
  return *value;
}

double PositiveFlagNumber(const std::string& flag, const std::string& text,
                          const std::string& what) {
  const double value = FlagNumber(flag, text, what);
  if (value <= 0.0) throw UsageError(flag + ": must be > 0 (" + what + "), got " + text);
  return value;
}

double NonNegativeFlagNumber(const std::string& flag, const std::string& text,
                             const std::string& what) {
  const double value = FlagNumber(flag, text, what);
  if (value < 0.0) throw UsageError(flag + ": must be >= 0 (" + what + "), got " + text);
  return value;
}

std::vector<ExportTarget> ExportTargets(const OutputFlags& outputs) {
  std::vector<ExportTarget> targets;
  const std::vector<std::tuple<v1::ExportFormat, const char*, const std::string*>> all = {
      {v1::EXPORT_FORMAT_SLOCUM_GOTO, "-o", &outputs.goto_file},
      {v1::EXPORT_FORMAT_GEOJSON, "--geojson", &outputs.geojson},
      {v1::EXPORT_FORMAT_KML, "--kml", &outputs.kml},
      {v1::EXPORT_FORMAT_GPX, "--gpx", &outputs.gpx},
      {v1::EXPORT_FORMAT_CSV, "--csv", &outputs.csv},
      {v1::EXPORT_FORMAT_SEAGLIDER_TARGETS, "--targets", &outputs.targets},
      {v1::EXPORT_FORMAT_SVG, "--svg", &outputs.svg}};
  for (const auto& [format, flag, path] : all) {
    if (!path->empty()) targets.push_back({format, flag, *path});
  }
  return targets;
}

std::vector<v1::ExportFormat> RequestedExports(const OutputFlags& outputs) {
  std::vector<v1::ExportFormat> formats;
  for (const ExportTarget& target : ExportTargets(outputs)) formats.push_back(target.format);
  return formats;
}

void AddPlanFlags(CLI::App* command, PlanFlags* flags) {
  command
      ->add_option("--forecast", flags->forecast,
                   "forecast id (see `zermelo forecasts`; jet: DESIGN.md's analytic benchmark)")
      ->type_name("ID");
  command
      ->add_option("--start", flags->start,
                   "where the glider starts: LON,LAT in decimal degrees (-125.0,48.0), DDMM as "
                   "in goto files (-12500.000,4800.000) or with letters (4800.000N,12500.000W); "
                   "analytic field: X,Y")
      ->type_name("LON,LAT")
      ->required();
  command
      ->add_option("--goal", flags->goals,
                   "a goal LON,LAT, written as --start's (X,Y); repeat for several, in order")
      ->type_name("LON,LAT");
  command
      ->add_option("--goals-file", flags->goals_file,
                   "a Slocum goto_lNN.ma whose waypoints are goals, after any --goal (-: read "
                   "it from standard input)")
      ->type_name("FILE");
  command
      ->add_option("--keep-out", flags->keep_out,
                   "a GeoJSON file of zones no leg may enter (Polygon, MultiPolygon, Feature or "
                   "FeatureCollection; holes respected; named by properties.name); repeatable")
      ->type_name("FILE.geojson");
  command
      ->add_option("--min-depth,--min-depth-m", flags->min_depth,
                   "keep to water at least this deep, m (the forecast's bathymetry, else its "
                   "deepest water level)")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--bathymetry", flags->bathymetry,
                   "a sea-floor file as GEBCO ships it (elevation(lat, lon)), taking precedence "
                   "over the forecast's own: its id in the server's forecast directory (zermelo-"
                   "plan: a local path)")
      ->type_name("ID|FILE");
  command
      ->add_option("--coast-margin-m", flags->coast_margin,
                   "keep at least this far from land, m (the forecast's land cells)")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--depart", flags->depart,
                   "departure, RFC 3339 UTC (2024-10-29T00:00:00Z) or now (analytic: its own "
                   "time, a number); default: the forecast's first time")
      ->type_name("TIME");
  command
      ->add_option("--speed", flags->speed,
                   "glider speed through the water, m/s (default " +
                       Shown(core::kForecastDefaults.speed) + "; analytic fields " +
                       Shown(core::kAnalyticDefaults.speed) + ")")
      ->type_name("FLOAT (m/s)");
  command
      ->add_option("--dive-to", flags->dive_to,
                   "bottom of the yo, m below the surface (currents are averaged over the band)")
      ->type_name("FLOAT (m)");
  command->add_option("--climb-to", flags->climb_to, "top of the yo, m below the surface (0)")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--floor-margin-m", flags->floor_margin,
                   "with --dive-to: turn this far above a sea floor the forecast's bathymetry "
                   "shows, m (default 5)")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--grid-m", flags->grid,
                   "spacing of the planning grid, m (default " +
                       Shown(core::kForecastDefaults.grid_spacing) + "; analytic fields " +
                       Shown(core::kAnalyticDefaults.grid_spacing) + ")")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--sectors", flags->sectors,
                   "grid connectivity: 1 (8 neighbours), 2 (16) or 3 (32; default)")
      ->check(CLI::Range(1, 3));
  command
      ->add_option("--tolerance", flags->tolerance,
                   "relative tolerance of each edge's integration, within [1e-12, 0.1) "
                   "(default 1e-5)")
      ->type_name("FLOAT");
  command
      ->add_option("--method", flags->method,
                   "search: tve, itve, atve, ztve or zatve (default zatve)")
      ->type_name("NAME");
  command
      ->add_option("--path", flags->path,
                   "graph (as searched), smooth (default) or refine (straight legs close to "
                   "the optimal-control optimum)")
      ->type_name("NAME");
  command
      ->add_option("--refine-waypoints", flags->refine_waypoints,
                   "with --path refine: at most this many waypoints per leg (default 16)")
      ->check(CLI::Range(2, 256));
  command
      ->add_option("--corridor-m", flags->corridor,
                   "search a corridor this wide (m) around a coarse route first")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--beyond-forecast", flags->beyond_forecast,
                   "a route past the forecast's end: fail (default) or hold-last (keep the "
                   "last currents)")
      ->type_name("NAME");
  command
      ->add_option("--interp", flags->interp,
                   "SPACE[,DEPTH[,TIME]]: nearest|bilinear|bicubic, then "
                   "nearest|linear|cubic|akima")
      ->type_name("SCHEMES");
  command
      ->add_option("-o,--goto", flags->outputs.goto_file,
                   "write the Slocum goto file here (several: beside it, named by the server). "
                   "-: on standard output, for this or any one output flag (the plan then goes "
                   "to stderr)")
      ->type_name("FILE");
  command->add_option("--geojson", flags->outputs.geojson, "write the route as GeoJSON")
      ->type_name("FILE");
  command->add_option("--kml", flags->outputs.kml, "write the route as KML (Google Earth)")
      ->type_name("FILE");
  command->add_option("--gpx", flags->outputs.gpx, "write the route as GPX")->type_name("FILE");
  command->add_option("--csv", flags->outputs.csv, "write the waypoints as CSV")->type_name("FILE");
  command->add_option("--targets", flags->outputs.targets, "write a Seaglider targets file")
      ->type_name("FILE");
  command->add_option("--svg", flags->outputs.svg, "write a map of the route over the currents")
      ->type_name("FILE");
  command->add_option("--title", flags->title, "title of the SVG map");
  AddSpreadFlags(command, &flags->spread);
}

void AddDepartureFlags(CLI::App* command, DepartureFlags* flags, WindowFlag window_flag) {
  CLI::Option* window =
      command
          ->add_option("--window", flags->window,
                       "earliest and latest departure BEGIN,END, RFC 3339 UTC (analytic: numbers)")
          ->type_name("BEGIN,END");
  CLI::Option* step =
      command
          ->add_option("--step", flags->step,
                       "between sampled departures: 1h, 30min, 600 (s); analytic: a number")
          ->type_name("DURATION");
  CLI::Option* sample_grid =
      command
          ->add_option("--sample-grid-m", flags->sample_grid,
                       "grid spacing of the sampling searches, m (coarser is faster; default: "
                       "--grid-m)")
          ->type_name("FLOAT (m)");
  if (window_flag == WindowFlag::kRequired) {
    window->required();
    step->required();
    return;
  }
  // A departure search is asked for by --window; its other flags mean nothing without it.
  window->needs(step);
  step->needs(window);
  sample_grid->needs(window);
}

std::optional<v1::GotoText> ReadGoalsFile(const std::string& path, std::istream& standard_input) {
  if (path.empty()) return std::nullopt;
  std::ostringstream text;
  if (path == kStandardStream) {
    text << standard_input.rdbuf();
    if (text.str().empty()) throw UsageError("--goals-file: standard input is empty");
  } else {
    std::ifstream in(path);
    if (!in) throw UsageError("--goals-file: cannot read " + Quoted(path));
    text << in.rdbuf();
  }
  v1::GotoText goto_text;
  goto_text.set_file_name(path == kStandardStream ? "stdin"
                                                  : path.substr(path.find_last_of('/') + 1));
  goto_text.set_text(text.str());
  return goto_text;
}

v1::KeepOutZone ReadKeepOutFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("--keep-out: cannot read " + Quoted(path));
  std::string text;
  std::array<char, 65536> buffer{};
  while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0) {
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxKeepOutFileBytes) {
      throw UsageError("--keep-out: " + Quoted(path) + " is larger than " +
                       std::to_string(kMaxKeepOutFileBytes) + " bytes, the server's limit");
    }
  }
  if (in.bad()) throw UsageError("--keep-out: cannot read " + Quoted(path));
  v1::KeepOutZone zone;
  zone.set_name(path.substr(path.find_last_of('/') + 1));
  zone.set_geojson(std::move(text));
  return zone;
}

v1::Position ParsePosition(const std::string& flag, const std::string& text, FieldKind kind) {
  const bool analytic = kind == FieldKind::kAnalytic;
  if (kind == FieldKind::kGridded || (kind == FieldKind::kUnknown && IsDdmmText(text))) {
    const LonLat lon_lat = ParseLonLat(flag, text);
    v1::Position position;
    position.mutable_geo()->set_lon_deg(lon_lat.lon_deg);
    position.mutable_geo()->set_lat_deg(lon_lat.lat_deg);
    return position;
  }
  const std::vector<std::string> parts = SplitText(text, ',');
  if (parts.size() != 2) {
    throw UsageError(flag + ": " + Quoted(text) + " is not " + (analytic ? "X,Y" : "LON,LAT"));
  }
  const double first = FlagNumber(flag, parts[0], analytic ? "x" : "longitude, degrees");
  const double second = FlagNumber(flag, parts[1], analytic ? "y" : "latitude, degrees");
  v1::Position position;
  if (analytic) {
    position.mutable_frame()->set_x(first);
    position.mutable_frame()->set_y(second);
    return position;
  }
  position.mutable_geo()->set_lon_deg(first);
  position.mutable_geo()->set_lat_deg(second);
  return position;
}

v1::Time ParseTime(const std::string& flag, const std::string& text, FieldKind kind) {
  v1::Time time;
  const std::optional<double> number = ParseNumber(text);
  const std::optional<google::protobuf::Timestamp> utc = number ? std::nullopt : ParseRfc3339(text);
  if (kind == FieldKind::kAnalytic) {
    if (!number) {
      throw UsageError(flag + ": " + Quoted(text) +
                       " is not a number (an analytic field's own time, e.g. 4; 'now' is for "
                       "forecasts in UTC)");
    }
    time.set_field_time(*number);
  } else if (text == "now") {
    *time.mutable_utc() = NowUtc();
  } else if (utc) {
    *time.mutable_utc() = *utc;
  } else if (kind == FieldKind::kUnknown && number) {
    time.set_field_time(*number);
  } else {
    throw UsageError(flag + ": " + Quoted(text) +
                     " is not an RFC 3339 UTC time (e.g. 2024-10-29T00:00:00Z) or now");
  }
  return time;
}

v1::TimeSpan ParseTimeSpan(const std::string& flag, const std::string& text, FieldKind kind) {
  v1::TimeSpan span;
  if (kind == FieldKind::kAnalytic) {
    span.set_field_time(PositiveFlagNumber(flag, text, "the field's own time units"));
    return span;
  }
  const std::optional<double> seconds = ParseDurationSeconds(text);
  if (!seconds) {
    throw UsageError(flag + ": " + Quoted(text) +
                     " is not a duration (e.g. 1h, 30min, 90s, or seconds)");
  }
  if (*seconds <= 0.0) throw UsageError(flag + ": must be > 0, got " + text);
  *span.mutable_duration() = ToDuration(*seconds);
  return span;
}

v1::Interpolation ParseInterpolation(const std::string& flag, const std::string& text) {
  v1::Interpolation interpolation;
  if (text.empty()) return interpolation;
  const std::vector<std::string> parts = SplitText(text, ',');
  if (parts.size() > 3) {
    throw UsageError(flag + ": " + Quoted(text) + " is not SPACE[,DEPTH[,TIME]]");
  }
  interpolation.set_space(SpaceSchemeFor(flag, parts[0]));
  if (parts.size() > 1) interpolation.set_depth(AxisSchemeFor(flag, parts[1], "depth"));
  if (parts.size() > 2) interpolation.set_time(AxisSchemeFor(flag, parts[2], "time"));
  return interpolation;
}

v1::MissionRequest BuildMissionRequest(const PlanFlags& flags, FieldKind kind,
                                       const std::optional<v1::GotoText>& goals) {
  v1::MissionRequest request;
  if (flags.forecast.empty()) throw UsageError(kForecastMissing);
  request.set_forecast_id(flags.forecast);
  *request.mutable_start() = ParsePosition("--start", flags.start, kind);
  for (std::size_t i = 0; i < flags.goals.size(); ++i) {
    *request.add_goals() = ParsePosition("--goal[" + std::to_string(i) + "]", flags.goals[i], kind);
  }
  if (goals) *request.mutable_goals_goto() = *goals;
  for (const std::string& path : flags.keep_out) *request.add_keep_out() = ReadKeepOutFile(path);
  if (!flags.min_depth.empty()) {
    request.set_min_depth_m(NonNegativeFlagNumber("--min-depth", flags.min_depth, "m"));
  }
  if (!flags.bathymetry.empty()) request.set_bathymetry(flags.bathymetry);
  if (!flags.coast_margin.empty()) {
    request.set_coast_margin_m(NonNegativeFlagNumber("--coast-margin-m", flags.coast_margin, "m"));
  }
  if (flags.goals.empty() && !goals) {
    throw UsageError("--goal: give at least one goal (--goal LON,LAT or --goals-file FILE)");
  }
  if (!flags.depart.empty()) *request.mutable_depart() = ParseTime("--depart", flags.depart, kind);
  if (flags.speed.empty()) {
    request.set_speed_mps(Defaults(kind).speed);
  } else {
    request.set_speed_mps(PositiveFlagNumber("--speed", flags.speed, "m/s through the water"));
  }
  if (!flags.dive_to.empty() || !flags.climb_to.empty()) {
    if (kind == FieldKind::kAnalytic) {
      throw UsageError(std::string(flags.dive_to.empty() ? "--climb-to" : "--dive-to") +
                       ": forecast '" + flags.forecast + "' is analytic (2-D): no dive band");
    }
    if (flags.dive_to.empty()) throw UsageError("--dive-to: needed with --climb-to (m)");
    const double dive_m = PositiveFlagNumber("--dive-to", flags.dive_to, "m below the surface");
    const double climb_m =
        flags.climb_to.empty()
            ? 0.0
            : NonNegativeFlagNumber("--climb-to", flags.climb_to, "m below the surface");
    if (climb_m >= dive_m) {
      throw UsageError("--climb-to: " + flags.climb_to + " m must be above --dive-to " +
                       flags.dive_to + " m");
    }
    request.mutable_dive()->set_dive_to_m(dive_m);
    request.mutable_dive()->set_climb_to_m(climb_m);
    if (!flags.floor_margin.empty()) {
      request.mutable_dive()->mutable_floor_margin_m()->set_value(
          NonNegativeFlagNumber("--floor-margin-m", flags.floor_margin, "m above the floor"));
    }
  } else if (!flags.floor_margin.empty()) {
    throw UsageError("--floor-margin-m: needs --dive-to (m)");
  }
  if (!flags.grid.empty()) {
    request.set_grid_spacing_m(PositiveFlagNumber("--grid-m", flags.grid, "m"));
  } else {
    request.set_grid_spacing_m(Defaults(kind).grid_spacing);
  }
  request.set_sectors(flags.sectors);
  if (!flags.tolerance.empty()) {
    request.set_tolerance(PositiveFlagNumber("--tolerance", flags.tolerance, "relative"));
  }
  request.set_method(MethodFor(flags.method));
  request.set_path(PathFor(flags.path));
  if (flags.refine_waypoints != 0) {
    if (request.path() != v1::PATH_QUALITY_REFINED) {
      throw UsageError("--refine-waypoints: needs --path refine");
    }
    request.set_refine_max_waypoints(flags.refine_waypoints);
  }
  if (!flags.corridor.empty()) {
    request.set_corridor_width_m(PositiveFlagNumber("--corridor-m", flags.corridor, "m"));
  }
  request.set_beyond_forecast(BeyondFor(flags.beyond_forecast));
  *request.mutable_interpolation() = ParseInterpolation("--interp", flags.interp);
  for (const v1::ExportFormat format : RequestedExports(flags.outputs)) request.add_exports(format);
  if (const std::optional<int> list = GotoListNumber(flags.outputs.goto_file)) {
    request.mutable_goto_options()->set_list_number(*list);
  }
  request.set_title(flags.title);
  ApplySpreadFlags(flags.spread, kind == FieldKind::kAnalytic, &request);
  return request;
}

v1::DepartureWindow BuildDepartureWindow(const DepartureFlags& flags, FieldKind kind) {
  v1::DepartureWindow window;
  const std::vector<std::string> parts = SplitText(flags.window, ',');
  if (parts.size() != 2) {
    throw UsageError("--window: " + Quoted(flags.window) + " is not BEGIN,END");
  }
  *window.mutable_begin() = ParseTime("--window (BEGIN)", parts[0], kind);
  *window.mutable_end() = ParseTime("--window (END)", parts[1], kind);
  if (window.begin().kind_case() == window.end().kind_case()) {
    const bool reversed =
        window.begin().has_utc()
            ? std::pair(window.end().utc().seconds(), window.end().utc().nanos()) <
                  std::pair(window.begin().utc().seconds(), window.begin().utc().nanos())
            : window.end().field_time() < window.begin().field_time();
    if (reversed) throw UsageError("--window: END " + parts[1] + " is before BEGIN " + parts[0]);
  } else {
    throw UsageError("--window: BEGIN and END must be both times or both numbers");
  }
  const FieldKind step_kind =
      kind == FieldKind::kUnknown && window.begin().kind_case() == v1::Time::kFieldTime
          ? FieldKind::kAnalytic
          : kind;
  *window.mutable_step() = ParseTimeSpan("--step", flags.step, step_kind);
  if (!flags.sample_grid.empty()) {
    window.set_sample_grid_spacing_m(PositiveFlagNumber("--sample-grid-m", flags.sample_grid, "m"));
  }
  return window;
}

}  // namespace zermelo::mission_cli
