#include "plan/plan_command.h"

#include <array>
#include <exception>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/formats/slocum_goto.h"
#include "core/mission/mission.h"
#include "plan/flag_parsing.h"
#include "plan/forecast_options.h"
#include "plan/forecast_output.h"
#include "plan/mission_flags.h"
#include "plan/mission_output.h"
#include "plan/plan_options.h"
#include "plan/plan_output.h"
#include "plan/plan_run.h"
#include "plan/plan_writers.h"

namespace zermelo::plan {
namespace {

struct CommandLine {
  PlanFlags flags;
  ForecastFlags forecast;
  MissionFlags mission;
  OutputFlags outputs;
  std::vector<std::string> goals;
  bool forecast_mode = false;
  bool json = false;
};

constexpr std::array<std::string_view, 4> kAnalyticOnly = {"--field", "--t0", "--grid",
                                                           "--corridor"};
constexpr std::array<std::string_view, 10> kForecastOnly = {
    "--depart", "--grid-m", "--dive-to",    "--climb-to",   "--interp",
    "--u-var",  "--v-var",  "--corridor-m", "--goals-file", "--beyond-forecast"};

// Prints "zermelo-plan: <message>" as exactly one line.
void PrintError(std::ostream& err, std::string_view message) {
  std::string line(message);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  err << "zermelo-plan: " << line << '\n';
}

void AddOptions(CLI::App& app, CommandLine& cli, std::string& speed, std::string& tolerance,
                std::string& timeout_s) {
  PlanFlags& f = cli.flags;
  app.add_option("--field", f.field, "jet, uniform:U,V or shear:U0,S")
      ->type_name("SPEC")
      ->capture_default_str();
  app.add_option("--start", f.start, "start X,Y in the field's frame, or LON,LAT with --forecast")
      ->type_name("X,Y")
      ->required();
  app.add_option("--goal", cli.goals,
                 "goal X,Y, or LON,LAT with --forecast; repeat it for a mission of several legs")
      ->type_name("X,Y");
  app.add_option("--t0", f.t0, "departure time")->type_name("FLOAT")->capture_default_str();
  app.add_option("--grid", f.grid, "grid spacing")->type_name("FLOAT")->capture_default_str();
  app.add_option("--sectors", f.sectors, "grid connectivity, 1..8")
      ->type_name("INT")
      ->capture_default_str();
  app.add_option("--method", f.method, "tve, itve, atve, ztve or zatve")
      ->type_name("NAME")
      ->capture_default_str();
  app.add_option("--speed", speed, "speed through the water (default 0.5; m/s with --forecast)")
      ->type_name("FLOAT");
  app.add_option("--tolerance", tolerance, "edge integration relative tolerance (default 1e-5)")
      ->type_name("FLOAT");
  app.add_option("--timeout-s", timeout_s, "wall-clock budget of the search in seconds")
      ->type_name("FLOAT (s)");
  app.add_flag("--json", cli.json, "print one JSON object");
}

// Smoothing, refinement, corridor, departure window, and the files to write.
void AddMissionOptions(CLI::App& app, MissionFlags& m, OutputFlags& o) {
  app.add_flag("--smooth", m.smooth, "smooth the graph path into legs a glider flies (paper 4)");
  app.add_flag("--refine", m.refine,
               "smooth, then refine toward the optimal-control optimum (straight legs)");
  app.add_option("--refine-waypoints", m.refine_waypoints,
                 "with --refine: at most this many waypoints per leg, 2..256 (default 16)")
      ->type_name("INT");
  app.add_option("--corridor", m.corridor, "corridor search: half-width in the field's units")
      ->type_name("FLOAT");
  app.add_option("--corridor-m", m.corridor, "corridor search: half-width in metres")
      ->type_name("FLOAT (m)");
  app.add_option("--depart-window", m.depart_window,
                 "search the best departure in A,B (RFC 3339 with --forecast)")
      ->type_name("A,B");
  app.add_option("--depart-step", m.depart_step,
                 "spacing of the sampled departures (with --forecast: seconds, 30min, 1h)")
      ->type_name("DURATION");
  app.add_option("--goals-file", m.goals_file, "the goals: a Slocum goto_lNN.ma file's waypoints")
      ->type_name("FILE");
  app.add_option("--beyond-forecast", m.beyond_forecast,
                 "fail (default) or hold-last: hold the last step past the forecast's end")
      ->type_name("WHAT");
  app.add_option("--write-goto", o.goto_file, "write Slocum goto_lNN.ma file(s)")
      ->type_name("FILE");
  app.add_option("--geojson", o.geojson, "write the plan as GeoJSON")->type_name("FILE");
  app.add_option("--kml", o.kml, "write the plan as KML")->type_name("FILE");
  app.add_option("--gpx", o.gpx, "write the plan as a GPX route")->type_name("FILE");
  app.add_option("--csv", o.csv, "write the waypoints as CSV")->type_name("FILE");
  app.add_option("--targets", o.targets, "write a Seaglider targets file")->type_name("FILE");
  app.add_option("--svg", o.svg, "draw the plan over the currents as an SVG map")
      ->type_name("FILE");
}

void AddForecastOptions(CLI::App& app, ForecastFlags& f, std::string& depart, std::string& dive_to,
                        std::string& climb_to, std::string& u_var, std::string& v_var) {
  app.add_option("--forecast", f.forecast, "netCDF forecast file (then --start/--goal are LON,LAT)")
      ->type_name("FILE");
  app.add_option("--depart", depart, "departure time, RFC 3339 (default: the forecast's start)")
      ->type_name("TIME");
  app.add_option("--grid-m", f.grid_m, "graph spacing in metres")
      ->type_name("FLOAT (m)")
      ->capture_default_str();
  app.add_option("--dive-to", dive_to, "deepest depth of the yo in metres (default: surface)")
      ->type_name("FLOAT (m)");
  app.add_option("--climb-to", climb_to, "shallowest depth of the yo in metres (default 0)")
      ->type_name("FLOAT (m)");
  app.add_option("--interp", f.interpolation,
                 "SPACE,DEPTH,TIME: nearest|bilinear|bicubic, nearest|linear|cubic|akima x2")
      ->type_name("S,D,T")
      ->capture_default_str();
  app.add_option("--u-var", u_var, "eastward velocity variable, for files that name nothing")
      ->type_name("NAME");
  app.add_option("--v-var", v_var, "northward velocity variable")->type_name("NAME");
}

// The first flag given that belongs to the other mode, if any.
std::optional<std::string_view> WrongModeFlag(const CLI::App& app, bool forecast_mode) {
  if (forecast_mode) {
    for (std::string_view flag : kAnalyticOnly) {
      if (app.count(std::string(flag)) > 0) return flag;
    }
    return std::nullopt;
  }
  for (std::string_view flag : kForecastOnly) {
    if (app.count(std::string(flag)) > 0) return flag;
  }
  return std::nullopt;
}

// plan/plan_run.h's codes, as --help lists them for scripts.
constexpr const char* kExitCodesFooter = R"(Exit codes:
  0  reached: every stage asked for ran to its end
  1  internal error
  2  bad arguments (one line on stderr naming the flag)
  3  unreachable: no route (the plan is printed without waypoints, with the reason)
  4  stopped by --timeout-s before any route was found
  6  approximate: --timeout-s fired during smoothing, refinement or the departure search; the
     route found until then is printed and written (flyable, reaching every goal))";

// The command line, or the exit code when parsing ends the run (--help, a CLI11 error).
std::optional<CommandLine> ParseCommandLine(const std::vector<std::string>& args, std::ostream& out,
                                            std::ostream& err, int& exit_code) {
  CLI::App app(
      "zermelo-plan: a time-optimal glider route over an analytic current field or a forecast",
      "zermelo-plan");
  app.footer(kExitCodesFooter);
  app.set_version_flag("--version", "zermelo-plan " ZERMELO_VERSION);
  CommandLine cli;
  std::string speed;
  std::string tolerance;
  std::string timeout_s;
  std::string depart;
  std::string dive_to;
  std::string climb_to;
  std::string u_var;
  std::string v_var;
  AddOptions(app, cli, speed, tolerance, timeout_s);
  AddForecastOptions(app, cli.forecast, depart, dive_to, climb_to, u_var, v_var);
  AddMissionOptions(app, cli.mission, cli.outputs);
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 pops from the back
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      exit_code = app.exit(e, out, err);  // --help: the usage text on `out`
    } else {
      PrintError(err, e.what());
      exit_code = kExitBadArguments;
    }
    return std::nullopt;
  }
  cli.forecast_mode = app.count("--forecast") > 0;
  if (const auto wrong = WrongModeFlag(app, cli.forecast_mode)) {
    PrintError(err, std::string(*wrong) +
                        (cli.forecast_mode ? ": not used with --forecast" : ": needs --forecast"));
    exit_code = kExitBadArguments;
    return std::nullopt;
  }
  if (cli.goals.empty() && !cli.mission.goals_file) {
    PrintError(err, "--goal is required (or --goals-file with --forecast)");
    exit_code = kExitBadArguments;
    return std::nullopt;
  }
  if (!cli.goals.empty() && cli.mission.goals_file) {
    PrintError(err, "--goal: not used with --goals-file");
    exit_code = kExitBadArguments;
    return std::nullopt;
  }
  if (!cli.goals.empty()) {
    cli.flags.goal = cli.goals.front();
    cli.mission.extra_goals.assign(cli.goals.begin() + 1, cli.goals.end());
  }
  if (app.count("--speed") > 0) cli.flags.speed = speed;
  if (app.count("--tolerance") > 0) cli.flags.tolerance = tolerance;
  if (app.count("--timeout-s") > 0) cli.flags.timeout_s = timeout_s;
  ForecastFlags& f = cli.forecast;
  f.start = cli.flags.start;
  f.goal = cli.flags.goal;
  f.sectors = cli.flags.sectors;
  f.method = cli.flags.method;
  f.tolerance = cli.flags.tolerance;
  f.timeout_s = cli.flags.timeout_s;
  if (app.count("--speed") > 0) f.speed = speed;
  if (app.count("--depart") > 0) f.depart = depart;
  if (app.count("--dive-to") > 0) f.dive_to = dive_to;
  if (app.count("--climb-to") > 0) f.climb_to = climb_to;
  if (app.count("--u-var") > 0) f.u_variable = u_var;
  if (app.count("--v-var") > 0) f.v_variable = v_var;
  return cli;
}

