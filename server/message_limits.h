// The bound on what one call sends, so that no request can make an answer that a client cannot
// receive or that the server must hold while a slow client reads it.
#pragma once

#include <cstddef>

namespace zermelo::server {

// gRPC's default receive limit (4 MiB): every client with default settings can receive every
// answer. The server builder sets it as the max send message size, and results are measured
// against it before they are queued, so one that would exceed it fails with a status naming the
// cause rather than being built, held and then dropped by gRPC.
inline constexpr std::size_t kMaxSendMessageBytes = std::size_t{4} << 20;

}  // namespace zermelo::server
