// Why a planning run ended, and in which stage: the data behind an APPROXIMATE outcome.
//
// A run that completes every stage asked for ends kCompleted. A StopCondition that fires after
// a flyable route exists (during smoothing, refinement or a departure sweep) ends it kDeadline or
// kCancelled with that route kept; kIterationCap says the refinement used its whole iteration
// budget without converging (the route is still what the options asked for). The names here are
// the only spelling of these enums: the server's conversion, both CLIs and the logs use them.
#pragma once

#include <string_view>

#include "core/common/stop_condition.h"

namespace zermelo::core {

enum class Termination { kCompleted, kIterationCap, kDeadline, kCancelled };
// "completed", "iteration-cap", "deadline", "cancelled".
std::string_view TerminationName(Termination termination);
// Whether the run was cut short by its StopCondition (the outcome is then approximate).
bool IsStop(Termination termination);
// The stop a fired StopCondition means: cancellation wins over the deadline.
Termination StopTermination(const StopCondition& stop);

// The stages of a mission, as progress reports and terminations name them.
enum class MissionStage { kPreparing, kSearching, kSmoothing, kRefining, kDeparture };
// "preparing", "searching", "smoothing", "refining", "departure".
std::string_view MissionStageName(MissionStage stage);

}  // namespace zermelo::core
