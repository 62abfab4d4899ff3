#include "mission_cli/exit_codes.h"

namespace zermelo::mission_cli {

ExitCode ExitCodeFor(v1::Outcome outcome) {
  switch (outcome) {  // exhaustive, no default: -Wswitch names a new outcome
    case v1::OUTCOME_REACHED:
      return ExitCode::kOk;
    case v1::OUTCOME_APPROXIMATE:
      return ExitCode::kApproximate;
    case v1::OUTCOME_UNREACHABLE:
      return ExitCode::kUnreachable;
    case v1::OUTCOME_UNSPECIFIED:
    case v1::Outcome_INT_MIN_SENTINEL_DO_NOT_USE_:
    case v1::Outcome_INT_MAX_SENTINEL_DO_NOT_USE_:
      return ExitCode::kOther;
  }
  return ExitCode::kOther;  // a value from a newer server
}

}  // namespace zermelo::mission_cli
