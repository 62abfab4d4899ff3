// core::Status <-> grpc::Status, in one exhaustive switch (STYLE.md section 4).
#pragma once

#include <grpcpp/support/status.h>

#include "core/common/status.h"

namespace zermelo::server {

// The same canonical code and message. INTERNAL's message is replaced by a generic one (the
// details belong in the server's log, not in a reply to a remote client).
grpc::Status ToGrpcStatus(const core::Status& status);

}  // namespace zermelo::server
