// --json: one JSON document on stdout per command, for scripts. Messages are converted with
// protobuf's JSON mapping keeping the .proto field names (snake_case, as documented there).
#pragma once

#include <string>
#include <vector>

#include <google/protobuf/message.h>
#include <nlohmann/json.hpp>

#include "zermelo/v1/mission.pb.h"

namespace zermelo::client {

// The message as JSON (proto field names, enums by name).
nlohmann::json MessageToJson(const google::protobuf::Message& message);

// {"result": <message>, "files_written": [paths], "eta_utc", "travel_time_s"} for plan and
// departure (zermelo-plan's too); `plan` is the result's plan (`result` itself for plan). The flat
// fields spare scripts the proto's nesting: the arrival at the last goal, RFC 3339 UTC to the
// second, and the travel time in seconds; both null for an analytic field (its own units: see
// result.plan) and when there is no route (unreachable). With an ETA spread (--eta-spread N):
// eta_p10_utc, eta_p50_utc, eta_p90_utc and travel_p10_s..travel_p90_s (null for a quantile the
// route is not flown that often), eta_spread_members, eta_spread_finished and
// eta_spread_cannot_fly_fraction; all null without one.
// "forecast_reference_utc": the cycle of
// the forecast planned over (result's plan.forecast_cycle), null when unknown or analytic.
nlohmann::json PlanJson(const google::protobuf::Message& result,
                        const zermelo::v1::PlanResult& plan,
                        const std::vector<std::string>& files_written);

}  // namespace zermelo::client
