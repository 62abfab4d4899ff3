// core::Status <-> grpc::Status, in one exhaustive switch (STYLE.md section 4), and what a status
// looks like on the way out: bounded, and as the client saw it.
#pragma once

#include <cstddef>
#include <string_view>

#include <grpcpp/support/status.h>

#include "core/common/status.h"

namespace zermelo::server {

// The same canonical code and message. INTERNAL's message is replaced by a generic one, and the
// details are logged at error level here (they belong in the server's log, not in a reply to a
// remote client), so every INTERNAL a client sees has its cause in the log.
grpc::Status ToGrpcStatus(const core::Status& status);

// "INVALID_ARGUMENT", ... (rpc/grpc_code_name.h): how log lines and metrics name a code;
// "UNKNOWN" for a number outside the canonical list.
std::string_view CodeName(grpc::StatusCode code);

// A status message goes in HTTP/2 trailers that clients bound (8 KiB by default): one longer than
// this is cut, at a UTF-8 boundary, saying how much was left out.
inline constexpr std::size_t kMaxStatusMessageBytes = 1024;
grpc::Status LimitStatus(grpc::Status status);

// The status the client saw of a call the server finished with `sent`: when gRPC reports the call
// cancelled, the client never got `sent` but CANCELLED or, past its deadline, DEADLINE_EXCEEDED.
grpc::Status SeenStatus(const grpc::Status& sent, bool cancelled, bool deadline_passed);

}  // namespace zermelo::server
