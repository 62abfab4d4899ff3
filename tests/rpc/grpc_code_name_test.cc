#include "rpc/grpc_code_name.h"

#include <set>
#include <string>
#include <string_view>

#include <grpc/status.h>
#include <gtest/gtest.h>

namespace zermelo::rpc {
namespace {

// Against gRPC core's C enum (grpc/status.h), whose enumerators spell each name: an independent
// list of the numbers and their names, not the C++ enum the table switches on.
#define EXPECT_NAMED(name) \
  EXPECT_EQ(GrpcCodeName(static_cast<grpc::StatusCode>(GRPC_STATUS_##name)), #name)

TEST(GrpcCodeNameTest, NamesEveryCodeOfGrpcCore) {
  EXPECT_NAMED(OK);
  EXPECT_NAMED(CANCELLED);
  EXPECT_NAMED(UNKNOWN);
  EXPECT_NAMED(INVALID_ARGUMENT);
  EXPECT_NAMED(DEADLINE_EXCEEDED);
  EXPECT_NAMED(NOT_FOUND);
  EXPECT_NAMED(ALREADY_EXISTS);
  EXPECT_NAMED(PERMISSION_DENIED);
  EXPECT_NAMED(UNAUTHENTICATED);
  EXPECT_NAMED(RESOURCE_EXHAUSTED);
  EXPECT_NAMED(FAILED_PRECONDITION);
  EXPECT_NAMED(ABORTED);
  EXPECT_NAMED(OUT_OF_RANGE);
  EXPECT_NAMED(UNIMPLEMENTED);
  EXPECT_NAMED(INTERNAL);
  EXPECT_NAMED(UNAVAILABLE);
  EXPECT_NAMED(DATA_LOSS);
}

// The canonical codes are the numbers 0 to 16: each has a name of its own, and nothing else
// (DO_NOT_USE, 17, a negative number) has one.
TEST(GrpcCodeNameTest, EveryNumberFrom0To16HasADistinctNameAndNoOtherHasOne) {
  std::set<std::string, std::less<>> names;
  for (int number = 0; number <= 16; ++number) {
    const std::string_view name = GrpcCodeName(static_cast<grpc::StatusCode>(number));
    EXPECT_FALSE(name.empty()) << number;
    names.emplace(name);
  }
  EXPECT_EQ(names.size(), 17U);
  EXPECT_EQ(GrpcCodeName(grpc::StatusCode::DO_NOT_USE), "");
  EXPECT_EQ(GrpcCodeName(static_cast<grpc::StatusCode>(17)), "");
  EXPECT_EQ(GrpcCodeName(static_cast<grpc::StatusCode>(-2)), "");
}

}  // namespace
}  // namespace zermelo::rpc
