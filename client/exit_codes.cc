#include "client/exit_codes.h"

#include "client/shown_text.h"
#include "client/status_details.h"
#include "core/common/format.h"
#include "rpc/grpc_code_name.h"

namespace zermelo::client {

ExitCode ExitCodeFor(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return ExitCode::kOk;
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::OUT_OF_RANGE:
    case grpc::StatusCode::NOT_FOUND:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::ALREADY_EXISTS:
      return ExitCode::kBadInput;
    case grpc::StatusCode::UNAVAILABLE:
      return ExitCode::kUnavailable;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::DEADLINE_EXCEEDED:
    case grpc::StatusCode::CANCELLED:
    case grpc::StatusCode::ABORTED:
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::PERMISSION_DENIED:
      return ExitCode::kRefused;
    case grpc::StatusCode::UNKNOWN:
    case grpc::StatusCode::INTERNAL:
    case grpc::StatusCode::UNIMPLEMENTED:
    case grpc::StatusCode::DATA_LOSS:
    case grpc::StatusCode::DO_NOT_USE:
      return ExitCode::kOther;
  }
  return ExitCode::kOther;  // a number outside the canonical list
}

std::string StatusCodeName(grpc::StatusCode code) {
  const std::string_view name = rpc::GrpcCodeName(code);
  return name.empty() ? "CODE_" + std::to_string(static_cast<int>(code)) : std::string(name);
}

std::string FormatRpcError(std::string_view call, const grpc::Status& status,
                           std::string_view server, std::string_view request_id) {
  std::string line =
      "zermelo: " + std::string(call) + " failed: " + StatusCodeName(status.error_code());
  if (!status.error_message().empty()) line += ": " + Shown(status.error_message());
  const StatusDetails details = ReadStatusDetails(status);
  for (const std::string& field : details.fields) line += " (field " + Shown(field) + ")";
  if (status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) {
    line += details.retry_delay_s ? " (the server is busy: retry in " +
                                        core::FormatNumber(*details.retry_delay_s) + " s)"
                                  : std::string(" (the server is busy: retry later)");
  }
  line += " (server " + Shown(server);
  if (!request_id.empty()) line += ", request id " + Shown(request_id);
  line += ")";
  return line;
}

}  // namespace zermelo::client
