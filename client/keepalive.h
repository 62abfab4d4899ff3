// The CLI's HTTP/2 keepalive: during a long plan with nothing on the wire (a forecast loading,
// a load balancer that dropped the connection), a ping every kKeepaliveTimeMs finds a dead
// connection within kKeepaliveTimeoutMs more, instead of waiting for the deadline. It must not
// ping more often than zermelo-server accepts (--min-client-ping-interval, 30 s by default;
// gRPC's default is 5 minutes): a server sends GOAWAY too_many_pings to a client that does.
#pragma once

#include <grpcpp/support/channel_arguments.h>

namespace zermelo::client {

inline constexpr int kKeepaliveTimeMs = 60 * 1000;
inline constexpr int kKeepaliveTimeoutMs = 20 * 1000;

// Sets keepalive on `arguments`: pings only while a call is open (the CLI has no idle channels),
// and without gRPC's limit of two pings between data frames.
void SetKeepalive(grpc::ChannelArguments* arguments);

}  // namespace zermelo::client
