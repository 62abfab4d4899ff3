// MetricsListener: /metrics over plain HTTP for Prometheus to scrape (prometheus-cpp's Exposer on
// civetweb, two threads of its own). Plaintext and without authentication: it serves counts and
// latencies, never request contents. Any other path answers 404.
#pragma once

#include <memory>
#include <string>

#include <prometheus/collectable.h>

#include "core/common/status.h"

namespace prometheus {
class Exposer;
}  // namespace prometheus

namespace zermelo::server {

class MetricsListener {
 public:
  // Serves `metrics` at /metrics on `address`: IPv4 host:port or a host name and port (Debian's
  // civetweb is built without IPv6); port 0 takes a free one. UNAVAILABLE saying why when it
  // cannot listen ("cannot listen on 127.0.0.1:9464: address in use (...)").
  static core::Result<std::unique_ptr<MetricsListener>> Start(
      const std::string& address, std::shared_ptr<prometheus::Collectable> metrics);
  ~MetricsListener();  // stops serving (joins civetweb's threads)
  MetricsListener(const MetricsListener&) = delete;
  MetricsListener& operator=(const MetricsListener&) = delete;
  MetricsListener(MetricsListener&&) = delete;
  MetricsListener& operator=(MetricsListener&&) = delete;

  int port() const { return port_; }  // the port bound (the one asked for, unless it was 0)

 private:
  MetricsListener(std::unique_ptr<prometheus::Exposer> exposer,
                  std::shared_ptr<prometheus::Collectable> metrics, int port);

  std::unique_ptr<prometheus::Exposer> exposer_;
  std::shared_ptr<prometheus::Collectable> metrics_;  // the exposer holds only a weak pointer
  int port_;
};

}  // namespace zermelo::server