// Writes the requested files, then prints the plan (JSON with the files written, or the table).
int Finish(const core::MissionResult& result, const CommandLine& cli, nlohmann::ordered_json json,
           std::ostream& out, std::ostream& err) {
  std::vector<std::string> written;
  if (WantsOutputs(cli.outputs) && result.outcome != core::MissionOutcome::kUnreachable) {
    core::Result<std::vector<std::string>> files = WriteOutputs(cli.outputs, result);
    if (!files.ok()) {
      PrintError(err, files.status().message());
      return kExitBadArguments;
    }
    written = std::move(files).value();
  }
  if (cli.json) {
    json["files"] = written;
    out << json.dump() << '\n';
  } else {
    WriteMissionTable(out, result);
    for (const std::string& path : written) out << "wrote " << path << '\n';
  }
  return ExitCodeFor(result.outcome);
}

// --goals-file: the goals are the file's waypoints, the first standing in for --goal.
core::Status ReadGoalsFile(CommandLine& cli) {
  if (!cli.mission.goals_file) return core::OkStatus();
  const core::Result<core::GotoList> list = core::ReadGotoList(*cli.mission.goals_file);
  if (!list.ok()) return FlagError("--goals-file", list.status().message());
  if (list->waypoints.empty()) return FlagError("--goals-file", "the file has no waypoints");
  std::vector<std::string> goals;
  for (const core::LonLat& p : list->waypoints) {
    goals.push_back(FormatNumber(p.lon_deg) + "," + FormatNumber(p.lat_deg));
  }
  cli.forecast.goal = goals.front();
  cli.mission.extra_goals.assign(goals.begin() + 1, goals.end());
  return core::OkStatus();
}

