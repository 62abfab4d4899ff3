#include "client/client_flags.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <utility>

#include "client/exit_codes.h"
#include "client/output_files.h"
#include "client/position_text.h"
#include "client/time_text.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

std::vector<std::string> Split(const std::string& text, char separator) {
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

// No forecast is assumed: a LON,LAT start would be read in the jet's frame, or a gridded forecast
// guessed.
constexpr const char* kForecastMissing =
    "--forecast: required: name the forecast to plan over (`zermelo forecasts` lists them; jet "
    "is the analytic benchmark)";

std::string Quoted(const std::string& text) {
  return "'" + text + "'";
}

double Number(const std::string& flag, const std::string& text, const std::string& what) {
  const std::optional<double> value = ParseNumber(text);
  if (!value) {
    throw UsageError(flag + ": " + Quoted(text) + " is not a finite number (" + what + ")");
  }
  return *value;
}

double PositiveNumber(const std::string& flag, const std::string& text, const std::string& what) {
  const double value = Number(flag, text, what);
  if (value <= 0.0) throw UsageError(flag + ": must be > 0 (" + what + "), got " + text);
  return value;
}

double NonNegativeNumber(const std::string& flag, const std::string& text,
                         const std::string& what) {
  const double value = Number(flag, text, what);
  if (value < 0.0) throw UsageError(flag + ": must be >= 0 (" + what + "), got " + text);
  return value;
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

void AddCommonFlags(CLI::App* command, CommonFlags* flags) {
  command
      ->add_option("--server", flags->server,
                   "the planning server: HOST:PORT, several as HOST:PORT,HOST:PORT (calls are "
                   "balanced over them), or a gRPC target (dns:///HOST:PORT, ipv4:///A:P,B:P, "
                   "unix:PATH)")
      ->type_name("TARGET")
      ->envname("ZERMELO_SERVER")
      ->capture_default_str();
  command
      ->add_option("--timeout", flags->timeout,
                   "give up on the call after this long (\"90s\", \"10min\", \"1h\", or "
                   "seconds); 0 = never. Default: none for plan, departure and load; 30 s "
                   "for forecasts and sample; 10 s for health")
      ->type_name("DURATION");
  command->add_flag("--tls", flags->tls, "connect with TLS");
  command->add_option("--ca", flags->ca_file, "PEM file of the server's CA (with --tls)")
      ->type_name("FILE");
  command->add_option("--cert", flags->cert_file, "PEM client certificate (with --tls and --key)")
      ->type_name("FILE");
  command->add_option("--key", flags->key_file, "PEM private key of --cert")->type_name("FILE");
  command
      ->add_option("--tls-name", flags->tls_name,
                   "expect this name in the server's certificate (for tests)")
      ->type_name("NAME");
  command
      ->add_option("--token-file", flags->token_file,
                   "file holding the bearer token (else env ZERMELO_TOKEN)")
      ->type_name("FILE");
  command
      ->add_option("--request-id", flags->request_id,
                   "send this x-request-id (up to 128 printable ASCII characters) on the calls "
                   "instead of a new random one; errors print it, and the server logs it")
      ->type_name("ID");
  command
      ->add_option("--output", flags->output,
                   "what stdout gets: table (default), json (one document, for scripts) or csv "
                   "(the table's rows: waypoints, forecasts, samples)")
      ->type_name("FORMAT");
  command->add_flag("--json", flags->json, "the same as --output json");
  command->add_flag("--quiet,-q", flags->quiet, "no progress or sample lines on stderr");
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
      ->add_option("--depart", flags->depart,
                   "departure, RFC 3339 UTC (2024-10-29T00:00:00Z) or now (analytic: its own "
                   "time, a number); default: the forecast's first time")
      ->type_name("TIME");
  command
      ->add_option("--speed", flags->speed,
                   "glider speed through the water, m/s (default 0.3; analytic fields 0.5)")
      ->type_name("FLOAT (m/s)");
  command
      ->add_option("--dive-to", flags->dive_to,
                   "bottom of the yo, m below the surface (currents are averaged over the band)")
      ->type_name("FLOAT (m)");
  command->add_option("--climb-to", flags->climb_to, "top of the yo, m below the surface (0)")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--grid-m", flags->grid,
                   "spacing of the planning grid, m (default 2000; analytic fields 0.4)")
      ->type_name("FLOAT (m)");
  command
      ->add_option("--sectors", flags->sectors,
                   "grid connectivity: 1 (8 neighbours), 2 (16) or 3 (32; default)")
      ->check(CLI::Range(1, 3));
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
}

void AddDepartureFlags(CLI::App* command, DepartureFlags* flags) {
  command
      ->add_option("--window", flags->window,
                   "earliest and latest departure BEGIN,END, RFC 3339 UTC (analytic: numbers)")
      ->required()
      ->type_name("BEGIN,END");
  command
      ->add_option("--step", flags->step,
                   "between sampled departures: 1h, 30min, 600 (s); analytic: a number")
      ->required()
      ->type_name("DURATION");
  command
      ->add_option("--sample-grid-m", flags->sample_grid,
                   "grid spacing of the sampling searches, m (coarser is faster; default: "
                   "--grid-m)")
      ->type_name("FLOAT (m)");
}

void AddSampleFlags(CLI::App* command, SampleFlags* flags) {
  command->add_option("--forecast", flags->forecast, "forecast id, as for plan")->type_name("ID");
  command
      ->add_option("--points", flags->points,
                   "LON,LAT[;LON,LAT...] in decimal degrees (analytic: X,Y)")
      ->type_name("LON,LAT[;...]");
  command
      ->add_option("--grid", flags->grid,
                   "WEST,EAST,SOUTH,NORTH,N: an N x N lattice over the box (degrees)")
      ->type_name("W,E,S,N,N");
  command
      ->add_option("--time", flags->time,
                   "RFC 3339 UTC (analytic: a number); default: the forecast's first time")
      ->type_name("TIME");
  command->add_option("--depth", flags->depth, "m below the surface")
      ->capture_default_str()
      ->type_name("FLOAT (m)");
  command->add_option("--interp", flags->interp, "SPACE[,DEPTH[,TIME]], as for plan")
      ->type_name("SCHEMES");
}

void ResolveOutput(CommonFlags* flags) {
  const std::string& output = flags->output;
  if (!output.empty() && output != "table" && output != "json" && output != "csv") {
    throw UsageError("--output: " + Quoted(output) + " is not one of table, json, csv");
  }
  if (flags->json && !output.empty() && output != "json") {
    throw UsageError("--json: contradicts --output " + output + " (--json is --output json)");
  }
  flags->json = flags->json || output == "json";
  flags->csv = output == "csv";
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
  const std::vector<std::string> parts = Split(text, ',');
  if (parts.size() != 2) {
    throw UsageError(flag + ": " + Quoted(text) + " is not " + (analytic ? "X,Y" : "LON,LAT"));
  }
  const double first = Number(flag, parts[0], analytic ? "x" : "longitude, degrees");
  const double second = Number(flag, parts[1], analytic ? "y" : "latitude, degrees");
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
    span.set_field_time(PositiveNumber(flag, text, "the field's own time units"));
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
  const std::vector<std::string> parts = Split(text, ',');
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
  if (flags.goals.empty() && !goals) {
    throw UsageError("--goal: give at least one goal (--goal LON,LAT or --goals-file FILE)");
  }
  if (!flags.depart.empty()) *request.mutable_depart() = ParseTime("--depart", flags.depart, kind);
  if (flags.speed.empty()) {
    request.set_speed_mps(kind == FieldKind::kAnalytic ? 0.5 : 0.3);
  } else {
    request.set_speed_mps(PositiveNumber("--speed", flags.speed, "m/s through the water"));
  }
  if (!flags.dive_to.empty() || !flags.climb_to.empty()) {
    if (kind == FieldKind::kAnalytic) {
      throw UsageError(std::string(flags.dive_to.empty() ? "--climb-to" : "--dive-to") +
                       ": forecast '" + flags.forecast + "' is analytic (2-D): no dive band");
    }
    if (flags.dive_to.empty()) throw UsageError("--dive-to: needed with --climb-to (m)");
    const double dive_m = PositiveNumber("--dive-to", flags.dive_to, "m below the surface");
    const double climb_m = flags.climb_to.empty() ? 0.0
                                                  : NonNegativeNumber("--climb-to", flags.climb_to,
                                                                      "m below the surface");
    if (climb_m >= dive_m) {
      throw UsageError("--climb-to: " + flags.climb_to + " m must be above --dive-to " +
                       flags.dive_to + " m");
    }
    request.mutable_dive()->set_dive_to_m(dive_m);
    request.mutable_dive()->set_climb_to_m(climb_m);
  }
  if (!flags.grid.empty()) {
    request.set_grid_spacing_m(PositiveNumber("--grid-m", flags.grid, "m"));
  } else {
    request.set_grid_spacing_m(kind == FieldKind::kAnalytic ? 0.4 : 2000.0);
  }
  request.set_sectors(flags.sectors);
  request.set_method(MethodFor(flags.method));
  request.set_path(PathFor(flags.path));
  if (flags.refine_waypoints != 0) {
    if (request.path() != v1::PATH_QUALITY_REFINED) {
      throw UsageError("--refine-waypoints: needs --path refine");
    }
    request.set_refine_max_waypoints(flags.refine_waypoints);
  }
  if (!flags.corridor.empty()) {
    request.set_corridor_width_m(PositiveNumber("--corridor-m", flags.corridor, "m"));
  }
  request.set_beyond_forecast(BeyondFor(flags.beyond_forecast));
  *request.mutable_interpolation() = ParseInterpolation("--interp", flags.interp);
  for (const v1::ExportFormat format : RequestedExports(flags.outputs)) request.add_exports(format);
  if (const std::optional<int> list = GotoListNumber(flags.outputs.goto_file)) {
    request.mutable_goto_options()->set_list_number(*list);
  }
  request.set_title(flags.title);
  return request;
}

v1::DepartureWindow BuildDepartureWindow(const DepartureFlags& flags, FieldKind kind) {
  v1::DepartureWindow window;
  const std::vector<std::string> parts = Split(flags.window, ',');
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
    window.set_sample_grid_spacing_m(PositiveNumber("--sample-grid-m", flags.sample_grid, "m"));
  }
  return window;
}

