#include "server/status_mapping.h"

#include <string>

#include <gtest/gtest.h>

#include "tests/server/log_capture.h"

namespace zermelo::server {
namespace {

// Clients get a generic INTERNAL; the cause must be in the server's log (LoadForecast's was not).
TEST(StatusMappingTest, InternalErrorsAreLoggedWithTheirCause) {
  test::LogCapture log;
  const grpc::Status status = ToGrpcStatus(core::Internal("netCDF said: line one\nline two"));
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INTERNAL);
  EXPECT_EQ(status.error_message().find("netCDF"), std::string::npos) << "not sent to clients";
  const std::vector<std::string> lines = log.LinesWith("netCDF said: line one\\nline two");
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(lines[0].rfind("error ", 0), 0U) << lines[0];
}

TEST(StatusMappingTest, LongMessagesAreCutAtACharacterBoundary) {
  std::string message(kMaxStatusMessageBytes - 1, 'a');
  message += "\xc3\xa9";  // a two-byte character across the cut
  message += std::string(5000, 'b');
  const grpc::Status cut = LimitStatus({grpc::StatusCode::INVALID_ARGUMENT, message});
  EXPECT_EQ(cut.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_LT(cut.error_message().size(), kMaxStatusMessageBytes + 32);
  EXPECT_EQ(cut.error_message().substr(kMaxStatusMessageBytes - 1, 4), "...(")
      << "the character is left out whole";
  EXPECT_NE(cut.error_message().find("(5002 more bytes)"), std::string::npos);
  const grpc::Status short_one{grpc::StatusCode::NOT_FOUND, "short"};
  EXPECT_EQ(LimitStatus(short_one).error_message(), "short");
}

TEST(StatusMappingTest, ACancelledCallIsWhatTheClientSaw) {
  const grpc::Status ok = grpc::Status::OK;
  EXPECT_TRUE(SeenStatus(ok, false, true).ok()) << "delivered: the status sent";
  EXPECT_EQ(SeenStatus(ok, true, true).error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  const grpc::Status cancelled = SeenStatus(ok, true, false);
  EXPECT_EQ(cancelled.error_code(), grpc::StatusCode::CANCELLED);
  EXPECT_NE(cancelled.error_message().find("server's OK was not delivered"), std::string::npos)
      << cancelled.error_message();
}

TEST(StatusMappingTest, CodeNamesAreCanonicalAndUnknownOutsideTheList) {
  EXPECT_EQ(CodeName(grpc::StatusCode::RESOURCE_EXHAUSTED), "RESOURCE_EXHAUSTED");
  EXPECT_EQ(CodeName(grpc::StatusCode::OK), "OK");
  EXPECT_EQ(CodeName(static_cast<grpc::StatusCode>(20)), "UNKNOWN");
  EXPECT_EQ(CodeName(grpc::StatusCode::DO_NOT_USE), "UNKNOWN");
}

}  // namespace
}  // namespace zermelo::server
