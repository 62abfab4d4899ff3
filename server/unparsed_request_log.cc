#include "server/unparsed_request_log.h"

#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <grpcpp/server_context.h>
#include <spdlog/spdlog.h>

#include "server/log_format.h"
#include "server/request_id.h"
#include "server/status_mapping.h"

namespace zermelo::server {
namespace {

using grpc::experimental::InterceptionHookPoints;

// "/zermelo.v1.Planner/PlanMission" -> "PlanMission", as the service's lines name it.
std::string_view ShortMethod(std::string_view full) {
  const std::size_t slash = full.rfind('/');
  return slash == std::string_view::npos ? full : full.substr(slash + 1);
}

class UnparsedRequestLog final : public grpc::experimental::Interceptor {
 public:
  UnparsedRequestLog(grpc::experimental::ServerRpcInfo* info, Metrics* metrics)
      : info_(info), metrics_(metrics), started_(std::chrono::steady_clock::now()) {}

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::POST_RECV_MESSAGE) &&
        methods->GetRecvMessage() == nullptr) {
      unparsed_ = true;
    }
    if (unparsed_ && methods->QueryInterceptionHookPoint(InterceptionHookPoints::PRE_SEND_STATUS)) {
      Log(methods);
    }
    methods->Proceed();
  }

 private:
  void Log(grpc::experimental::InterceptorBatchMethods* methods) const {
    const std::string_view method = ShortMethod(info_->method());
    const grpc::Status status = methods->GetSendStatus();
    const RequestId id = TakeRequestId(info_->server_context()->client_metadata());
    methods->GetSendTrailingMetadata()->emplace(kRequestIdKey, id.id);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    std::vector<LogField> fields = {
        LogField::Text("method", std::string(method)),
        LogField::Text("request_id", id.id),
        LogField::Text("code", std::string(CodeName(status.error_code()))),
        LogField::Number("duration_ms", seconds * 1000.0, 1),
        LogField::Text("peer", info_->server_context()->peer()),
        LogField::Text("error", "the request bytes are not a " + std::string(method) +
                                    " request message (gRPC answered " +
                                    std::string(CodeName(status.error_code())) + ")")};
    const ScopedLogFields scope(std::move(fields));
    spdlog::info("rpc");
    metrics_->CallDone(method, status.error_code(), seconds);
  }

  grpc::experimental::ServerRpcInfo* info_;
  Metrics* metrics_;
  std::chrono::steady_clock::time_point started_;
  bool unparsed_ = false;
};

}  // namespace

grpc::experimental::Interceptor* UnparsedRequestLogFactory::CreateServerInterceptor(
    grpc::experimental::ServerRpcInfo* info) {
  // gRPC owns the interceptor and deletes it when the call ends.
  return new UnparsedRequestLog(info, metrics_);  // NOLINT(cppcoreguidelines-owning-memory)
}

}  // namespace zermelo::server
