#include "client/exit_codes.h"

#include <utility>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace zermelo::client
