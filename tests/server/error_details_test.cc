// The details of the service's errors as a client reads them: google.rpc.Status decoded from the
// binary details of the status that crossed the channel.
#include "server/error_details.h"

#include <limits>
#include <optional>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "tests/server/service_fixture.h"
#include "tests/support/rtofs_mission.h"

namespace zermelo::server {
namespace {

using test::InProcessServer;
using test::JetP1;

struct Details {
  google::rpc::Status status;
  std::optional<google::rpc::ErrorInfo> info;
  std::optional<google::rpc::BadRequest> bad_request;
  std::optional<google::rpc::RetryInfo> retry;
};

Details Decode(const grpc::Status& status) {
  Details out;
  EXPECT_TRUE(out.status.ParseFromString(status.error_details())) << "no google.rpc.Status";
  EXPECT_EQ(out.status.code(), static_cast<int>(status.error_code()));
  EXPECT_EQ(out.status.message(), status.error_message());
  for (const google::protobuf::Any& any : out.status.details()) {
    if (any.Is<google::rpc::ErrorInfo>()) {
      EXPECT_FALSE(out.info) << "one ErrorInfo";
      any.UnpackTo(&out.info.emplace());
    } else if (any.Is<google::rpc::BadRequest>()) {
      EXPECT_FALSE(out.bad_request) << "one BadRequest";
      any.UnpackTo(&out.bad_request.emplace());
    } else if (any.Is<google::rpc::RetryInfo>()) {
      EXPECT_FALSE(out.retry) << "one RetryInfo";
      any.UnpackTo(&out.retry.emplace());
    } else {
      ADD_FAILURE() << "unexpected detail " << any.type_url();
    }
  }
  EXPECT_TRUE(out.info) << "ErrorInfo on every error";
  if (out.info) {
    EXPECT_EQ(out.info->domain(), "zermelo.v1");
  }
  return out;
}

// The one field a status's BadRequest names ("" without one).
std::string ViolatedField(const grpc::Status& status) {
  const Details details = Decode(status);
  if (!details.bad_request) return "";
  EXPECT_EQ(details.bad_request->field_violations_size(), 1);
  if (details.bad_request->field_violations_size() < 1) return "";
  EXPECT_EQ(details.bad_request->field_violations(0).description(), status.error_message());
  return details.bad_request->field_violations(0).field();
}

TEST(ErrorDetailsTest, ABadFieldOfTheRequestIsNamedByItsProtoPath) {
  InProcessServer server;
  v1::MissionRequest mission = JetP1();
  mission.mutable_start()->mutable_frame()->set_x(std::numeric_limits<double>::quiet_NaN());
  const test::PlanStream bad = test::Plan(server.stub(), mission);
  ASSERT_EQ(bad.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(ViolatedField(bad.status), "mission.start.frame.x") << bad.status.error_message();
  EXPECT_EQ(Decode(bad.status).info->reason(), "INVALID_FIELD");

  mission = JetP1();
  mission.set_speed_mps(-1.0);
  const test::PlanStream slow = test::Plan(server.stub(), mission);
  ASSERT_EQ(slow.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(ViolatedField(slow.status), "mission.speed_mps") << slow.status.error_message();
}

TEST(ErrorDetailsTest, AFieldCoreRefusesIsNamedByItsProtoPath) {
  InProcessServer server;
  v1::MissionRequest mission = JetP1();
  mission.add_goals()->mutable_frame()->set_x(50.0);  // the jet's x runs 0..10
  const test::PlanStream outside = test::Plan(server.stub(), mission);
  ASSERT_EQ(outside.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  ASSERT_EQ(outside.status.error_message().rfind("goals[1]: ", 0), 0U)
      << "core's own check: " << outside.status.error_message();
  EXPECT_EQ(ViolatedField(outside.status), "mission.goals[1]");
}

// A forecast mission: a longitude past 180 (the conversion's check) and a goal outside the
// forecast's area (core's, OUT_OF_RANGE).
TEST(ErrorDetailsTest, GeographicFieldsAreNamedByTheirProtoPath) {
  if (!test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  InProcessServer server;
  v1::MissionRequest m = test_support::RtofsStraitMission();

  v1::MissionRequest east = m;
  east.mutable_start()->mutable_geo()->set_lon_deg(200.0);
  const test::PlanStream bad = test::Plan(server.stub(), east);
  ASSERT_EQ(bad.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(ViolatedField(bad.status), "mission.start.geo.lon_deg") << bad.status.error_message();

  v1::MissionRequest outside = m;
  outside.mutable_goals(0)->mutable_geo()->set_lon_deg(-140.0);
  const test::PlanStream far = test::Plan(server.stub(), outside);
  ASSERT_EQ(far.status.error_code(), grpc::StatusCode::OUT_OF_RANGE) << far.status.error_message();
  EXPECT_EQ(ViolatedField(far.status), "mission.goals[0]") << far.status.error_message();
  EXPECT_EQ(Decode(far.status).info->reason(), "OUTSIDE_FORECAST");
}

TEST(ErrorDetailsTest, AWindowFieldIsNamedBelowTheRequest) {
  InProcessServer server;
  v1::OptimizeDepartureRequest request;
  *request.mutable_mission() = JetP1();
  request.mutable_window()->mutable_begin()->set_field_time(0.0);
  request.mutable_window()->mutable_end()->set_field_time(4.0);
  request.mutable_window()->mutable_step()->set_field_time(-1.0);
  grpc::ClientContext context;
  auto reader = server.stub().OptimizeDeparture(&context, request);
  v1::OptimizeDepartureEvent event;
  while (reader->Read(&event)) {
  }
  const grpc::Status status = reader->Finish();
  ASSERT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
  EXPECT_EQ(ViolatedField(status), "window.step") << status.error_message();
}

TEST(ErrorDetailsTest, AFullQueueSaysWhenToRetry) {
  InProcessServer server(InProcessServer::DefaultConfig(), 1, 0);
  ASSERT_TRUE(server.queue().TryReserve()) << "the test holds the only slot";
  const test::PlanStream refused = test::Plan(server.stub(), JetP1());
  server.queue().SubmitReserved([] {});
  ASSERT_EQ(refused.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED)
      << refused.status.error_message();
  const Details details = Decode(refused.status);
  ASSERT_TRUE(details.retry);
  EXPECT_EQ(details.retry->retry_delay().seconds(), kRetryDelay.count());
  EXPECT_GT(details.retry->retry_delay().seconds(), 0);
  EXPECT_EQ(details.info->reason(), "QUEUE_FULL");
  EXPECT_FALSE(details.bad_request) << "no field is at fault";
}

TEST(ErrorDetailsTest, AnUnknownForecastHasItsReason) {
  InProcessServer server;
  grpc::ClientContext context;
  v1::GetForecastRequest request;
  request.set_id("no-such-forecast");
  v1::Forecast forecast;
  const grpc::Status status = server.stub().GetForecast(&context, request, &forecast);
  ASSERT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND) << status.error_message();
  const Details details = Decode(status);
  EXPECT_EQ(details.info->reason(), "FORECAST_NOT_FOUND");
  EXPECT_FALSE(details.retry);

  v1::MissionRequest mission = JetP1();
  mission.set_forecast_id("no-such-forecast");
  const test::PlanStream plan = test::Plan(server.stub(), mission);
  ASSERT_EQ(plan.status.error_code(), grpc::StatusCode::NOT_FOUND) << plan.status.error_message();
  EXPECT_EQ(Decode(plan.status).info->reason(), "FORECAST_NOT_FOUND");
}

TEST(ErrorDetailsTest, ReasonsAreUpperSnakeForEveryCode) {
  const std::regex upper_snake("[A-Z][A-Z0-9_]*");
  for (int code = 1; code <= 16; ++code) {
    for (const bool field : {false, true}) {
      const std::string reason(ErrorReason(static_cast<grpc::StatusCode>(code), field));
      EXPECT_TRUE(std::regex_match(reason, upper_snake)) << code << ": " << reason;
      EXPECT_LE(reason.size(), 63U) << "ErrorInfo's bound";
    }
  }
}

TEST(ErrorDetailsTest, DetailsAlreadyThereAndOkAreLeftAlone) {
  EXPECT_TRUE(WithErrorDetails(grpc::Status::OK, nullptr).error_details().empty());
  const grpc::Status busy =
      WithErrorDetails({grpc::StatusCode::RESOURCE_EXHAUSTED, "busy"}, nullptr, kQueueFullReason);
  const grpc::Status again = WithErrorDetails(busy, nullptr);
  EXPECT_EQ(again.error_details(), busy.error_details());
  EXPECT_EQ(Decode(again).info->reason(), "QUEUE_FULL");
}

}  // namespace
}  // namespace zermelo::server
