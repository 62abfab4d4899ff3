// Request ids: the handle that ties a client's error message to the server's log lines about the
// call. A client may send its own in the "x-request-id" metadata; the server keeps it when it is
// 1 to 128 printable ASCII bytes (0x20..0x7E) and otherwise makes one, and returns the id it used
// in the call's trailing metadata.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

#include <grpcpp/support/string_ref.h>

namespace zermelo::server {

inline constexpr const char* kRequestIdKey = "x-request-id";
inline constexpr std::size_t kMaxRequestIdBytes = 128;

// Empty when `id` is acceptable, else why not ("longer than 128 bytes (got 300)").
std::string RequestIdProblem(std::string_view id);

// 32 lower-case hex digits (128 random bits). Thread-safe.
std::string NewRequestId();

struct RequestId {
  std::string id;
  // Set when the client's id was refused (and `id` generated): why, for the log.
  std::string refused;
};

// The call's id: the client's first x-request-id if acceptable, else a new one.
RequestId TakeRequestId(const std::multimap<grpc::string_ref, grpc::string_ref>& client_metadata);

}  // namespace zermelo::server
