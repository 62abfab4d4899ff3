// How zermelo-server keeps its HTTP/2 connections alive and retires them: keepalive pings, the
// pings it accepts from clients, and connection idle time and age (gRFC A8, A9). The defaults
// suit plans of up to 10 minutes behind an L4 load balancer:
//  - keepalive 120 s: under the idle timeouts load balancers cut quiet connections at (AWS NLB
//    350 s, Azure 240 s), so an idle connection survives and a dead client is found in minutes;
//  - clients may ping every 30 s (the CLI pings every 60 s); a client pinging faster is sent
//    GOAWAY too_many_pings after two strikes;
//  - a connection idle (no calls) for 15 min, or 30 min old, is sent GOAWAY: clients reconnect,
//    through the balancer to the least loaded replica, so load rebalances after scaling;
//  - a GOAWAY for age lets running calls finish for the grace period, which defaults to
//    --max-deadline + 60 s: no call outlives --max-deadline, so a running plan is never cut.
#pragma once

#include <functional>
#include <optional>

#include "core/common/status.h"

namespace CLI {  // NOLINT(readability-identifier-naming): CLI11's own name
class App;
class Option;
}  // namespace CLI

namespace grpc {
class ServerBuilder;
}  // namespace grpc

namespace zermelo::server {

// Durations in seconds, like --max-deadline and --grace-period; 0 turns off what says so.
struct ConnectionSettings {
  double keepalive_time_s = 120;           // ping a quiet connection this often; 0 = never
  double keepalive_timeout_s = 20;         // close it when a ping is not answered by then
  double min_client_ping_interval_s = 30;  // shortest ping interval clients may use
  double max_connection_idle_s = 900;      // GOAWAY a connection without calls; 0 = never
  double max_connection_age_s = 1800;      // GOAWAY a connection this old; 0 = never
  std::optional<double> max_connection_age_grace_s;  // unset: max_deadline_s + 60

  // The grace period for calls on a connection past its age.
  double ResolvedAgeGrace(double max_deadline_s) const;
  // INVALID_ARGUMENT naming the field and its flag, the range and the value; the grace must
  // exceed `max_deadline_s` (--max-deadline) while connection age is on.
  core::Status Validate(double max_deadline_s) const;
};

// Adds --keepalive-time, --keepalive-timeout, --min-client-ping-interval, --max-connection-idle,
// --max-connection-age and --max-connection-age-grace, each passed through `env` (which gives
// it its ZERMELO_* variable).
void AddConnectionFlags(CLI::App& app, ConnectionSettings* settings,
                        const std::function<CLI::Option*(CLI::Option*)>& env);

// Sets the channel arguments (GRPC_ARG_KEEPALIVE_*, GRPC_ARG_HTTP2_*PING*,
// GRPC_ARG_MAX_CONNECTION_*) on `builder`.
void ApplyConnectionSettings(const ConnectionSettings& settings, double max_deadline_s,
                             grpc::ServerBuilder* builder);

}  // namespace zermelo::server
