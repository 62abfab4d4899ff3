// The binary details of every error the service sends: a google.rpc.Status (code, message and
// details) in grpc::Status::error_details(), as Google's API guide (AIP-193) has it:
//   - ErrorInfo on every error: a reason in UPPER_SNAKE (ErrorReason below) and domain
//     "zermelo.v1";
//   - BadRequest with one FieldViolation on an INVALID_ARGUMENT or OUT_OF_RANGE that a request
//     field caused: its proto path in the request ("mission.start.geo.lon_deg",
//     api/field_paths.h) and the message;
//   - RetryInfo on RESOURCE_EXHAUSTED: when to try again.
// planner.proto documents them for clients.
#pragma once

#include <chrono>
#include <string_view>

#include <google/protobuf/message.h>
#include <grpcpp/support/status.h>

namespace zermelo::server {

inline constexpr std::string_view kErrorDomain = "zermelo.v1";
// A full queue drains as plans finish (seconds each); a client that waits this long before its
// retry does not spin on the refusal.
inline constexpr std::chrono::seconds kRetryDelay{1};

// The ErrorInfo reason of an error with `code`; `field` says that a FieldViolation names the field.
// INVALID_FIELD / INVALID_REQUEST (INVALID_ARGUMENT with or without a field), OUTSIDE_FORECAST
// (OUT_OF_RANGE), FORECAST_NOT_FOUND (NOT_FOUND), SHUTTING_DOWN (UNAVAILABLE); every other code is
// its own name (RESOURCE_EXHAUSTED, DEADLINE_EXCEEDED, ...).
std::string_view ErrorReason(grpc::StatusCode code, bool field);

// The reason of a RESOURCE_EXHAUSTED refusal because the work queue is full.
inline constexpr std::string_view kQueueFullReason = "QUEUE_FULL";

// `status` with its details, its field looked up in `request` (none when null). OK, and a status
// that has details already, are returned as they are. `reason` replaces ErrorReason()'s.
grpc::Status WithErrorDetails(const grpc::Status& status, const google::protobuf::Message* request,
                              std::string_view reason = {});

}  // namespace zermelo::server
