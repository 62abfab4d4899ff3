#include "plan/exit_codes.h"

namespace zermelo::plan {

ExitCode ExitCodeFor(const core::Status& status) {
  switch (status.code()) {  // exhaustive, no default
    case core::StatusCode::kInvalidArgument:
    case core::StatusCode::kOutOfRange:
    case core::StatusCode::kNotFound:
    case core::StatusCode::kFailedPrecondition:
      return ExitCode::kBadInput;
    case core::StatusCode::kCancelled:
    case core::StatusCode::kDeadlineExceeded:
    case core::StatusCode::kResourceExhausted:
      return ExitCode::kRefused;
    case core::StatusCode::kOk:
    case core::StatusCode::kUnavailable:
    case core::StatusCode::kInternal:
      return ExitCode::kOther;
  }
  return ExitCode::kOther;
}

}  // namespace zermelo::plan
