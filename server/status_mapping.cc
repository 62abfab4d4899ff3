#include "server/status_mapping.h"

#include <string>

#include <spdlog/spdlog.h>

#include "core/common/safe_text.h"
#include "rpc/grpc_code_name.h"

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
      spdlog::error("internal error: {}", core::EscapeText(status.message(), 4096));
      return {grpc::StatusCode::INTERNAL, "internal error (logged by the server)"};
  }
  return {grpc::StatusCode::UNKNOWN, status.message()};
}

std::string_view CodeName(grpc::StatusCode code) {
  const std::string_view name = rpc::GrpcCodeName(code);
  return name.empty() ? "UNKNOWN" : name;
}

grpc::Status LimitStatus(grpc::Status status) {
  const std::string& message = status.error_message();
  if (message.size() <= kMaxStatusMessageBytes) return status;
  std::size_t cut = kMaxStatusMessageBytes;
  // Back to the start of a UTF-8 sequence (continuation bytes are 10xxxxxx).
  while (cut > 0 && (static_cast<unsigned char>(message[cut]) & 0xC0U) == 0x80U) --cut;
  return {status.error_code(),
          message.substr(0, cut) + "...(" + std::to_string(message.size() - cut) + " more bytes)",
          status.error_details()};
}

grpc::Status SeenStatus(const grpc::Status& sent, bool cancelled, bool deadline_passed) {
  if (!cancelled) return sent;
  const std::string unsent =
      " (the server's " + std::string(CodeName(sent.error_code())) + " was not delivered)";
  if (deadline_passed) {
    return {grpc::StatusCode::DEADLINE_EXCEEDED, "the client's deadline passed" + unsent};
  }
  return {grpc::StatusCode::CANCELLED, "the call was cancelled" + unsent};
}

}  // namespace zermelo::server
