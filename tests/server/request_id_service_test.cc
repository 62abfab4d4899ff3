// Request ids through the in-process PlannerService: the client's x-request-id comes back in the
// trailing metadata (unary and streaming calls) and names the call's log line; a missing or
// unacceptable one is replaced by a generated id, and the log says so.
#include <regex>
#include <string>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "tests/server/log_capture.h"
#include "tests/server/service_fixture.h"

namespace zermelo::server {
namespace {

using test::InProcessServer;

const std::regex kGeneratedId("[0-9a-f]{32}");

std::string TrailingRequestId(const grpc::ClientContext& context) {
  const auto& trailers = context.GetServerTrailingMetadata();
  const auto found = trailers.find("x-request-id");
  if (found == trailers.end()) return "<none>";
  return {found->second.data(), found->second.size()};
}

TEST(RequestIdServiceTest, TheClientsIdComesBackAndNamesTheLogLine) {
  test::LogCapture log;
  InProcessServer server;
  grpc::ClientContext context;
  context.AddMetadata("x-request-id", "ops-ticket-17");
  v1::ListForecastsResponse response;
  ASSERT_TRUE(server.stub().ListForecasts(&context, {}, &response).ok());
  EXPECT_EQ(TrailingRequestId(context), "ops-ticket-17");
  const std::string line = log.WaitForLine("request_id=ops-ticket-17");
  EXPECT_NE(line.find("info rpc method=ListForecasts request_id=ops-ticket-17 code=OK"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find(" duration_ms="), std::string::npos) << line;
  EXPECT_NE(line.find(" peer="), std::string::npos) << line;
}

TEST(RequestIdServiceTest, AMissingIdIsGeneratedAndReturned) {
  test::LogCapture log;
  InProcessServer server;
  grpc::ClientContext context;
  v1::LoadForecastRequest request;
  request.set_id("no-such-forecast");
  v1::LoadForecastResponse response;
  const grpc::Status status = server.stub().LoadForecast(&context, request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  const std::string id = TrailingRequestId(context);
  EXPECT_TRUE(std::regex_match(id, kGeneratedId)) << id;
  const std::string line = log.WaitForLine("request_id=" + id);
  EXPECT_NE(line.find("method=LoadForecast"), std::string::npos) << line;
  EXPECT_NE(line.find("code=NOT_FOUND"), std::string::npos) << line;

  // Each call gets its own.
  grpc::ClientContext again;
  (void)server.stub().LoadForecast(&again, request, &response);
  EXPECT_NE(TrailingRequestId(again), id);
}

TEST(RequestIdServiceTest, StreamsReturnTheIdToo) {
  test::LogCapture log;
  InProcessServer server;
  {  // Refused at once (no window): the stream ends with its status and the id.
    grpc::ClientContext context;
    context.AddMetadata("x-request-id", "stream-refused");
    v1::OptimizeDepartureRequest request;
    *request.mutable_mission() = test::JetP1();
    auto reader = server.stub().OptimizeDeparture(&context, request);
    v1::OptimizeDepartureEvent event;
    while (reader->Read(&event)) {
    }
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_EQ(TrailingRequestId(context), "stream-refused");
  }
  {  // Run on a worker: a small plan that streams events, then OK.
    grpc::ClientContext context;
    context.AddMetadata("x-request-id", "stream-planned");
    v1::PlanMissionRequest request;
    *request.mutable_mission() = test::JetP1();
    request.mutable_mission()->set_grid_spacing_m(0.8);
    auto reader = server.stub().PlanMission(&context, request);
    v1::PlanMissionEvent event;
    bool result = false;
    while (reader->Read(&event)) result = result || event.has_result();
    const grpc::Status status = reader->Finish();
    EXPECT_TRUE(status.ok()) << status.error_message();
    EXPECT_TRUE(result);
    EXPECT_EQ(TrailingRequestId(context), "stream-planned");
  }
  EXPECT_NE(log.WaitForLine("request_id=stream-planned").find("method=PlanMission"),
            std::string::npos);
}

TEST(RequestIdServiceTest, AnUnacceptableIdIsReplacedAndTheLogSaysSo) {
  test::LogCapture log;
  InProcessServer server;
  grpc::ClientContext context;
  context.AddMetadata("x-request-id", std::string(129, 'z'));
  v1::ListForecastsResponse response;
  ASSERT_TRUE(server.stub().ListForecasts(&context, {}, &response).ok());
  const std::string id = TrailingRequestId(context);
  EXPECT_TRUE(std::regex_match(id, kGeneratedId)) << id;
  const std::string warning = log.WaitForLine("x-request-id was ignored");
  EXPECT_NE(warning.find("longer than 128 bytes (got 129)"), std::string::npos) << warning;
  EXPECT_NE(warning.find("request_id=" + id), std::string::npos) << warning;
  EXPECT_EQ(warning.find(std::string(129, 'z')), std::string::npos) << warning;
  EXPECT_FALSE(log.WaitForLine("rpc method=ListForecasts request_id=" + id).empty());
}

}  // namespace
}  // namespace zermelo::server
