// waitForReady (client/service_config.h) holds a call until a server is ready or the call's
// deadline passes, so "no server could be reached" would end as DEADLINE_EXCEEDED (exit 5) after
// the whole deadline. This channel interceptor gives such a call the status it means: UNAVAILABLE
// (exit 3), when the deadline passed while the channel had no ready connection.
#pragma once

#include <memory>

#include <grpcpp/support/client_interceptor.h>

namespace zermelo::client {

// For grpc::experimental::CreateCustomChannelWithInterceptors. A DEADLINE_EXCEEDED call whose
// channel is not READY when the status arrives becomes UNAVAILABLE "no server was reachable
// before the deadline ..."; every other status is left as it is (a slow answer from a connected
// server stays DEADLINE_EXCEEDED).
std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>
MakeUnreachableStatusFactory();

}  // namespace zermelo::client
