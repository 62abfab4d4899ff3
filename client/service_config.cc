#include "client/service_config.h"

namespace zermelo::client {

std::string DefaultServiceConfigJson() {
  // Durations are proto3 JSON strings ("0.1s"); retryableStatusCodes are code names.
  const std::string retry = R"("retryPolicy": {
        "maxAttempts": )" + std::to_string(kUnaryMaxAttempts) +
                            R"(,
        "initialBackoff": "0.1s",
        "maxBackoff": "1s",
        "backoffMultiplier": 2,
        "retryableStatusCodes": ["UNAVAILABLE"]
      })";
  return R"({
  "loadBalancingConfig": [{"round_robin": {}}],
  "methodConfig": [
    {
      "name": [
        {"service": "zermelo.v1.Planner", "method": "ListForecasts"},
        {"service": "zermelo.v1.Planner", "method": "GetForecast"},
        {"service": "zermelo.v1.Planner", "method": "SampleCurrents"}
      ],
      "waitForReady": true,
      )" +
         retry + R"(
    },
    {
      "name": [
        {"service": "zermelo.v1.Planner", "method": "LoadForecast"},
        {"service": "grpc.health.v1.Health", "method": "Check"}
      ],
      )" +
         retry + R"(
    }
  ]
})";
}

}  // namespace zermelo::client
