#include "server/metrics.h"

namespace zermelo::server {
namespace {

class NullMetrics final : public Metrics {
 public:
  void CallDone(std::string_view /*method*/, grpc::StatusCode /*code*/,
                double /*seconds*/) override {}
  void Refused(Refusal /*reason*/) override {}
  void CacheLookup(bool /*hit*/) override {}
  void PlanDone(const core::MissionResult& /*result*/) override {}
  void OnForecastRead(double /*seconds*/, bool /*ok*/, std::size_t /*evicted*/) override {}
};

}  // namespace

Metrics& NoMetrics() {
  static NullMetrics none;
  return none;
}

}  // namespace zermelo::server
