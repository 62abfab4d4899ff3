// zermelo-plan's exit codes: the table both CLIs share (mission_cli/exit_codes.h), and the code of
// an error. Scripts and the batch result files (plan/plan_batch.h) rely on these numbers.
#pragma once

#include "core/common/status.h"
#include "mission_cli/exit_codes.h"
#include "zermelo/v1/mission.pb.h"

namespace zermelo::plan {

using mission_cli::Code;
using mission_cli::ExitCode;
using mission_cli::ExitCodeFor;

// The shared codes under zermelo-plan's names, as the ints main() returns and the batch files hold.
inline constexpr int kExitReached = Code(ExitCode::kOk);
inline constexpr int kExitError = Code(ExitCode::kOther);
inline constexpr int kExitBadArguments = Code(ExitCode::kBadInput);
inline constexpr int kExitUnreachable = Code(ExitCode::kUnreachable);
inline constexpr int kExitStopped = Code(ExitCode::kRefused);  // --timeout before any route
inline constexpr int kExitApproximate = Code(ExitCode::kApproximate);

// An error's code as `zermelo` gives the same status from the server: the user's input
// (INVALID_ARGUMENT, OUT_OF_RANGE, NOT_FOUND, FAILED_PRECONDITION: 2), stopped or busy
// (DEADLINE_EXCEEDED, CANCELLED, RESOURCE_EXHAUSTED: 5), else 1.
ExitCode ExitCodeFor(const core::Status& status);

}  // namespace zermelo::plan
