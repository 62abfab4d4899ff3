#include "server/error_details.h"

#include <optional>
#include <string>

#include "api/field_paths.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "rpc/grpc_code_name.h"

namespace zermelo::server {

std::string_view ErrorReason(grpc::StatusCode code, bool field) {
  switch (code) {
    case grpc::StatusCode::INVALID_ARGUMENT:
      return field ? "INVALID_FIELD" : "INVALID_REQUEST";
    case grpc::StatusCode::OUT_OF_RANGE:
      return "OUTSIDE_FORECAST";
    case grpc::StatusCode::NOT_FOUND:
      return "FORECAST_NOT_FOUND";
    case grpc::StatusCode::UNAVAILABLE:
      return "SHUTTING_DOWN";
    case grpc::StatusCode::OK:
    case grpc::StatusCode::CANCELLED:
    case grpc::StatusCode::UNKNOWN:
    case grpc::StatusCode::DEADLINE_EXCEEDED:
    case grpc::StatusCode::ALREADY_EXISTS:
    case grpc::StatusCode::PERMISSION_DENIED:
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::ABORTED:
    case grpc::StatusCode::UNIMPLEMENTED:
    case grpc::StatusCode::INTERNAL:
    case grpc::StatusCode::DATA_LOSS:
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::DO_NOT_USE:
      break;
  }
  const std::string_view name = rpc::GrpcCodeName(code);
  return name.empty() ? "UNKNOWN" : name;
}

grpc::Status WithErrorDetails(const grpc::Status& status, const google::protobuf::Message* request,
                              std::string_view reason) {
  if (status.ok() || !status.error_details().empty()) return status;
  const grpc::StatusCode code = status.error_code();
  google::rpc::Status details;
  details.set_code(static_cast<int>(code));
  details.set_message(status.error_message());
  std::optional<std::string> field;
  if (request != nullptr &&
      (code == grpc::StatusCode::INVALID_ARGUMENT || code == grpc::StatusCode::OUT_OF_RANGE)) {
    field = api::RequestFieldPath(status.error_message(), *request);
  }
  google::rpc::ErrorInfo info;
  info.set_reason(std::string(reason.empty() ? ErrorReason(code, field.has_value()) : reason));
  info.set_domain(std::string(kErrorDomain));
  details.add_details()->PackFrom(info);
  if (field) {
    google::rpc::BadRequest bad;
    google::rpc::BadRequest::FieldViolation* violation = bad.add_field_violations();
    violation->set_field(*field);
    violation->set_description(status.error_message());
    details.add_details()->PackFrom(bad);
  }
  if (code == grpc::StatusCode::RESOURCE_EXHAUSTED) {
    google::rpc::RetryInfo retry;
    retry.mutable_retry_delay()->set_seconds(kRetryDelay.count());
    details.add_details()->PackFrom(retry);
  }
  return {code, status.error_message(), details.SerializeAsString()};
}

}  // namespace zermelo::server
