// Request bytes that do not parse (issue 14, finding C): gRPC 1.51 answers them UNIMPLEMENTED
// before the service runs; UnparsedRequestLogFactory gives them the service's call line, a
// metrics count and the request id in the trailers. Calls that parse are the service's alone.
#include "server/unparsed_request_log.h"

#include <chrono>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "server/forecast_cache.h"
#include "server/forecast_catalog.h"
#include "server/planner_service.h"
#include "server/server_config.h"
#include "server/work_queue.h"
#include "tests/server/log_capture.h"

namespace zermelo::server {
namespace {

// Counts CallDone per "method code"; the other events are not this test's.
class CallCounts final : public Metrics {
 public:
  void CallDone(std::string_view method, grpc::StatusCode code, double seconds) override {
    const std::lock_guard lock(mutex_);
    ++counts_[std::string(method) + " " + std::to_string(static_cast<int>(code))];
    EXPECT_GE(seconds, 0.0);
  }
  void Refused(Refusal /*reason*/) override {}
  void CacheLookup(bool /*hit*/) override {}
  void PlanDone(const core::MissionResult& /*result*/) override {}
  void OnForecastRead(double /*seconds*/, bool /*ok*/, std::size_t /*evicted*/) override {}

  int Count(const std::string& method, grpc::StatusCode code) {
    const std::lock_guard lock(mutex_);
    return counts_[method + " " + std::to_string(static_cast<int>(code))];
  }

 private:
  std::mutex mutex_;
  std::map<std::string, int> counts_;
};

// The service with the interceptor, as zermelo-server's main builds it.
class Server {
 public:
  explicit Server(Metrics* metrics) : queue_(2, 4), cache_(1 << 20) {
    service_ = std::make_unique<PlannerService>(config_, catalog_, &cache_, &queue_, metrics);
    grpc::ServerBuilder builder;
    builder.RegisterService(service_.get());
    std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> creators;
    creators.push_back(std::make_unique<UnparsedRequestLogFactory>(metrics));
    builder.experimental().SetInterceptorCreators(std::move(creators));
    server_ = builder.BuildAndStart();
    channel_ = server_->InProcessChannel(grpc::ChannelArguments());
  }
  ~Server() { server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5)); }
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  struct Answer {
    grpc::StatusCode code;
    std::string request_id;  // from the trailers
  };
  // `bytes` as the request of `method` ("ListForecasts"), with x-request-id `id`.
  Answer Call(const std::string& method, const std::string& bytes, const std::string& id) {
    grpc::GenericStub stub(channel_);
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    context.AddMetadata("x-request-id", id);
    grpc::Slice slice(bytes);
    const grpc::ByteBuffer request(&slice, 1);
    grpc::ByteBuffer response;
    std::promise<grpc::Status> done;
    stub.UnaryCall(&context, "/zermelo.v1.Planner/" + method, grpc::StubOptions(), &request,
                   &response, [&done](const grpc::Status& status) { done.set_value(status); });
    const grpc::Status status = done.get_future().get();
    std::string returned;
    for (const auto& [key, value] : context.GetServerTrailingMetadata()) {
      if (key == "x-request-id") returned.assign(value.data(), value.size());
    }
    return {status.error_code(), returned};
  }

 private:
  ServerConfig config_;
  ForecastCatalog catalog_;
  WorkQueue queue_;  // before the server: it must outlive Shutdown
  ForecastCache cache_;
  std::unique_ptr<PlannerService> service_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
};

// A field tag no message can have (field number 0x0fffffff..., wire type 7), then bytes.
const std::string kGarbage = "\xff\xff\xff\xff\x0f\x01\x02garbage";

TEST(UnparsedRequestLogTest, BytesThatDoNotParseAreLoggedCountedAndAnsweredWithTheirId) {
  test::LogCapture log;
  CallCounts metrics;
  Server server(&metrics);
  for (const std::string method : {"ListForecasts", "PlanMission"}) {
    const std::string id = "garbage-" + method;
    const Server::Answer answer = server.Call(method, kGarbage, id);
    EXPECT_EQ(answer.code, grpc::StatusCode::UNIMPLEMENTED) << method;
    EXPECT_EQ(answer.request_id, id) << method;
    const std::string line = log.WaitForLine("request_id=" + id);
    EXPECT_TRUE(line.starts_with("info rpc method=" + method)) << line;
    EXPECT_NE(line.find("code=UNIMPLEMENTED"), std::string::npos) << line;
    EXPECT_NE(line.find("the request bytes are not a " + method + " request message"),
              std::string::npos)
        << line;
    EXPECT_EQ(metrics.Count(method, grpc::StatusCode::UNIMPLEMENTED), 1) << method;
  }
}

TEST(UnparsedRequestLogTest, CallsThatParseHaveTheServicesLineOnly) {
  test::LogCapture log;
  CallCounts metrics;
  Server server(&metrics);
  const Server::Answer answer = server.Call("ListForecasts", "", "parsed-call");
  EXPECT_EQ(answer.code, grpc::StatusCode::OK);
  EXPECT_FALSE(log.WaitForLine("request_id=parsed-call").empty());
  // The service logs its line before gRPC has the status: a second line would be there by now.
  server.Call("ListForecasts", "", "a-later-call");
  EXPECT_FALSE(log.WaitForLine("request_id=a-later-call").empty());
  const std::vector<std::string> lines = log.LinesWith("request_id=parsed-call");
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(lines[0].find("not a ListForecasts request message"), std::string::npos) << lines[0];
  EXPECT_EQ(metrics.Count("ListForecasts", grpc::StatusCode::OK), 2);
}

}  // namespace
}  // namespace zermelo::server
