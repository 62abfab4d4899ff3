// The exit codes of both CLIs, `zermelo` and zermelo-plan, in one table: scripts rely on these
// numbers and both --help texts list them. zermelo-plan plans in its own process, so 3 is the
// client's alone; every other code means the same in both.
//
//   0  success: the plan reached every goal (health: SERVING)
//   1  anything else: an internal error, a file that cannot be written
//   2  bad input: a flag error, or the mission refused (INVALID_ARGUMENT, OUT_OF_RANGE, NOT_FOUND,
//      FAILED_PRECONDITION, ALREADY_EXISTS)
//   3  server unavailable: UNAVAILABLE (cannot connect, shutting down)
//   4  no feasible route: the plan's outcome is OUTCOME_UNREACHABLE (health: not serving)
//   5  refused or stopped: busy (RESOURCE_EXHAUSTED: retry later), the deadline or a cancel before
//      any route (DEADLINE_EXCEEDED, CANCELLED), ABORTED, UNAUTHENTICATED, PERMISSION_DENIED
//   6  approximate: OUTCOME_APPROXIMATE, the deadline fired after a route existed; the plan shown
//      and the files written are that route (flyable, reaching every goal)
#pragma once

#include "zermelo/v1/mission.pb.h"

namespace zermelo::mission_cli {

enum class ExitCode : int {
  kOk = 0,
  kOther = 1,
  kBadInput = 2,
  kUnavailable = 3,
  kUnreachable = 4,
  kRefused = 5,
  kApproximate = 6,
};

constexpr int Code(ExitCode code) {
  return static_cast<int>(code);
}

// The table as both --help texts end.
inline constexpr const char* kExitCodesHelp = R"(Exit codes:
  0  success: the plan reached every goal (health: SERVING)
  1  anything else (an internal error, a file that cannot be written)
  2  bad input: a flag error, or the mission refused (INVALID_ARGUMENT, OUT_OF_RANGE, NOT_FOUND,
     FAILED_PRECONDITION), one line on stderr naming the flag or the mission's field
  3  server unavailable (UNAVAILABLE, cannot connect; zermelo only)
  4  no feasible route (the plan is UNREACHABLE: printed without waypoints, with the reason);
     health: not serving
  5  refused or stopped before any route: the deadline (--timeout, DEADLINE_EXCEEDED), CANCELLED,
     busy (RESOURCE_EXHAUSTED: retry), UNAUTHENTICATED, PERMISSION_DENIED
  6  approximate: the deadline fired during smoothing, refinement or the departure search; the
     plan shown and the files written are the route found until then (flyable, every goal))";

// The exit code of a plan that came back: 0 reached, 6 approximate, 4 unreachable; 1 for an
// outcome this build does not know.
ExitCode ExitCodeFor(v1::Outcome outcome);

}  // namespace zermelo::mission_cli
