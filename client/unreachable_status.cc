#include "client/unreachable_status.h"

#include <string>

#include <grpcpp/impl/channel_interface.h>
#include <grpcpp/support/interceptor.h>
#include <grpcpp/support/status.h>

namespace zermelo::client {
namespace {

std::string StateName(grpc_connectivity_state state) {
  switch (state) {
    case GRPC_CHANNEL_IDLE:
      return "the connection is idle";
    case GRPC_CHANNEL_CONNECTING:
      return "still connecting";
    case GRPC_CHANNEL_READY:
      return "connected";
    case GRPC_CHANNEL_TRANSIENT_FAILURE:
      return "every connection attempt failed";
    case GRPC_CHANNEL_SHUTDOWN:
      return "the channel is shut down";
  }
  return "connection state " + std::to_string(static_cast<int>(state));
}

class UnreachableStatus final : public grpc::experimental::Interceptor {
 public:
  explicit UnreachableStatus(grpc::ChannelInterface* channel) : channel_(channel) {}

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(
            grpc::experimental::InterceptionHookPoints::POST_RECV_STATUS)) {
      grpc::Status* status = methods->GetRecvStatus();
      if (status != nullptr && status->error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) {
        const grpc_connectivity_state state = channel_->GetState(/*try_to_connect=*/false);
        if (state != GRPC_CHANNEL_READY) {
          *status =
              grpc::Status(grpc::StatusCode::UNAVAILABLE,
                           "no server was reachable before the deadline: " + StateName(state) +
                               " (`zermelo health` shows why at once)");
        }
      }
    }
    methods->Proceed();
  }

 private:
  grpc::ChannelInterface* channel_;
};

class UnreachableStatusFactory final
    : public grpc::experimental::ClientInterceptorFactoryInterface {
 public:
  grpc::experimental::Interceptor* CreateClientInterceptor(
      grpc::experimental::ClientRpcInfo* info) override {
    // gRPC owns and deletes the interceptor at the end of the call.
    return new UnreachableStatus(info->channel());  // NOLINT(cppcoreguidelines-owning-memory)
  }
};

}  // namespace

std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>
MakeUnreachableStatusFactory() {
  return std::make_unique<UnreachableStatusFactory>();
}

}  // namespace zermelo::client
