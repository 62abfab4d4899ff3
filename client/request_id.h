// The id the CLI sends as "x-request-id" on its calls, and prints with an error, so that an
// operator can find the server's log lines about the call. One id per command run: every call
// the command makes (a plan's ListForecasts, then PlanMission) carries it. The rule matches the
// server's (server/request_id.h): 1 to 128 printable ASCII bytes.
#pragma once

#include <string>
#include <string_view>

#include <grpcpp/client_context.h>

namespace zermelo::client {

inline constexpr const char* kRequestIdKey = "x-request-id";

// 32 lower-case hex digits (128 random bits).
std::string NewRequestId();

// `flag_value` when set (UsageError naming --request-id when it breaks the rule), else a new id.
std::string ChooseRequestId(const std::string& flag_value);

// The id the server says it used (its trailing x-request-id, once the call is over), else `sent`.
std::string RequestIdOf(const grpc::ClientContext& context, const std::string& sent);

}  // namespace zermelo::client
