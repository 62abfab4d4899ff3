#include "server/health_listener.h"

#include <chrono>
#include <utility>
#include <vector>

#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/impl/server_builder_option.h>
#include <grpcpp/impl/server_builder_plugin.h>

#include "server/listen_failure.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::server {
namespace {

// Drops the builder's plugins: linking gRPC's reflection library adds its plugin to every
// server, and this one must serve health alone.
class NoPlugins final : public grpc::ServerBuilderOption {
 public:
  void UpdateArguments(grpc::ChannelArguments* /*args*/) override {}
  void UpdatePlugins(std::vector<std::unique_ptr<grpc::ServerBuilderPlugin>>* plugins) override {
    plugins->clear();
  }
};

}  // namespace

HealthListener::~HealthListener() {
  Shutdown();
}

core::Result<std::unique_ptr<HealthListener>> HealthListener::Start(const std::string& address) {
  grpc::EnableDefaultHealthCheckService(true);  // process-wide; main's server has it on too
  std::unique_ptr<HealthListener> listener(new HealthListener());
  grpc::ServerBuilder builder;
  builder.SetOption(std::make_unique<NoPlugins>());
  // As for the main port: without this a second server could share a busy port.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddListeningPort(address, grpc::InsecureServerCredentials(), &listener->port_);
  builder.RegisterCallbackGenericService(&listener->unimplemented_);
  listener->server_ = builder.BuildAndStart();
  if (!listener->server_ || listener->port_ == 0) {
    listener->shut_down_ = true;  // nothing to shut down
    return core::Unavailable("cannot listen on " + address + ": " + DescribeListenFailure(address));
  }
  listener->server_->GetHealthCheckService()->SetServingStatus(false);
  return listener;
}

void HealthListener::SetServing(bool serving) {
  grpc::HealthCheckServiceInterface* health = server_->GetHealthCheckService();
  if (serving) {
    health->SetServingStatus(v1::Planner::service_full_name(), true);
    health->SetServingStatus(true);
  } else {
    health->SetServingStatus(false);
  }
}

void HealthListener::Shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  server_->Shutdown(std::chrono::system_clock::now());
}

}  // namespace zermelo::server
