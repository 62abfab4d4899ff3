#include "client/exit_codes.h"

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "client/status_details.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace zermelo::client {
namespace {

TEST(ExitCodeTest, MapsEveryStatusCode) {
  using grpc::StatusCode;
  const std::vector<std::pair<StatusCode, ExitCode>> cases = {
      {StatusCode::OK, ExitCode::kOk},
      {StatusCode::CANCELLED, ExitCode::kRefused},
      {StatusCode::UNKNOWN, ExitCode::kOther},
      {StatusCode::INVALID_ARGUMENT, ExitCode::kBadInput},
      {StatusCode::DEADLINE_EXCEEDED, ExitCode::kRefused},
      {StatusCode::NOT_FOUND, ExitCode::kBadInput},
      {StatusCode::ALREADY_EXISTS, ExitCode::kBadInput},
      {StatusCode::PERMISSION_DENIED, ExitCode::kRefused},
      {StatusCode::RESOURCE_EXHAUSTED, ExitCode::kRefused},
      {StatusCode::FAILED_PRECONDITION, ExitCode::kBadInput},
      {StatusCode::ABORTED, ExitCode::kRefused},
      {StatusCode::OUT_OF_RANGE, ExitCode::kBadInput},
      {StatusCode::UNIMPLEMENTED, ExitCode::kOther},
      {StatusCode::INTERNAL, ExitCode::kOther},
      {StatusCode::UNAVAILABLE, ExitCode::kUnavailable},
      {StatusCode::DATA_LOSS, ExitCode::kOther},
      {StatusCode::UNAUTHENTICATED, ExitCode::kRefused},
  };
  for (const auto& [code, exit_code] : cases) {
    EXPECT_EQ(ExitCodeFor(code), exit_code) << StatusCodeName(code);
  }
  EXPECT_EQ(ExitCodeFor(static_cast<StatusCode>(20)), ExitCode::kOther);
  EXPECT_EQ(StatusCodeName(static_cast<StatusCode>(20)), "CODE_20");
}

TEST(ExitCodeTest, MapsEveryOutcome) {
  EXPECT_EQ(ExitCodeFor(v1::OUTCOME_REACHED), ExitCode::kOk);
  EXPECT_EQ(ExitCodeFor(v1::OUTCOME_APPROXIMATE), ExitCode::kApproximate);
  EXPECT_EQ(static_cast<int>(ExitCode::kApproximate), 6);  // zermelo-plan's 6 too
  EXPECT_EQ(ExitCodeFor(v1::OUTCOME_UNREACHABLE), ExitCode::kUnreachable);
  EXPECT_EQ(ExitCodeFor(v1::OUTCOME_UNSPECIFIED), ExitCode::kOther);
  EXPECT_EQ(ExitCodeFor(static_cast<v1::Outcome>(42)), ExitCode::kOther);
}

TEST(ExitCodeTest, ErrorLineNamesCallCodeMessageAndServer) {
  const grpc::Status status(grpc::StatusCode::INVALID_ARGUMENT,
                            "goals[0].geo: lat_deg must be finite");
  EXPECT_EQ(FormatRpcError("plan", status, "127.0.0.1:50051"),
            "zermelo: plan failed: INVALID_ARGUMENT: goals[0].geo: lat_deg must be finite "
            "(server 127.0.0.1:50051)");
  EXPECT_EQ(FormatRpcError("plan", grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, "queue full"),
                           "h:1"),
            "zermelo: plan failed: RESOURCE_EXHAUSTED: queue full (the server is busy: retry "
            "later) (server h:1)");
  EXPECT_EQ(FormatRpcError("plan", status, "h:1", "3f2a\x1b[2J"),
            "zermelo: plan failed: INVALID_ARGUMENT: goals[0].geo: lat_deg must be finite "
            "(server h:1, request id 3f2a\\x1b[2J)");
}

// The server's binary details (google.rpc.Status), as server/error_details.cc packs them.
grpc::Status WithDetails(grpc::StatusCode code, const std::string& message,
                         const std::string& field, int retry_s) {
  google::rpc::Status details;
  details.set_code(static_cast<int>(code));
  details.set_message(message);
  google::rpc::ErrorInfo info;
  info.set_reason("INVALID_FIELD");
  info.set_domain("zermelo.v1");
  details.add_details()->PackFrom(info);
  if (!field.empty()) {
    google::rpc::BadRequest bad;
    bad.add_field_violations()->set_field(field);
    details.add_details()->PackFrom(bad);
  }
  if (retry_s > 0) {
    google::rpc::RetryInfo retry;
    retry.mutable_retry_delay()->set_seconds(retry_s);
    details.add_details()->PackFrom(retry);
  }
  return {code, message, details.SerializeAsString()};
}

TEST(ExitCodeTest, ErrorLineNamesTheFieldAndTheRetryDelayOfTheDetails) {
  const grpc::Status bad = WithDetails(grpc::StatusCode::INVALID_ARGUMENT,
                                       "start.geo.lon_deg: must be within -180..180 (got 200)",
                                       "mission.start.geo.lon_deg", 0);
  EXPECT_EQ(FormatRpcError("plan", bad, "h:1"),
            "zermelo: plan failed: INVALID_ARGUMENT: start.geo.lon_deg: must be within -180..180 "
            "(got 200) (field mission.start.geo.lon_deg) (server h:1)");
  const StatusDetails details = ReadStatusDetails(bad);
  EXPECT_EQ(details.reason, "INVALID_FIELD");
  EXPECT_EQ(details.domain, "zermelo.v1");
  EXPECT_FALSE(details.retry_delay_s);
  const grpc::Status busy = WithDetails(grpc::StatusCode::RESOURCE_EXHAUSTED, "queue full", "", 2);
  EXPECT_EQ(FormatRpcError("plan", busy, "h:1"),
            "zermelo: plan failed: RESOURCE_EXHAUSTED: queue full (the server is busy: retry in 2 "
            "s) (server h:1)");
  const grpc::Status garbage(grpc::StatusCode::INTERNAL, "x", "\xff\xff not a status");
  EXPECT_EQ(FormatRpcError("plan", garbage, "h:1"),
            "zermelo: plan failed: INTERNAL: x (server h:1)")
      << "unreadable details are left out";
}

}  // namespace
}  // namespace zermelo::client
