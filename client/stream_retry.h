// The one retry of a streaming call (PlanMission, OptimizeDeparture). gRPC's retry policy is
// left to the unary calls (client/service_config.h): here the rule is explicit and visible to
// the user. A stream that fails UNAVAILABLE before its first message has done nothing the user
// saw, so it is sent once more, on a new call, which round_robin gives to the next server. Once
// a message has arrived, it is not retried: the work is shown as running, and a replay would
// start it again from nothing.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include <grpcpp/support/status.h>

namespace zermelo::client {

// How one call of a stream ended.
struct StreamAttempt {
  grpc::Status status;
  bool got_message = false;  // at least one message arrived before the status
};

// Runs `attempt` (one whole call, on its own ClientContext); if it ends UNAVAILABLE with no
// message, writes a one-line note naming `call` to `err` and runs it once more. The status
// returned is the last attempt's; its message tells when an UNAVAILABLE was not retried (the
// stream had started) or was already retried once.
grpc::Status CallStreamRetryingOnce(const std::string& call,
                                    const std::function<StreamAttempt()>& attempt,
                                    std::ostream& err);

}  // namespace zermelo::client
