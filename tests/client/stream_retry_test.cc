// The one retry of a stream (client/stream_retry.h), with scripted attempts.
#include "client/stream_retry.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::client {
namespace {

struct Script {
  std::vector<StreamAttempt> attempts;
  std::size_t made = 0;
  StreamAttempt Next() { return attempts.at(made++); }
};

const grpc::Status kUnavailable{grpc::StatusCode::UNAVAILABLE, "the server is shutting down"};

TEST(StreamRetryTest, UnavailableBeforeAnyMessageIsRetriedOnceWithANote) {
  Script script{{{kUnavailable, false}, {grpc::Status::OK, true}}};
  std::ostringstream err;
  const grpc::Status status = CallStreamRetryingOnce(
      "plan", [&] { return script.Next(); }, err);
  EXPECT_TRUE(status.ok());
  EXPECT_EQ(script.made, 2U);
  EXPECT_EQ(err.str(),
            "zermelo: plan: server unavailable (the server is shutting down); retrying once, on "
            "the next server\n");
}

TEST(StreamRetryTest, SecondUnavailableEndsTheCallSayingSo) {
  Script script{{{kUnavailable, false}, {kUnavailable, false}, {grpc::Status::OK, true}}};
  std::ostringstream err;
  const grpc::Status status = CallStreamRetryingOnce(
      "plan", [&] { return script.Next(); }, err);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(status.error_message(), "the server is shutting down (after one retry)");
  EXPECT_EQ(script.made, 2U);
}

TEST(StreamRetryTest, UnavailableAfterAMessageIsNotRetried) {
  Script script{{{kUnavailable, true}, {grpc::Status::OK, true}}};
  std::ostringstream err;
  const grpc::Status status = CallStreamRetryingOnce(
      "plan", [&] { return script.Next(); }, err);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(status.error_message(),
            "the server is shutting down (not retried: the server had already started the work)");
  EXPECT_EQ(script.made, 1U);
  EXPECT_EQ(err.str(), "");
}

TEST(StreamRetryTest, OtherCodesAndSuccessAreNotRetried) {
  for (const grpc::Status& first :
       {grpc::Status::OK, grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "bad speed"),
        grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, "busy"),
        grpc::Status(grpc::StatusCode::DEADLINE_EXCEEDED, "late")}) {
    Script script{{{first, false}, {grpc::Status::OK, true}}};
    std::ostringstream err;
    const grpc::Status status = CallStreamRetryingOnce(
        "departure", [&] { return script.Next(); }, err);
    EXPECT_EQ(status.error_code(), first.error_code());
    EXPECT_EQ(status.error_message(), first.error_message());
    EXPECT_EQ(script.made, 1U);
    EXPECT_EQ(err.str(), "");
  }
}

}  // namespace
}  // namespace zermelo::client
