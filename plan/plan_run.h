// Running one plan and what zermelo-plan's exit code says about it.
#pragma once

#include <optional>

#include "core/common/status.h"
#include "core/mission/mission.h"
#include "core/search/search.h"
#include "plan/plan_options.h"

namespace zermelo::plan {

// zermelo-plan's exit codes.
enum ExitCode : int {
  kExitReached = 0,
  kExitError = 1,  // a core failure that is not the user's input (FAILED_PRECONDITION, INTERNAL)
  kExitBadArguments = 2,
  kExitUnreachable = 3,
  kExitStopped = 4,  // the --timeout-s deadline fired before any route was found
  // (5 is skipped, so that 6 means APPROXIMATE in zermelo-plan and zermelo alike.)
  // The --timeout-s deadline fired during smoothing, refinement or the departure search: the plan
  // printed and the files written are the route found until then (flyable, reaching every goal).
  kExitApproximate = 6,
};

// Runs core::Search; the --timeout-s deadline starts counting here.
core::Result<core::SearchResult> RunSearch(const core::SearchProblem& problem,
                                           const core::SearchOptions& options,
                                           std::optional<double> timeout_s);
inline core::Result<core::SearchResult> RunPlan(const PlanSetup& setup) {
  return RunSearch(setup.problem, setup.options, setup.timeout_s);
}

// Runs core::PlanMission with a pool of one thread per core for the departure search; the
// --timeout-s deadline starts counting here. `progress` may be empty.
core::Result<core::MissionResult> RunMission(const core::MissionRequest& request,
                                             std::optional<double> timeout_s,
                                             const core::MissionProgressCallback& progress = {});

// The exit code of a search or a mission that returned a result.
ExitCode ExitCodeFor(core::MissionOutcome outcome);
ExitCode ExitCodeFor(core::SearchOutcome outcome);
// The exit code of a search that returned an error: the user's input (2), stopped (4), else 1.
ExitCode ExitCodeFor(const core::Status& status);

}  // namespace zermelo::plan
