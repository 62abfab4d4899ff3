// The service config every `zermelo` channel carries (gRFC A2, A6): round_robin over all the
// addresses --server names; unary calls wait for a ready server (within their deadline) and are
// retried on UNAVAILABLE. The streaming calls are not retried by gRPC: a stream is retried once by
// hand, and only before its first message (client/stream_retry.h).
#pragma once

#include <string>

namespace zermelo::client {

// Retries of one unary call: 4 attempts, backoff from 0.1 s growing 2x up to 1 s (randomized by
// gRPC), so a call survives a replica that stops or restarts under it.
inline constexpr int kUnaryMaxAttempts = 4;

// The JSON for grpc::ChannelArguments::SetServiceConfigJSON. Every unary call (ListForecasts,
// SampleCurrents, LoadForecast, Health/Check) gets the retry policy. Only ListForecasts and
// SampleCurrents get waitForReady, which waits for a server up to the call's deadline: load has
// no deadline by default (it would wait for ever), and `zermelo health` is a probe that must
// answer UNAVAILABLE at once when no server is up.
std::string DefaultServiceConfigJson();

}  // namespace zermelo::client
