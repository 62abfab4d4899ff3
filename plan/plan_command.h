// One zermelo-plan run: the mission as `zermelo plan` (or, with --window, `zermelo departure`)
// describes it, with the same flags (mission_cli/mission_flags.h), planned in-process on a local
// forecast file or the analytic jet (plan/local_planner.h), printed and written as the client
// prints and writes a server's plan (client/plan_table.h, client/output_files.h).
//
// Returns the exit code (plan/exit_codes.h): 0 reached, 1 internal error, 2 bad arguments (one
// line on `err`, nothing on `out`), 3 unreachable (the plan printed, without waypoints), 4 stopped
// by --timeout before any route was found (one line on `err`), 6 approximate: stopped by
// --timeout later, the route found until then printed and written. Never throws.
#pragma once

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "zermelo/v1/planner.pb.h"

namespace zermelo::plan {

// `args` are the arguments after the program's name; `in` is --goals-file -'s standard input.
// The progress line goes to `err` (redrawn when `err_is_terminal`) unless --quiet or --json.
int RunPlanCommand(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                   std::ostream& err, bool err_is_terminal);

// What `args` ask RunPlanCommand to plan, read as it reads them but before any forecast is opened:
// the mission, and with --window the window (unset otherwise); or, for arguments it refuses with
// exit code 2 at that point, the one line it prints, without "zermelo-plan: " and the newline.
// --help and --version are not arguments to plan: an error.
struct PlanArguments {
  zermelo::v1::OptimizeDepartureRequest request;
  std::string error;  // empty: `request` is what is planned
};
PlanArguments ParsePlanArguments(const std::vector<std::string>& args, std::istream& in);

}  // namespace zermelo::plan
