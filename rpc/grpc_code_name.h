// The canonical names of gRPC's status codes ("INVALID_ARGUMENT"), in one table that the server
// (log lines, metrics labels) and the CLI (error lines) share. Pure, safe from any thread.
#pragma once

#include <string_view>

#include <grpcpp/support/status.h>

namespace zermelo::rpc {

// The upper-case name of `code`, as gRPC's status codes document spells it; empty for a number
// outside the canonical list (and for DO_NOT_USE), which each caller names in its own way.
std::string_view GrpcCodeName(grpc::StatusCode code);

}  // namespace zermelo::rpc
