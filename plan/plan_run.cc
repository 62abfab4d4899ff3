#include "plan/plan_run.h"

#include <chrono>

#include "core/common/stop_condition.h"
#include "core/common/usable_cpus.h"

namespace zermelo::plan {

namespace {

core::StopCondition StopAfter(std::optional<double> timeout_s) {
  if (!timeout_s) return {};
  const auto budget = std::chrono::duration_cast<core::StopCondition::Clock::duration>(
      std::chrono::duration<double>(*timeout_s));
  return core::StopCondition::WithDeadline(core::StopCondition::Clock::now() + budget);
}

}  // namespace

core::Result<core::MissionResult> RunMission(const core::MissionRequest& request,
                                             std::optional<double> timeout_s,
                                             const core::MissionProgressCallback& progress) {
  const core::StopCondition stop = StopAfter(timeout_s);
  std::optional<core::ThreadPool> pool;
  if (request.departure_window) {
    pool.emplace(core::UsableCpus());  // the container's CPU quota, not the host's cores
  }
  return core::PlanMission(request, pool ? &*pool : nullptr, progress, stop);
}

ExitCode ExitCodeFor(core::MissionOutcome outcome) {
  switch (outcome) {
    case core::MissionOutcome::kReached:
      return kExitReached;
    case core::MissionOutcome::kApproximate:
      return kExitApproximate;
    case core::MissionOutcome::kUnreachable:
      return kExitUnreachable;
  }
  return kExitError;
}

core::Result<core::SearchResult> RunSearch(const core::SearchProblem& problem,
                                           const core::SearchOptions& options,
                                           std::optional<double> timeout_s) {
  return core::Search(problem, options, StopAfter(timeout_s));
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
    case core::StatusCode::kResourceExhausted:
    case core::StatusCode::kUnavailable:
    case core::StatusCode::kInternal:
      return kExitError;
  }
  return kExitError;
}

}  // namespace zermelo::plan
