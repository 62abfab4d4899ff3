#include "core/common/termination.h"

namespace zermelo::core {

// Exhaustive switches without `default:`, so -Wswitch names any enumerator added later.
std::string_view TerminationName(Termination termination) {
  switch (termination) {
    case Termination::kCompleted:
      return "completed";
    case Termination::kIterationCap:
      return "iteration-cap";
    case Termination::kDeadline:
      return "deadline";
    case Termination::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

bool IsStop(Termination termination) {
  switch (termination) {
    case Termination::kCompleted:
    case Termination::kIterationCap:
      return false;
    case Termination::kDeadline:
    case Termination::kCancelled:
      return true;
  }
  return false;
}

Termination StopTermination(const StopCondition& stop) {
  return stop.Cancelled() ? Termination::kCancelled : Termination::kDeadline;
}

std::string_view MissionStageName(MissionStage stage) {
  switch (stage) {
    case MissionStage::kPreparing:
      return "preparing";
    case MissionStage::kSearching:
      return "searching";
    case MissionStage::kSmoothing:
      return "smoothing";
    case MissionStage::kRefining:
      return "refining";
    case MissionStage::kDeparture:
      return "departure";
  }
  return "unknown";
}

}  // namespace zermelo::core
