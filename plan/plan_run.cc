#include "plan/plan_run.h"

#include <chrono>

#include "core/common/stop_condition.h"

namespace zermelo::plan {

core::Result<core::SearchResult> RunSearch(const core::SearchProblem& problem,
                                           const core::SearchOptions& options,
                                           std::optional<double> timeout_s) {
  core::StopCondition stop;
  if (timeout_s) {
    const auto budget = std::chrono::duration_cast<core::StopCondition::Clock::duration>(
        std::chrono::duration<double>(*timeout_s));
    stop = core::StopCondition::WithDeadline(core::StopCondition::Clock::now() + budget);
  }
  return core::Search(problem, options, stop);
}

ExitCode ExitCodeFor(core::SearchOutcome outcome) {
  switch (outcome) {
    case core::SearchOutcome::kReached:
      return kExitReached;
    case core::SearchOutcome::kUnreachable:
      return kExitUnreachable;
    case core::SearchOutcome::kStopped:
      return kExitStopped;
  }
  return kExitError;
}

ExitCode ExitCodeFor(const core::Status& status) {
  switch (status.code()) {
    case core::StatusCode::kInvalidArgument:
    case core::StatusCode::kOutOfRange:
    case core::StatusCode::kNotFound:
      return kExitBadArguments;
    case core::StatusCode::kCancelled:
    case core::StatusCode::kDeadlineExceeded:
      return kExitStopped;
    case core::StatusCode::kOk:
    case core::StatusCode::kFailedPrecondition:
    case core::StatusCode::kUnavailable:
    case core::StatusCode::kInternal:
      return kExitError;
  }
  return kExitError;
}

}  // namespace zermelo::plan
