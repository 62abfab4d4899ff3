#include "server/listen_failure.h"

#include <cerrno>
#include <system_error>

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

namespace zermelo::server {
namespace {

std::string BindError(int error) {
  switch (error) {
    case EADDRINUSE:
      return "address in use (another process listens on this port)";
    case EADDRNOTAVAIL:
      return "not an address of this host";
    case EACCES:
      return "permission denied (ports below 1024 need privileges)";
    default:
      return std::error_code(error, std::generic_category()).message();
  }
}

}  // namespace

std::string DescribeListenFailure(const std::string& listen_address) {
  const std::size_t colon = listen_address.rfind(':');
  if (colon == std::string::npos) return "not host:port";
  std::string host = listen_address.substr(0, colon);
  const std::string port = listen_address.substr(colon + 1);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int rc =
          getaddrinfo(host.empty() ? nullptr : host.c_str(), port.c_str(), &hints, &found);
      rc != 0) {
    return "cannot resolve host '" + host + "': " + gai_strerror(rc);
  }
  std::string reason;
  for (const addrinfo* address = found; address != nullptr && reason.empty();
       address = address->ai_next) {
    const int fd = socket(address->ai_family, address->ai_socktype, address->ai_protocol);
    if (fd < 0) continue;
    const int on = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof(on));
    // bind, then listen, as gRPC does: either can report the conflict.
    if (bind(fd, address->ai_addr, address->ai_addrlen) != 0 || ::listen(fd, 1) != 0) {
      reason = BindError(errno);
    }
    close(fd);
  }
  freeaddrinfo(found);
  return reason.empty() ? "the address is free now: see gRPC's log line above for the cause"
                        : reason;
}

}  // namespace zermelo::server
