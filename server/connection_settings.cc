#include "server/connection_settings.h"

#include <climits>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>

namespace zermelo::server {
namespace {

// A week: the longest a setting may be (gRPC takes milliseconds as an int, about 24 days).
constexpr double kMaxSettingS = 7 * 86400;
constexpr double kAgeGraceMarginS = 60;

int Milliseconds(double seconds) {
  return static_cast<int>(std::lround(seconds * 1000));
}

core::Status OutOfRange(const char* field, const char* flag, double value, const char* range) {
  std::ostringstream message;
  message << field << " (--" << flag << "): " << value << " s is outside the allowed range "
          << range;
  return core::InvalidArgument(message.str());
}

}  // namespace

double ConnectionSettings::ResolvedAgeGrace(double max_deadline_s) const {
  return max_connection_age_grace_s.value_or(max_deadline_s + kAgeGraceMarginS);
}

core::Status ConnectionSettings::Validate(double max_deadline_s) const {
  // Written so that NaN fails too.
  const auto in = [](double value, double low, double high) {
    return value >= low && value <= high;
  };
  for (const auto& [value, field, flag, allow_zero] :
       {std::tuple{keepalive_time_s, "keepalive_time_s", "keepalive-time", true},
        std::tuple{max_connection_idle_s, "max_connection_idle_s", "max-connection-idle", true},
        std::tuple{max_connection_age_s, "max_connection_age_s", "max-connection-age", true},
        std::tuple{keepalive_timeout_s, "keepalive_timeout_s", "keepalive-timeout", false},
        std::tuple{min_client_ping_interval_s, "min_client_ping_interval_s",
                   "min-client-ping-interval", false}}) {
    if (!(in(value, 1, kMaxSettingS) || (allow_zero && value == 0))) {
      return OutOfRange(field, flag, value,
                        allow_zero ? "0 (never) or 1 to 604800 s" : "1 to 604800 s");
    }
  }
  const double grace = ResolvedAgeGrace(max_deadline_s);
  if (!in(grace, 0, kMaxSettingS)) {
    return OutOfRange("max_connection_age_grace_s", "max-connection-age-grace", grace,
                      "0 to 604800 s");
  }
  if (max_connection_age_s > 0 && grace <= max_deadline_s) {
    std::ostringstream message;
    message << "max_connection_age_grace_s (--max-connection-age-grace): " << grace
            << " s must exceed --max-deadline (" << max_deadline_s
            << " s), or a plan running when its connection reaches --max-connection-age is cut "
               "(or turn connection age off: --max-connection-age 0)";
    return core::InvalidArgument(message.str());
  }
  return core::OkStatus();
}

void AddConnectionFlags(CLI::App& app, ConnectionSettings* settings,
                        const std::function<CLI::Option*(CLI::Option*)>& env) {
  env(app.add_option("--keepalive-time", settings->keepalive_time_s,
                     "seconds: ping a connection that has been quiet this long (0 = never)")
          ->type_name("FLOAT (s)")
          ->capture_default_str());
  env(app.add_option("--keepalive-timeout", settings->keepalive_timeout_s,
                     "seconds: close a connection whose ping is not answered within this")
          ->type_name("FLOAT (s)")
          ->capture_default_str());
  env(app.add_option("--min-client-ping-interval", settings->min_client_ping_interval_s,
                     "seconds: clients pinging more often get GOAWAY too_many_pings (the "
                     "zermelo CLI pings every 60 s)")
          ->type_name("FLOAT (s)")
          ->capture_default_str());
  env(app.add_option("--max-connection-idle", settings->max_connection_idle_s,
                     "seconds: close a connection without calls for this long (0 = never)")
          ->type_name("FLOAT (s)")
          ->capture_default_str());
  env(app.add_option("--max-connection-age", settings->max_connection_age_s,
                     "seconds: ask clients to reconnect (rebalance) after this (0 = never)")
          ->type_name("FLOAT (s)")
          ->capture_default_str());
  env(app.add_option_function<double>(
             "--max-connection-age-grace",
             [settings](const double& seconds) { settings->max_connection_age_grace_s = seconds; },
             "seconds running calls may go on past --max-connection-age; must exceed the deadline "
             "cap (max-deadline) [default: that cap + 60]")
          ->type_name("FLOAT (s)"));
}

void ApplyConnectionSettings(const ConnectionSettings& settings, double max_deadline_s,
                             grpc::ServerBuilder* builder) {
  const int keepalive_ms =
      settings.keepalive_time_s > 0 ? Milliseconds(settings.keepalive_time_s) : INT_MAX;
  builder->AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, keepalive_ms);
  builder->AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS,
                              Milliseconds(settings.keepalive_timeout_s));
  // Pings on connections without calls: the server's own keep idle connections open through a load
  // balancer, and clients' are accepted (at the interval below) rather than counted as abuse.
  builder->AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  // Without these gRPC stops its own keepalive pings after two without data, or spaces them by
  // 5 minutes, past the load balancers' idle timeouts.
  builder->AddChannelArgument(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  builder->AddChannelArgument(GRPC_ARG_HTTP2_MIN_SENT_PING_INTERVAL_WITHOUT_DATA_MS, keepalive_ms);
  builder->AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS,
                              Milliseconds(settings.min_client_ping_interval_s));
  if (settings.max_connection_idle_s > 0) {
    builder->AddChannelArgument(GRPC_ARG_MAX_CONNECTION_IDLE_MS,
                                Milliseconds(settings.max_connection_idle_s));
  }
  if (settings.max_connection_age_s > 0) {
    builder->AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_MS,
                                Milliseconds(settings.max_connection_age_s));
    builder->AddChannelArgument(GRPC_ARG_MAX_CONNECTION_AGE_GRACE_MS,
                                Milliseconds(settings.ResolvedAgeGrace(max_deadline_s)));
  }
}

}  // namespace zermelo::server
