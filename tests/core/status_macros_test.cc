#include "core/common/status_macros.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

// Counts its calls, so that a test sees how often the macro evaluated it.
struct Source {
  int calls = 0;
  Status Check(Status status) {
    ++calls;
    return status;
  }
  template <typename T>
  Result<T> Get(Result<T> result) {
    ++calls;
    return result;
  }
};

Status Forward(Source& source, Status status, bool& reached_end) {
  RETURN_IF_ERROR(source.Check(std::move(status)));
  reached_end = true;
  return OkStatus();
}

TEST(ReturnIfErrorTest, PropagatesTheErrorAndStops) {
  Source source;
  bool reached_end = false;
  const Status status = Forward(source, NotFound("forecast x.nc"), reached_end);
  EXPECT_EQ(status.code(), StatusCode::kNotFound);
  EXPECT_EQ(status.message(), "forecast x.nc");
  EXPECT_FALSE(reached_end);
  EXPECT_EQ(source.calls, 1);
}

TEST(ReturnIfErrorTest, PassesOkOnEvaluatingOnce) {
  Source source;
  bool reached_end = false;
  EXPECT_TRUE(Forward(source, OkStatus(), reached_end).ok());
  EXPECT_TRUE(reached_end);
  EXPECT_EQ(source.calls, 1);
}

// From a function returning Result<T>, and with a Result<U> as the checked expression.
Result<std::string> CheckResult(Source& source, Result<int> input) {
  RETURN_IF_ERROR(source.Get(std::move(input)));
  return std::string("passed");
}

TEST(ReturnIfErrorTest, TakesAResultIntoAResultFunction) {
  Source source;
  const Result<std::string> error = CheckResult(source, OutOfRange("t0 before the forecast"));
  ASSERT_FALSE(error.ok());
  EXPECT_EQ(error.status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(error.status().message(), "t0 before the forecast");
  const Result<std::string> passed = CheckResult(source, 3);
  ASSERT_TRUE(passed.ok());
  EXPECT_EQ(*passed, "passed");
  EXPECT_EQ(source.calls, 2);
}

// A move-only value: the macro can only move it, never copy it.
Result<std::unique_ptr<int>> Unwrap(Source& source, Result<std::unique_ptr<int>> input) {
  ASSIGN_OR_RETURN(std::unique_ptr<int> value, source.Get(std::move(input)));
  *value += 1;
  return value;
}

TEST(AssignOrReturnTest, MovesTheValueIn) {
  Source source;
  auto owned = std::make_unique<int>(41);
  const int* const address = owned.get();
  const Result<std::unique_ptr<int>> result = Unwrap(source, std::move(owned));
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(**result, 42);
  EXPECT_EQ(result->get(), address);  // the same object, moved rather than rebuilt
  EXPECT_EQ(source.calls, 1);
}

TEST(AssignOrReturnTest, PropagatesTheErrorAndStops) {
  Source source;
  const Result<std::unique_ptr<int>> result =
      Unwrap(source, Result<std::unique_ptr<int>>(InvalidArgument("speed_mps: -1")));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(result.status().message(), "speed_mps: -1");
  EXPECT_EQ(source.calls, 1);
}

// Two in one scope (distinct hidden names), into an existing variable, with a comma in the
// expression (a template argument list), from a function returning Status.
Status AssignTwice(Source& source, std::vector<int>& out) {
  ASSIGN_OR_RETURN(const int first, source.Get(Result<int>(1)));
  std::pair<int, int> second{0, 0};
  ASSIGN_OR_RETURN(second, source.Get<std::pair<int, int>>(std::pair<int, int>(2, 3)));
  out = {first, second.first, second.second};
  return OkStatus();
}

TEST(AssignOrReturnTest, TwoInOneScopeAndIntoAnExistingVariable) {
  Source source;
  std::vector<int> out;
  ASSERT_TRUE(AssignTwice(source, out).ok());
  EXPECT_EQ(out, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(source.calls, 2);
}

}  // namespace
}  // namespace zermelo::core
