// zermelo-plan's exit codes, and the code of a plan that came back or of an error. Scripts and the
// batch result files (plan/plan_batch.h) rely on these numbers; --help lists them.
#pragma once

#include "core/common/status.h"
#include "zermelo/v1/mission.pb.h"

namespace zermelo::plan {

enum ExitCode : int {
  kExitReached = 0,
  kExitError = 1,  // a failure that is not the user's input (FAILED_PRECONDITION, INTERNAL)
  kExitBadArguments = 2,
  kExitUnreachable = 3,
  kExitStopped = 4,  // the --timeout deadline fired before any route was found
  // (5 is skipped, so that 6 means APPROXIMATE in zermelo-plan and zermelo alike.)
  // The --timeout deadline fired during smoothing, refinement or the departure search: the plan
  // printed and the files written are the route found until then (flyable, reaching every goal).
  kExitApproximate = 6,
};

// 0 reached, 6 approximate, 3 unreachable; 1 for an outcome this build does not know.
ExitCode ExitCodeFor(zermelo::v1::Outcome outcome);
// The user's input (INVALID_ARGUMENT, OUT_OF_RANGE, NOT_FOUND: 2), stopped (4), else 1.
ExitCode ExitCodeFor(const core::Status& status);

}  // namespace zermelo::plan
