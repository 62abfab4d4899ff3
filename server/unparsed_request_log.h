// A log line (and a metrics count) for a call whose request bytes do not parse as the method's
// request message. gRPC 1.51's callback server answers such a call itself: a failed Deserialize
// leaves the handler without a reactor, so it finishes the call UNIMPLEMENTED with an empty
// message before any method of the service runs (grpcpp/impl/codegen/server_callback_handlers.h,
// "if deserialization or reactor creator failed"). The one place the application sees it is a
// server interceptor: at POST_RECV_MESSAGE the received message is nullptr.
//
// The line is the service's call line ("rpc method=PlanMission request_id=... code=UNIMPLEMENTED
// duration_ms=... peer=... error=..."), and the call counts in Metrics::CallDone like any other.
// The request id is the client's x-request-id when acceptable, else a new one; it is returned in
// the trailers, as for every call.
#pragma once

#include <grpcpp/support/server_interceptor.h>

#include "server/metrics.h"

namespace zermelo::server {

class UnparsedRequestLogFactory final
    : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  // `metrics` must outlive the server.
  explicit UnparsedRequestLogFactory(Metrics* metrics) : metrics_(metrics) {}
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override;

 private:
  Metrics* metrics_;
};

}  // namespace zermelo::server
