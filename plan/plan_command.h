// One zermelo-plan run: parse the arguments, plan the mission through core's mission API
// (core/mission/mission.h), print the plan to `out` and write the files asked for.
// Two modes: an analytic field (--field, X,Y in its frame) or a forecast file (--forecast,
// LON,LAT and RFC 3339 times); each rejects the other's flags.
//
// Returns the exit code (plan/plan_run.h): 0 reached, 1 internal error, 2 bad arguments (one
// line on `err`, nothing on `out`), 3 unreachable (the plan printed, without waypoints), 4 stopped
// by --timeout-s before any route was found (one line on `err`), 6 approximate: stopped by
// --timeout-s later, the route found until then printed and written. Never throws.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace zermelo::plan {

// `args` are the arguments after the program's name.
int RunPlanCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace zermelo::plan