// Errors in the user's input (flags, the file) exit 2; a file that cannot be read as asked is the
// user's input too.
int ForecastMain(CommandLine& cli, std::ostream& out, std::ostream& err) {
  if (core::Status s = ReadGoalsFile(cli); !s.ok()) {
    PrintError(err, s.message());
    return kExitBadArguments;
  }
  const core::Result<ForecastSetup> setup = BuildForecastSetup(cli.forecast);
  if (!setup.ok()) {
    PrintError(err, setup.status().message());
    return setup.status().code() == core::StatusCode::kInternal ? kExitError : kExitBadArguments;
  }
  const core::Result<core::MissionRequest> request = BuildMissionRequest(*setup, cli.mission);
  if (!request.ok()) {
    PrintError(err, request.status().message());
    return kExitBadArguments;
  }
  const core::Result<core::MissionResult> result = RunMission(*request, setup->timeout_s);
  if (!result.ok()) {
    PrintError(err, NameFlag(result.status(), true, cli.mission.goals_file.has_value()).message());
    return ExitCodeFor(result.status());
  }
  return Finish(*result, cli, ForecastPlanToJson(*setup, *request, *result), out, err);
}

int AnalyticMain(const CommandLine& cli, std::ostream& out, std::ostream& err) {
  const core::Result<PlanSetup> setup = BuildPlanSetup(cli.flags);
  if (!setup.ok()) {
    PrintError(err, setup.status().message());
    return kExitBadArguments;
  }
  const core::Result<core::MissionRequest> request = BuildMissionRequest(*setup, cli.mission);
  if (!request.ok()) {
    PrintError(err, request.status().message());
    return kExitBadArguments;
  }
  const core::Result<core::MissionResult> result = RunMission(*request, setup->timeout_s);
  if (!result.ok()) {
    PrintError(err, NameFlag(result.status(), false, false).message());
    return ExitCodeFor(result.status());
  }
  return Finish(*result, cli, PlanToJson(*setup, *request, *result), out, err);
}

}  // namespace

int RunPlanCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    int exit_code = 0;
    std::optional<CommandLine> cli = ParseCommandLine(args, out, err, exit_code);
    if (!cli) return exit_code;
    if (cli->forecast_mode) return ForecastMain(*cli, out, err);
    return AnalyticMain(*cli, out, err);
  } catch (const std::exception& e) {
    PrintError(err, std::string("internal error: ") + e.what());
    return kExitError;
  }
}

}  // namespace zermelo::plan
