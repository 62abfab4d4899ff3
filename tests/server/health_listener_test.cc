// HealthListener: a plaintext server of grpc.health.v1.Health alone, whose status follows
// SetServing, and that refuses a busy port with the cause.
#include "server/health_listener.h"

#include <chrono>
#include <future>
#include <memory>
#include <string>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "grpc/health/v1/health.grpc.pb.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::server {
namespace {

using grpc::health::v1::HealthCheckRequest;
using grpc::health::v1::HealthCheckResponse;

std::string Address(int port) {
  return "127.0.0.1:" + std::to_string(port);
}

std::shared_ptr<grpc::Channel> Plaintext(int port) {
  return grpc::CreateChannel(Address(port), grpc::InsecureChannelCredentials());
}

// The status of `service` ("" for the server), or the call's error code.
std::string Check(const std::shared_ptr<grpc::Channel>& channel, const std::string& service) {
  auto stub = grpc::health::v1::Health::NewStub(channel);
  HealthCheckRequest request;
  request.set_service(service);
  HealthCheckResponse response;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  const grpc::Status status = stub->Check(&context, request, &response);
  if (!status.ok()) return "error " + std::to_string(status.error_code());
  return HealthCheckResponse::ServingStatus_Name(response.status());
}

// The status code of an empty call of `method`.
grpc::StatusCode CallCode(const std::shared_ptr<grpc::Channel>& channel,
                          const std::string& method) {
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  grpc::Slice nothing("");  // an empty message (a default ByteBuffer is no message at all)
  const grpc::ByteBuffer request(&nothing, 1);
  grpc::ByteBuffer response;
  std::promise<grpc::Status> done;
  stub.UnaryCall(&context, method, grpc::StubOptions(), &request, &response,
                 [&done](const grpc::Status& status) { done.set_value(status); });
  return done.get_future().get().error_code();
}

constexpr const char* kReflection =
    "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo";

TEST(HealthListenerTest, StatusFollowsSetServing) {
  core::Result<std::unique_ptr<HealthListener>> started = HealthListener::Start("127.0.0.1:0");
  ASSERT_TRUE(started.ok()) << started.status().message();
  HealthListener& listener = **started;
  ASSERT_GT(listener.port(), 0);
  const auto channel = Plaintext(listener.port());
  EXPECT_EQ(Check(channel, ""), "NOT_SERVING");

  listener.SetServing(true);
  EXPECT_EQ(Check(channel, ""), "SERVING");
  EXPECT_EQ(Check(channel, "zermelo.v1.Planner"), "SERVING");

  listener.SetServing(false);
  EXPECT_EQ(Check(channel, ""), "NOT_SERVING");
  EXPECT_EQ(Check(channel, "zermelo.v1.Planner"), "NOT_SERVING");
}

TEST(HealthListenerTest, ServesNothingButHealth) {
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  // The control: a server built like main's has reflection, so the call below can tell.
  zermelo::v1::Planner::CallbackService planner;
  grpc::ServerBuilder builder;
  int control_port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &control_port);
  builder.RegisterService(&planner);
  const std::unique_ptr<grpc::Server> control = builder.BuildAndStart();
  ASSERT_TRUE(control && control_port > 0);
  EXPECT_NE(CallCode(Plaintext(control_port), kReflection), grpc::StatusCode::UNIMPLEMENTED);

  core::Result<std::unique_ptr<HealthListener>> started = HealthListener::Start("127.0.0.1:0");
  ASSERT_TRUE(started.ok()) << started.status().message();
  const auto channel = Plaintext((*started)->port());
  EXPECT_EQ(CallCode(channel, kReflection), grpc::StatusCode::UNIMPLEMENTED);
  EXPECT_EQ(CallCode(channel, "/zermelo.v1.Planner/ListForecasts"),
            grpc::StatusCode::UNIMPLEMENTED);
  EXPECT_EQ(CallCode(channel, "/grpc.health.v1.Health/Check"), grpc::StatusCode::OK);
  control->Shutdown(std::chrono::system_clock::now());
}

TEST(HealthListenerTest, ABusyPortIsRefusedWithItsCause) {
  core::Result<std::unique_ptr<HealthListener>> first = HealthListener::Start("127.0.0.1:0");
  ASSERT_TRUE(first.ok()) << first.status().message();
  const std::string address = Address((*first)->port());
  core::Result<std::unique_ptr<HealthListener>> second = HealthListener::Start(address);
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code(), core::StatusCode::kUnavailable);
  EXPECT_EQ(second.status().message(), "cannot listen on " + address +
                                           ": address in use (another process listens on this "
                                           "port)");
  EXPECT_EQ(Check(Plaintext((*first)->port()), ""), "NOT_SERVING") << "the first still answers";
}

}  // namespace
}  // namespace zermelo::server
