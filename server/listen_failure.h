// Why the server could not listen on its address. gRPC's BuildAndStart says only that it failed;
// an operator needs the cause ("address in use": another server holds the port).
#pragma once

#include <string>

namespace zermelo::server {

// Binds a socket to `listen_address` (host:port or [v6]:port) the way gRPC does (SO_REUSEADDR, no
// SO_REUSEPORT) and says why that fails: "address in use (another process listens on this
// port)", "not an address of this host", "permission denied (ports below 1024 need privileges)",
// "cannot resolve host '...': ...", or the system's words for any other error. When the bind
// succeeds the cause is elsewhere, and it says so.
std::string DescribeListenFailure(const std::string& listen_address);

}  // namespace zermelo::server
