// zermelo-plan: the offline plan command. Parses flags, runs one search, prints the plan.
//
// Exit codes (plan/plan_run.h): 0 reached, 1 internal error, 2 bad arguments (one line on
// stderr, nothing on stdout), 3 unreachable, 4 stopped by --timeout-s. With 3 and 4 the plan is
// still printed, without waypoints.
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "core/search/search.h"
#include "plan/plan_options.h"
#include "plan/plan_output.h"
#include "plan/plan_run.h"

namespace zermelo::plan {
namespace {

struct CommandLine {
  PlanFlags flags;
  bool json = false;
};

// Prints "zermelo-plan: <message>" as exactly one line on stderr.
void PrintError(std::string_view message) {
  std::string line(message);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << "zermelo-plan: " << line << '\n';
}

void AddOptions(CLI::App& app, CommandLine& cli, std::string& speed, std::string& tolerance,
                std::string& timeout_s) {
  PlanFlags& f = cli.flags;
  app.add_option("--field", f.field, "jet, uniform:U,V or shear:U0,S")
      ->type_name("SPEC")
      ->capture_default_str();
  app.add_option("--start", f.start, "start X,Y in the field's frame")
      ->type_name("X,Y")
      ->required();
  app.add_option("--goal", f.goal, "goal X,Y in the field's frame")->type_name("X,Y")->required();
  app.add_option("--t0", f.t0, "departure time")->type_name("NUM")->capture_default_str();
  app.add_option("--grid", f.grid, "grid spacing")->type_name("NUM")->capture_default_str();
  app.add_option("--sectors", f.sectors, "grid connectivity, 1..8")
      ->type_name("INT")
      ->capture_default_str();
  app.add_option("--method", f.method, "tve, itve, atve, ztve or zatve")
      ->type_name("NAME")
      ->capture_default_str();
  app.add_option("--speed", speed, "speed through the water (default 0.5)")->type_name("NUM");
  app.add_option("--tolerance", tolerance, "edge integration relative tolerance (default 1e-5)")
      ->type_name("NUM");
  app.add_option("--timeout-s", timeout_s, "wall-clock budget of the search in seconds")
      ->type_name("NUM");
  app.add_flag("--json", cli.json, "print one JSON object");
}

// The command line, or the exit code when parsing ends the run (--help, a CLI11 error).
std::optional<CommandLine> ParseCommandLine(int argc, char** argv, int& exit_code) {
  CLI::App app("zermelo-plan: a time-optimal glider route over an analytic current field",
               "zermelo-plan");
  CommandLine cli;
  std::string speed;
  std::string tolerance;
  std::string timeout_s;
  AddOptions(app, cli, speed, tolerance, timeout_s);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      exit_code = app.exit(e);  // --help: the usage text on stdout
    } else {
      PrintError(e.what());
      exit_code = kExitBadArguments;
    }
    return std::nullopt;
  }
  if (app.count("--speed") > 0) cli.flags.speed = speed;
  if (app.count("--tolerance") > 0) cli.flags.tolerance = tolerance;
  if (app.count("--timeout-s") > 0) cli.flags.timeout_s = timeout_s;
  return cli;
}

int PrintPlan(const PlanSetup& setup, const core::SearchResult& result, bool json) {
  if (json) {
    std::cout << PlanToJson(setup, result).dump() << '\n';
  } else {
    WritePlanTable(std::cout, result);
  }
  return ExitCodeFor(result.outcome);
}

int Main(int argc, char** argv) {
  int exit_code = 0;
  const std::optional<CommandLine> cli = ParseCommandLine(argc, argv, exit_code);
  if (!cli) return exit_code;
  const core::Result<PlanSetup> setup = BuildPlanSetup(cli->flags);
  if (!setup.ok()) {
    PrintError(setup.status().message());
    return kExitBadArguments;
  }
  const core::Result<core::SearchResult> result = RunPlan(*setup);
  if (!result.ok()) {
    PrintError(result.status().message());
    return ExitCodeFor(result.status());
  }
  return PrintPlan(*setup, *result, cli->json);
}

}  // namespace
}  // namespace zermelo::plan

int main(int argc, char** argv) {
  try {
    return zermelo::plan::Main(argc, argv);
  } catch (const std::exception& e) {
    zermelo::plan::PrintError(std::string("internal error: ") + e.what());
    return zermelo::plan::kExitError;
  }
}
