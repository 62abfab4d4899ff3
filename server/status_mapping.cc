#include "server/status_mapping.h"

namespace zermelo::server {

grpc::Status ToGrpcStatus(const core::Status& status) {
  switch (status.code()) {
    case core::StatusCode::kOk:
      return grpc::Status::OK;
    case core::StatusCode::kInvalidArgument:
      return {grpc::StatusCode::INVALID_ARGUMENT, status.message()};
    case core::StatusCode::kOutOfRange:
      return {grpc::StatusCode::OUT_OF_RANGE, status.message()};
    case core::StatusCode::kFailedPrecondition:
      return {grpc::StatusCode::FAILED_PRECONDITION, status.message()};
    case core::StatusCode::kCancelled:
      return {grpc::StatusCode::CANCELLED, status.message()};
    case core::StatusCode::kDeadlineExceeded:
      return {grpc::StatusCode::DEADLINE_EXCEEDED, status.message()};
    case core::StatusCode::kNotFound:
      return {grpc::StatusCode::NOT_FOUND, status.message()};
    case core::StatusCode::kResourceExhausted:
      return {grpc::StatusCode::RESOURCE_EXHAUSTED, status.message()};
    case core::StatusCode::kUnavailable:
      return {grpc::StatusCode::UNAVAILABLE, status.message()};
    case core::StatusCode::kInternal:
      return {grpc::StatusCode::INTERNAL, "internal error (logged by the server)"};
  }
  return {grpc::StatusCode::UNKNOWN, status.message()};
}

}  // namespace zermelo::server
