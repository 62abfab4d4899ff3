// Status and Result<T>: how core reports an error without throwing.
//
// The codes are a subset of the canonical gRPC codes so that the server can map them one to one;
// core itself never includes a gRPC header. Result<T> becomes std::expected at C++23.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace zermelo::core {

enum class StatusCode {
  kOk,
  kInvalidArgument,     // malformed input, NaN, a limit exceeded: the message names the field
  kOutOfRange,          // start, goal or time outside the field
  kFailedPrecondition,  // nothing loaded that could answer
  kCancelled,           // the caller cancelled and nothing usable was found
  kDeadlineExceeded,    // the deadline passed and nothing usable was found
  kNotFound,            // a named thing (file, forecast, variable) does not exist
  kResourceExhausted,   // a bound is reached (work queue full, cache full of forecasts in use)
  kUnavailable,         // shutting down
  kInternal,            // a bug
};

// Returns the canonical upper-case name, e.g. "INVALID_ARGUMENT".
std::string_view StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;  // OK
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "INVALID_ARGUMENT: speed_mps must be positive (got -1)".
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status OkStatus() {
  return {};
}
inline Status InvalidArgument(std::string message) {
  return {StatusCode::kInvalidArgument, std::move(message)};
}
inline Status OutOfRange(std::string message) {
  return {StatusCode::kOutOfRange, std::move(message)};
}
inline Status NotFound(std::string message) {
  return {StatusCode::kNotFound, std::move(message)};
}
inline Status FailedPrecondition(std::string message) {
  return {StatusCode::kFailedPrecondition, std::move(message)};
}
inline Status ResourceExhausted(std::string message) {
  return {StatusCode::kResourceExhausted, std::move(message)};
}
inline Status Unavailable(std::string message) {
  return {StatusCode::kUnavailable, std::move(message)};
}
inline Status Internal(std::string message) {
  return {StatusCode::kInternal, std::move(message)};
}

// Either a value or a non-OK Status. (An optional beside a Status rather than a variant: gcc 12
// warns falsely about std::variant<T, Status> at -O2, and warnings are errors here.)
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}         // NOLINT(google-explicit-constructor)
  Result(Status status) : status_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    assert(!status_.ok() && "Result needs a value or an error");
  }

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return *std::move(value_); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace zermelo::core
