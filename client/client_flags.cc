#include "client/client_flags.h"

#include <cmath>
#include <utility>

#include "client/time_text.h"
#include "mission_cli/usage_error.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

using mission_cli::FlagNumber;
using mission_cli::kForecastMissing;
using mission_cli::NonNegativeFlagNumber;
using mission_cli::Quoted;
using mission_cli::SplitText;
using mission_cli::UsageError;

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
  AddOutputFlags(command, flags);
}

void AddOutputFlags(CLI::App* command, CommonFlags* flags) {
  command
      ->add_option("--output", flags->output,
                   "what stdout gets: table (default), json (one document, for scripts) or csv "
                   "(the table's rows: waypoints, forecasts, samples)")
      ->type_name("FORMAT");
  command->add_flag("--json", flags->json, "the same as --output json");
  command->add_flag("--quiet,-q", flags->quiet, "no progress or sample lines on stderr");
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

v1::SampleCurrentsRequest BuildSampleRequest(const SampleFlags& flags, FieldKind kind) {
  v1::SampleCurrentsRequest request;
  if (flags.forecast.empty()) throw UsageError(kForecastMissing);
  request.set_forecast_id(flags.forecast);
  if (flags.points.empty() == flags.grid.empty()) {
    throw UsageError("--points: give either --points or --grid");
  }
  if (!flags.points.empty()) {
    const std::vector<std::string> points = SplitText(flags.points, ';');
    for (std::size_t i = 0; i < points.size(); ++i) {
      *request.add_points() = ParsePosition("--points[" + std::to_string(i) + "]", points[i], kind);
    }
  } else {
    const std::vector<std::string> parts = SplitText(flags.grid, ',');
    if (parts.size() != 5) {
      throw UsageError("--grid: " + Quoted(flags.grid) + " is not WEST,EAST,SOUTH,NORTH,N");
    }
    const double west = FlagNumber("--grid", parts[0], "west");
    const double east = FlagNumber("--grid", parts[1], "east");
    const double south = FlagNumber("--grid", parts[2], "south");
    const double north = FlagNumber("--grid", parts[3], "north");
    const double count = FlagNumber("--grid", parts[4], "N points a side");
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
  request.set_depth_m(NonNegativeFlagNumber("--depth", flags.depth, "m below the surface"));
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
