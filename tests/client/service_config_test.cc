// The channel's default service config (client/service_config.h), read back as JSON: which
// methods wait and retry, and that the streams are left to the CLI's own rule.
#include "client/service_config.h"

#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace zermelo::client {
namespace {

using nlohmann::json;

TEST(ServiceConfigTest, RoundRobinWaitsAndRetriesForUnaryCallsOnly) {
  const json config = json::parse(DefaultServiceConfigJson());
  EXPECT_EQ(config["loadBalancingConfig"], json::parse(R"([{"round_robin": {}}])"));

  std::set<std::string> retried;
  std::set<std::string> waiting;
  for (const json& method_config : config["methodConfig"]) {
    for (const json& name : method_config["name"]) {
      const std::string method =
          name["service"].get<std::string>() + "/" + name["method"].get<std::string>();
      if (method_config.value("waitForReady", false)) waiting.insert(method);
      if (!method_config.contains("retryPolicy")) continue;
      retried.insert(method);
      const json& policy = method_config["retryPolicy"];
      EXPECT_GE(policy["maxAttempts"].get<int>(), 3);
      EXPECT_LE(policy["maxAttempts"].get<int>(), 5);
      EXPECT_EQ(policy["maxAttempts"].get<int>(), kUnaryMaxAttempts);
      EXPECT_EQ(policy["initialBackoff"], "0.1s");
      EXPECT_EQ(policy["maxBackoff"], "1s");
      EXPECT_GT(policy["backoffMultiplier"].get<double>(), 1.0);
      EXPECT_EQ(policy["retryableStatusCodes"], json::parse(R"(["UNAVAILABLE"])"));
    }
  }
  EXPECT_EQ(retried, (std::set<std::string>{
                         "zermelo.v1.Planner/ListForecasts", "zermelo.v1.Planner/GetForecast",
                         "zermelo.v1.Planner/SampleCurrents", "zermelo.v1.Planner/LoadForecast",
                         "grpc.health.v1.Health/Check"}));
  EXPECT_EQ(waiting, (std::set<std::string>{"zermelo.v1.Planner/ListForecasts",
                                            "zermelo.v1.Planner/GetForecast",
                                            "zermelo.v1.Planner/SampleCurrents"}));
}

}  // namespace
}  // namespace zermelo::client
