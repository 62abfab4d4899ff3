// The API's enums as the CLI prints them: the proto's own value names, short and lower-case
// ("OUTCOME_APPROXIMATE" is "approximate", "TERMINATION_ITERATION_CAP" "iteration-cap"). These
// are core's names too (core/common/termination.h, core/mission/mission.h; the server's tests
// check that every core enumerator reads the same both ways), so table, JSON, logs and metrics
// speak one language. A value this build does not know reads "unknown".
#pragma once

#include <string>

#include "zermelo/v1/mission.pb.h"

namespace zermelo::client {

std::string OutcomeText(v1::Outcome outcome);
std::string TerminationText(v1::Termination termination);
std::string StageText(v1::Stage stage);

}  // namespace zermelo::client