v1::SampleCurrentsRequest BuildSampleRequest(const SampleFlags& flags, FieldKind kind) {
  v1::SampleCurrentsRequest request;
  if (flags.forecast.empty()) throw UsageError(kForecastMissing);
  request.set_forecast_id(flags.forecast);
  if (flags.points.empty() == flags.grid.empty()) {
    throw UsageError("--points: give either --points or --grid");
  }
  if (!flags.points.empty()) {
    const std::vector<std::string> points = Split(flags.points, ';');
    for (std::size_t i = 0; i < points.size(); ++i) {
      *request.add_points() = ParsePosition("--points[" + std::to_string(i) + "]", points[i], kind);
    }
  } else {
    const std::vector<std::string> parts = Split(flags.grid, ',');
    if (parts.size() != 5) {
      throw UsageError("--grid: " + Quoted(flags.grid) + " is not WEST,EAST,SOUTH,NORTH,N");
    }
    const double west = Number("--grid", parts[0], "west");
    const double east = Number("--grid", parts[1], "east");
    const double south = Number("--grid", parts[2], "south");
    const double north = Number("--grid", parts[3], "north");
    const double count = Number("--grid", parts[4], "N points a side");
    if (count < 1.0 || count > 100.0 || count != std::floor(count)) {
      throw UsageError("--grid: N must be a whole number 1..100, got " + parts[4]);
    }
    if (east < west || north < south) {
      throw UsageError("--grid: the box must have WEST <= EAST and SOUTH <= NORTH");
    }
    const auto n = static_cast<int>(count);
    for (int row = 0; row < n; ++row) {
      for (int column = 0; column < n; ++column) {
        const double fx = n == 1 ? 0.5 : column / static_cast<double>(n - 1);
        const double fy = n == 1 ? 0.5 : row / static_cast<double>(n - 1);
        const std::string text = std::to_string(west + fx * (east - west)) + "," +
                                 std::to_string(south + fy * (north - south));
        *request.add_points() = ParsePosition("--grid", text, kind);
      }
    }
  }
  if (!flags.time.empty()) *request.mutable_time() = ParseTime("--time", flags.time, kind);
  request.set_depth_m(NonNegativeNumber("--depth", flags.depth, "m below the surface"));
  *request.mutable_interpolation() = ParseInterpolation("--interp", flags.interp);
  return request;
}

std::optional<double> ParseTimeout(const std::string& text, std::optional<double> default_s) {
  if (text.empty()) return default_s;
  const std::optional<double> seconds = ParseDurationSeconds(text);
  if (!seconds || *seconds < 0.0) {
    throw UsageError("--timeout: " + Quoted(text) + " is not a duration (e.g. 90s, 10min, 0)");
  }
  if (*seconds == 0.0) return std::nullopt;
  return seconds;
}

}  // namespace zermelo::client
