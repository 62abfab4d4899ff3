// Exit codes of the `zermelo` command-line client, and how a gRPC status becomes one line on
// stderr and one of them. Scripts rely on these numbers; `zermelo --help` lists them too.
//
//   0  success (health: SERVING)
//   1  anything else: INTERNAL, UNKNOWN, DATA_LOSS, UNIMPLEMENTED, a file that cannot be written
//   2  bad input: a flag error, INVALID_ARGUMENT, OUT_OF_RANGE, NOT_FOUND, FAILED_PRECONDITION,
//      ALREADY_EXISTS
//   3  server unavailable: UNAVAILABLE (cannot connect, shutting down)
//   4  no feasible route: the plan's outcome is OUTCOME_UNREACHABLE (health: not serving)
//   5  refused or stopped: RESOURCE_EXHAUSTED (busy: retry later), DEADLINE_EXCEEDED, CANCELLED,
//      ABORTED, UNAUTHENTICATED, PERMISSION_DENIED
//   6  approximate: OUTCOME_APPROXIMATE, the deadline fired after a route existed; the plan shown
//      and the files written are that route (flyable, reaching every goal)
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include <grpcpp/support/status.h>

#include "mission_cli/usage_error.h"
#include "zermelo/v1/mission.pb.h"

namespace zermelo::client {

enum class ExitCode : int {
  kOk = 0,
  kOther = 1,
  kBadInput = 2,
  kUnavailable = 3,
  kUnreachable = 4,
  kRefused = 5,
  kApproximate = 6,
};

// The exit code for a call that ended with `code` (kOk for OK). Exhaustive over the canonical
// codes.
ExitCode ExitCodeFor(grpc::StatusCode code);

// The exit code of a plan that came back: 0 reached, 6 approximate, 4 unreachable; 1 for an
// outcome this build does not know.
ExitCode ExitCodeFor(v1::Outcome outcome);

// The canonical upper-case name (rpc/grpc_code_name.h): "INVALID_ARGUMENT"; "CODE_42" for a
// number outside the list.
std::string StatusCodeName(grpc::StatusCode code);

// "zermelo: plan failed: INVALID_ARGUMENT: goals[0]: ... (field mission.goals[0]) (server
// 127.0.0.1:50051, request id 3f2a...)", no newline: the field as the server's error details
// name it (client/status_details.h), when they do; "retry in 1 s" for a busy server that said
// when; without ", request id" when `request_id` is empty.
std::string FormatRpcError(std::string_view call, const grpc::Status& status,
                           std::string_view server, std::string_view request_id = {});

// Bad input found by the client before any call (exit code 2); the message names the flag.
using mission_cli::UsageError;

}  // namespace zermelo::client
