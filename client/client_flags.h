// The flags of `zermelo` (CLI11) and the requests they become. Parsing a flag's text is the
// client's job so that bad input is refused before any call, with the flag named: every Build*
// function throws UsageError ("--start: latitude 95 is outside -90..90").
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "zermelo/v1/forecast.pb.h"
#include "zermelo/v1/mission.pb.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::client {

inline constexpr const char* kDefaultServer = "127.0.0.1:50051";
// A file flag's value that means standard input (--goals-file) or output (-o and the others).
inline constexpr const char* kStandardStream = "-";

// Flags every subcommand takes.
struct CommonFlags {
  std::string server = kDefaultServer;  // client/server_target.h; env ZERMELO_SERVER
  std::string timeout;                  // the call's deadline (a duration); empty = the default
  bool tls = false;
  std::string ca_file;
  std::string cert_file;
  std::string key_file;
  std::string tls_name;
  std::string token_file;  // else env ZERMELO_TOKEN
  std::string request_id;  // x-request-id of the calls; empty: a new one per command
  std::string output;      // --output table|json|csv; ResolveOutput sets json and csv from it
  bool json = false;       // --json, the alias of --output json
  bool csv = false;
  bool quiet = false;
};

// Where the plan's files go; each set flag asks the server for that export.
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
  std::string climb_to;  // m, positive down
  std::string grid;      // m; empty: 2000 (analytic: 0.4)
  int sectors = 0;
  std::string method;
  std::string path;
  int refine_waypoints = 0;  // --path refine: the cap per leg; 0 = the server's 16
  std::string corridor;      // m
  std::string beyond_forecast;
  std::string interp;  // SPACE[,DEPTH[,TIME]]
  std::string title;
  std::vector<std::string> keep_out;  // GeoJSON files of keep-out zones, read client-side
  OutputFlags outputs;
};

struct DepartureFlags {
  std::string window;       // BEGIN,END
  std::string step;         // a duration (analytic: a number)
  std::string sample_grid;  // m
};

struct SampleFlags {
  std::string forecast;  // required: no forecast is assumed
  std::string points;    // LON,LAT[;LON,LAT...]
  std::string grid;      // WEST,EAST,SOUTH,NORTH,N
  std::string time;
  std::string depth = "0";
  std::string interp;
};

// What the client knows of the forecast a request names: positions and times are `geo`/`utc`
// for gridded forecasts, `frame`/`field_time` for analytic ones. kUnknown (before ListForecasts)
// accepts either form, so that malformed text is refused before any call.
enum class FieldKind { kGridded, kAnalytic, kUnknown };

void AddCommonFlags(CLI::App* command, CommonFlags* flags);
// Checks --output against --json and sets flags->json and flags->csv; UsageError naming the flag.
void ResolveOutput(CommonFlags* flags);
void AddPlanFlags(CLI::App* command, PlanFlags* flags);
void AddDepartureFlags(CLI::App* command, DepartureFlags* flags);
void AddSampleFlags(CLI::App* command, SampleFlags* flags);

// The text of --goals-file (empty flag: nullopt; "-": `standard_input`, named "stdin"); UsageError
// if it cannot be read.
std::optional<zermelo::v1::GotoText> ReadGoalsFile(const std::string& path,
                                                   std::istream& standard_input);

// A keep-out file's text as the server limits it (core/zones/keep_out_zone.h), bytes.
inline constexpr std::size_t kMaxKeepOutFileBytes = std::size_t{1} << 20;

// The text of a --keep-out GeoJSON file, named by its base name; UsageError naming the flag
// when it cannot be read or is larger than kMaxKeepOutFileBytes. The server parses it.
zermelo::v1::KeepOutZone ReadKeepOutFile(const std::string& path);

// "LON,LAT" (or "X,Y") into a Position: decimal degrees or DDMM (client/position_text.h), whose
// ranges are checked for kGridded; DDMM is geographic for kUnknown too.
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

zermelo::v1::SampleCurrentsRequest BuildSampleRequest(const SampleFlags& flags, FieldKind kind);

// The call's deadline in seconds from --timeout; nullopt for none (flag "0" or unset with
// `default_s` nullopt).
std::optional<double> ParseTimeout(const std::string& text, std::optional<double> default_s);

}  // namespace zermelo::client
