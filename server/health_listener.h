// HealthListener: a second, plaintext grpc::Server that serves only grpc.health.v1.Health (no
// TLS, no token, no Planner, no reflection), for probes that cannot send credentials (kubelet's
// gRPC probes, Docker's HEALTHCHECK) when the main port requires TLS and a token. main() keeps its
// status in step with the main server's: NOT_SERVING until the preload list is loaded, and again
// from SIGTERM on. It reveals only that status.
#pragma once

#include <memory>
#include <string>

#include <grpcpp/generic/async_generic_service.h>
#include <grpcpp/grpcpp.h>

#include "core/common/status.h"

namespace zermelo::server {

class HealthListener {
 public:
  // Listens on `address` (host:port, [v6]:port; port 0 takes a free one), NOT_SERVING. UNAVAILABLE
  // saying why when it cannot ("cannot listen on ...: address in use (...)").
  static core::Result<std::unique_ptr<HealthListener>> Start(const std::string& address);
  ~HealthListener();  // Shutdown()
  HealthListener(const HealthListener&) = delete;
  HealthListener& operator=(const HealthListener&) = delete;
  HealthListener(HealthListener&&) = delete;
  HealthListener& operator=(HealthListener&&) = delete;

  int port() const { return port_; }
  // true: the server ("") and zermelo.v1.Planner are SERVING; false: every service NOT_SERVING.
  void SetServing(bool serving);
  // Stops at once (a health check has nothing to drain; Watch streams end); idempotent.
  void Shutdown();

 private:
  HealthListener() = default;

  // Answers UNIMPLEMENTED to every method but health's; with no service of its own the server
  // would have no callback queue to serve the (callback) health service on.
  grpc::CallbackGenericService unimplemented_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  bool shut_down_ = false;
};

}  // namespace zermelo::server
