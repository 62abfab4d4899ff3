// The flags that describe a mission (CLI11) and the zermelo.v1 messages they become: one
// vocabulary for `zermelo plan` / `zermelo departure` and zermelo-plan. Parsing a flag's text
// happens here so that bad input is refused before any work, with the flag named: every Build*
// and Parse* function throws UsageError ("--start: latitude 95 is outside -90..90"). Protobuf
// messages only: no gRPC, no core.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mission_cli/spread_flags.h"
#include "zermelo/v1/mission.pb.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::mission_cli {

// A file flag's value that means standard input (--goals-file) or output (-o and the others).
inline constexpr const char* kStandardStream = "-";

// No forecast is assumed: a LON,LAT start would be read in the jet's frame, or a gridded forecast
// guessed.
inline constexpr const char* kForecastMissing =
    "--forecast: required: name the forecast to plan over (`zermelo forecasts` lists them; jet "
    "is the analytic benchmark)";

// Where the plan's files go; each set flag asks for that export.
struct OutputFlags {
  std::string goto_file;  // -o FILE.ma
  std::string geojson;
  std::string kml;
  std::string gpx;
  std::string csv;
  std::string targets;
  std::string svg;
};

struct PlanFlags {
  std::string forecast;            // required: no forecast is assumed
  std::string start;               // LON,LAT (analytic: X,Y)
  std::vector<std::string> goals;  // each LON,LAT, in order
  std::string goals_file;          // a Slocum goto_lNN.ma, visited after the goals
  std::string depart;              // RFC 3339 (analytic: a number)
  std::string speed;    // m/s through the water; empty: 0.3 (analytic fields: 0.5, DESIGN.md's jet)
  std::string dive_to;  // m, positive down
  std::string climb_to;      // m, positive down
  std::string floor_margin;  // m above a sea floor the bathymetry shows; empty: the server's 5
  std::string grid;          // m; empty: 2000 (analytic: 0.4)
  int sectors = 0;
  std::string tolerance;  // relative, of each edge's integration; empty: the server's 1e-5
  std::string method;
  std::string path;
  int refine_waypoints = 0;  // --path refine: the cap per leg; 0 = the server's 16
  std::string corridor;      // m
  std::string beyond_forecast;
  std::string interp;  // SPACE[,DEPTH[,TIME]]
  std::string title;
  std::vector<std::string> keep_out;  // GeoJSON files of keep-out zones, read client-side
  std::string min_depth;              // m; empty: any depth
  std::string bathymetry;             // the server's id, or zermelo-plan's path; empty: none
  std::string coast_margin;           // m; empty: up to the coastline
  OutputFlags outputs;
  SpreadFlags spread;  // --eta-spread and its model (mission_cli/spread_flags.h)
};

struct DepartureFlags {
  std::string window;       // BEGIN,END
  std::string step;         // a duration (analytic: a number)
  std::string sample_grid;  // m
};

// What is known of the forecast a request names: positions and times are `geo`/`utc` for gridded
// forecasts, `frame`/`field_time` for analytic ones. kUnknown (the client before ListForecasts)
// accepts either form, so that malformed text is refused before any call.
enum class FieldKind { kGridded, kAnalytic, kUnknown };

void AddPlanFlags(CLI::App* command, PlanFlags* flags);
// `zermelo departure` requires --window and --step; zermelo-plan searches departures when --window
// is given (then --step is required, and --step or --sample-grid-m alone is an error).
enum class WindowFlag { kRequired, kOptional };
void AddDepartureFlags(CLI::App* command, DepartureFlags* flags,
                       WindowFlag window = WindowFlag::kRequired);

// One set output flag: the export it asks for, its name and its path.
struct ExportTarget {
  zermelo::v1::ExportFormat format;
  std::string flag;
  std::string path;
};
// One per set output flag, in a fixed order (goto, GeoJSON, KML, GPX, CSV, targets, SVG).
std::vector<ExportTarget> ExportTargets(const OutputFlags& outputs);
std::vector<zermelo::v1::ExportFormat> RequestedExports(const OutputFlags& outputs);

// The text of --goals-file (empty flag: nullopt; "-": `standard_input`, named "stdin"); UsageError
// if it cannot be read.
std::optional<zermelo::v1::GotoText> ReadGoalsFile(const std::string& path,
                                                   std::istream& standard_input);

// A keep-out file's text as the server limits it (core/zones/keep_out_zone.h), bytes.
inline constexpr std::size_t kMaxKeepOutFileBytes = std::size_t{1} << 20;

// The text of a --keep-out GeoJSON file, named by its base name; UsageError naming the flag
// when it cannot be read or is larger than kMaxKeepOutFileBytes. The server parses it.
zermelo::v1::KeepOutZone ReadKeepOutFile(const std::string& path);

// "LON,LAT" (or "X,Y") into a Position: decimal degrees or DDMM (mission_cli/position_text.h),
// whose ranges are checked for kGridded; DDMM is geographic for kUnknown too.
zermelo::v1::Position ParsePosition(const std::string& flag, const std::string& text,
                                    FieldKind kind);

// RFC 3339 or "now" (gridded), or a plain number (analytic).
zermelo::v1::Time ParseTime(const std::string& flag, const std::string& text, FieldKind kind);

// A duration ("1h", "30min", "600") or, for analytic fields, a plain number; > 0.
zermelo::v1::TimeSpan ParseTimeSpan(const std::string& flag, const std::string& text,
                                    FieldKind kind);

zermelo::v1::Interpolation ParseInterpolation(const std::string& flag, const std::string& text);

zermelo::v1::MissionRequest BuildMissionRequest(const PlanFlags& flags, FieldKind kind,
                                                const std::optional<zermelo::v1::GotoText>& goals);

zermelo::v1::DepartureWindow BuildDepartureWindow(const DepartureFlags& flags, FieldKind kind);

// Small pieces of flag text the other commands' flags share.
std::vector<std::string> SplitText(const std::string& text, char separator);
std::string Quoted(const std::string& text);  // 'text'
// A finite number (UsageError naming `flag` and `what` otherwise); > 0; >= 0.
double FlagNumber(const std::string& flag, const std::string& text, const std::string& what);
double PositiveFlagNumber(const std::string& flag, const std::string& text,
                          const std::string& what);
double NonNegativeFlagNumber(const std::string& flag, const std::string& text,
                             const std::string& what);

}  // namespace zermelo::mission_cli
