// What a server's error says beyond its code and message: the google.rpc.Status in the binary
// details of a gRPC status (planner.proto: ErrorInfo on every error, BadRequest naming the request
// field at fault, RetryInfo when busy). A status without details, or with details this build
// cannot read, gives an empty StatusDetails: the code and message still tell the error.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <grpcpp/support/status.h>

namespace zermelo::client {

struct StatusDetails {
  std::string reason;                   // ErrorInfo.reason ("INVALID_FIELD"), "" without one
  std::string domain;                   // ErrorInfo.domain ("zermelo.v1")
  std::vector<std::string> fields;      // BadRequest: each violation's proto field path
  std::optional<double> retry_delay_s;  // RetryInfo.retry_delay
};

StatusDetails ReadStatusDetails(const grpc::Status& status);

}  // namespace zermelo::client
