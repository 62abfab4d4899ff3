// The flags of `zermelo` (CLI11) and the requests they become: the connection flags and
// `sample`'s here, the mission flags from mission_cli/mission_flags.h. Parsing a flag's text is the
// client's job so that bad input is refused before any call, with the flag named: every Build*
// function throws UsageError ("--start: latitude 95 is outside -90..90").
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mission_cli/mission_flags.h"
#include "zermelo/v1/forecast.pb.h"
#include "zermelo/v1/mission.pb.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::client {

inline constexpr const char* kDefaultServer = "127.0.0.1:50051";
// The mission flags (plan, departure) are mission_cli's, shared with zermelo-plan.
using mission_cli::AddDepartureFlags;
using mission_cli::AddPlanFlags;
using mission_cli::BuildDepartureWindow;
using mission_cli::BuildMissionRequest;
using mission_cli::DepartureFlags;
using mission_cli::FieldKind;
using mission_cli::kMaxKeepOutFileBytes;
using mission_cli::kStandardStream;
using mission_cli::OutputFlags;
using mission_cli::ParseInterpolation;
using mission_cli::ParsePosition;
using mission_cli::ParseTime;
using mission_cli::ParseTimeSpan;
using mission_cli::PlanFlags;
using mission_cli::ReadGoalsFile;
using mission_cli::ReadKeepOutFile;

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

struct SampleFlags {
  std::string forecast;  // required: no forecast is assumed
  std::string points;    // LON,LAT[;LON,LAT...]
  std::string grid;      // WEST,EAST,SOUTH,NORTH,N
  std::string time;
  std::string depth = "0";
  std::string interp;
};

void AddCommonFlags(CLI::App* command, CommonFlags* flags);
// --output, --json and --quiet alone (AddCommonFlags adds them too): zermelo-plan's, as the
// client's.
void AddOutputFlags(CLI::App* command, CommonFlags* flags);
// Checks --output against --json and sets flags->json and flags->csv; UsageError naming the flag.
void ResolveOutput(CommonFlags* flags);
void AddSampleFlags(CLI::App* command, SampleFlags* flags);

zermelo::v1::SampleCurrentsRequest BuildSampleRequest(const SampleFlags& flags, FieldKind kind);

// The call's deadline in seconds from --timeout; nullopt for none (flag "0" or unset with
// `default_s` nullopt).
std::optional<double> ParseTimeout(const std::string& text, std::optional<double> default_s);

}  // namespace zermelo::client
