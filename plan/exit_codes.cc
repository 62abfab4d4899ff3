#include "plan/exit_codes.h"

namespace zermelo::plan {

namespace v1 = zermelo::v1;

ExitCode ExitCodeFor(v1::Outcome outcome) {
  switch (outcome) {
    case v1::OUTCOME_REACHED:
      return kExitReached;
    case v1::OUTCOME_APPROXIMATE:
      return kExitApproximate;
    case v1::OUTCOME_UNREACHABLE:
      return kExitUnreachable;
    case v1::OUTCOME_UNSPECIFIED:
    case v1::Outcome_INT_MIN_SENTINEL_DO_NOT_USE_:
    case v1::Outcome_INT_MAX_SENTINEL_DO_NOT_USE_:
      return kExitError;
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
