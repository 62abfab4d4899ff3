#include "server/metrics_listener.h"

#include <exception>
#include <utility>
#include <vector>

#include <prometheus/exposer.h>

#include "server/listen_failure.h"

namespace zermelo::server {

MetricsListener::MetricsListener(std::unique_ptr<prometheus::Exposer> exposer,
                                 std::shared_ptr<prometheus::Collectable> metrics, int port)
    : exposer_(std::move(exposer)), metrics_(std::move(metrics)), port_(port) {}

MetricsListener::~MetricsListener() = default;

core::Result<std::unique_ptr<MetricsListener>> MetricsListener::Start(
    const std::string& address, std::shared_ptr<prometheus::Collectable> metrics) {
  std::unique_ptr<prometheus::Exposer> exposer;
  try {
    exposer = std::make_unique<prometheus::Exposer>(address);
  } catch (const std::exception&) {
    // civetweb says only "null context ... Possible problem binding to port".
    return core::Unavailable("cannot listen on " + address + ": " + DescribeListenFailure(address));
  }
  const std::vector<int> ports = exposer->GetListeningPorts();
  if (ports.empty()) {
    return core::Unavailable("cannot listen on " + address + ": civetweb bound no port");
  }
  exposer->RegisterCollectable(metrics);
  return std::unique_ptr<MetricsListener>(
      new MetricsListener(std::move(exposer), std::move(metrics), ports.front()));
}

}  // namespace zermelo::server
