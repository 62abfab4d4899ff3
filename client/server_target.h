// What --server (env ZERMELO_SERVER) may name, as the gRPC target the channel dials: one
// HOST:PORT, a comma-separated list of them (one channel over all, balanced by round_robin:
// client/service_config.h), or a gRPC target URI (dns:///, ipv4:///, ipv6:///, unix:,
// unix-abstract:).
#pragma once

#include <string>

namespace zermelo::client {

struct ServerTarget {
  std::string uri;  // what grpc::CreateCustomChannel dials
  // For a list: its first HOST:PORT, the name TLS checks in every server's certificate (the
  // target of a list would otherwise be the whole list). Empty: gRPC's default.
  std::string authority;
};

// One HOST:PORT (a name, an IPv4 address, or [IPv6]) is dialled as given: gRPC resolves the
// name, and round_robin spreads calls over all its addresses. A list of numeric addresses
// becomes ipv4:///A:P,B:P (or ipv6:///[A]:P,...). A list with names is resolved here, once
// (getaddrinfo), into such a target: IPv4 if every entry has an IPv4 address, else IPv6. A
// list's addresses are shuffled, so that separate processes start on different servers. A URI
// is checked for a known scheme and a non-empty address (ipv4:/ipv6: lists entry by entry).
// Throws UsageError naming --server and the reason.
ServerTarget ParseServerTarget(const std::string& text);

}  // namespace zermelo::client
