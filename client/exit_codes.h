// How a gRPC status becomes one line on stderr and one of the exit codes both CLIs share
// (mission_cli/exit_codes.h lists them; `zermelo --help` too).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include <grpcpp/support/status.h>

#include "mission_cli/exit_codes.h"
#include "mission_cli/usage_error.h"
#include "zermelo/v1/mission.pb.h"

namespace zermelo::client {

using mission_cli::ExitCode;
using mission_cli::ExitCodeFor;

// The exit code for a call that ended with `code` (kOk for OK). Exhaustive over the canonical
// codes.
ExitCode ExitCodeFor(grpc::StatusCode code);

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
