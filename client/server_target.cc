#include "client/server_target.h"

#include <algorithm>
#include <array>
#include <optional>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include "client/exit_codes.h"

namespace zermelo::client {
namespace {

constexpr std::array<std::string_view, 5> kSchemes = {"dns", "ipv4", "ipv6", "unix",
                                                      "unix-abstract"};
constexpr const char* kForms =
    "HOST:PORT, HOST:PORT,HOST:PORT,... or a gRPC target (dns:///HOST:PORT, ipv4:///A:P,B:P, "
    "ipv6:///[A]:P, unix:PATH, unix-abstract:NAME)";

struct HostPort {
  std::string host;  // without the brackets of [IPv6]
  std::string port;  // empty when absent and allowed
};

[[noreturn]] void Refuse(const std::string& text, const std::string& reason) {
  throw UsageError("--server: '" + text + "' " + reason + "; give " + kForms);
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(',', begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

bool IsIpv4(const std::string& host) {
  in_addr address{};
  return inet_pton(AF_INET, host.c_str(), &address) == 1;
}

bool IsIpv6(const std::string& host) {
  in6_addr address{};
  return inet_pton(AF_INET6, host.c_str(), &address) == 1;
}

// `entry` is the piece of `text` being read; errors quote both when they differ.
HostPort ParseHostPort(const std::string& text, const std::string& entry, bool port_required) {
  const std::string where = entry == text ? "" : " (in '" + text + "')";
  if (entry.empty()) Refuse(text, "has an empty address");
  HostPort parsed;
  std::string rest;
  if (entry.front() == '[') {
    const std::size_t close = entry.find(']');
    if (close == std::string::npos) Refuse(entry, "opens '[' without a closing ']'" + where);
    parsed.host = entry.substr(1, close - 1);
    if (!IsIpv6(parsed.host)) Refuse(entry, "has no IPv6 address inside [...]" + where);
    rest = entry.substr(close + 1);
    if (!rest.empty() && rest.front() != ':') Refuse(entry, "has text after ']'" + where);
  } else {
    const std::size_t colon = entry.find(':');
    if (colon != std::string::npos && entry.find(':', colon + 1) != std::string::npos) {
      Refuse(entry, "looks like a bare IPv6 address: put it in brackets, [::1]:50051" + where);
    }
    parsed.host = entry.substr(0, colon);
    rest = colon == std::string::npos ? "" : entry.substr(colon);
  }
  if (parsed.host.empty()) Refuse(entry, "has no host before the port" + where);
  if (parsed.host.find_first_of(" \t/@?#") != std::string::npos) {
    Refuse(entry, "is not a host name or address" + where);
  }
  if (rest.empty()) {
    if (port_required) Refuse(entry, "has no port (HOST:PORT)" + where);
    return parsed;
  }
  parsed.port = rest.substr(1);
  const bool digits = !parsed.port.empty() && parsed.port.size() <= 5 &&
                      parsed.port.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoi(parsed.port) < 1 || std::stoi(parsed.port) > 65535) {
    Refuse(entry, "has port '" + parsed.port + "', not a number 1..65535" + where);
  }
  return parsed;
}

struct Addresses {
  std::vector<std::string> ipv4;
  std::vector<std::string> ipv6;
};

void AddOnce(std::vector<std::string>* list, std::string address) {
  if (std::find(list->begin(), list->end(), address) == list->end()) {
    list->push_back(std::move(address));
  }
}

// The numeric addresses of `host` (a name or an address), by family.
Addresses Resolve(const std::string& text, const std::string& host) {
  Addresses addresses;
  if (IsIpv4(host)) {
    addresses.ipv4.push_back(host);
    return addresses;
  }
  if (IsIpv6(host)) {
    addresses.ipv6.push_back(host);
    return addresses;
  }
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0) {
    Refuse(text, "names '" + host + "', which does not resolve (" + gai_strerror(rc) + ")");
  }
  for (const addrinfo* info = found; info != nullptr; info = info->ai_next) {
    std::array<char, INET6_ADDRSTRLEN> buffer{};
    // NOLINTBEGIN(cppcoreguidelines-pro-type-reinterpret-cast): the sockaddr API
    if (info->ai_family == AF_INET &&
        inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(info->ai_addr)->sin_addr,
                  buffer.data(), buffer.size()) != nullptr) {
      AddOnce(&addresses.ipv4, buffer.data());
    } else if (info->ai_family == AF_INET6 &&
               inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6*>(info->ai_addr)->sin6_addr,
                         buffer.data(), buffer.size()) != nullptr) {
      AddOnce(&addresses.ipv6, buffer.data());
    }
    // NOLINTEND(cppcoreguidelines-pro-type-reinterpret-cast)
  }
  freeaddrinfo(found);
  return addresses;
}

// A comma-separated list as one ipv4:/// or ipv6:/// target, its addresses in random order:
// round_robin sends a process's first call to the first server that connects, which would
// otherwise be the first listed for every process.
std::string ListTarget(const std::string& text, const std::vector<HostPort>& entries) {
  std::vector<std::string> ipv4;
  std::vector<std::string> ipv6;
  bool all_ipv4 = true;
  bool all_ipv6 = true;
  for (const HostPort& entry : entries) {
    const Addresses found = Resolve(text, entry.host);
    all_ipv4 = all_ipv4 && !found.ipv4.empty();
    all_ipv6 = all_ipv6 && !found.ipv6.empty();
    for (const std::string& address : found.ipv4) AddOnce(&ipv4, address + ":" + entry.port);
    for (const std::string& address : found.ipv6) {
      AddOnce(&ipv6, "[" + address + "]:" + entry.port);
    }
  }
  if (!all_ipv4 && !all_ipv6) {
    Refuse(text, "mixes IPv4-only and IPv6-only hosts: one channel dials one family");
  }
  std::vector<std::string>& chosen = all_ipv4 ? ipv4 : ipv6;
  std::random_device seed;
  std::mt19937 random(seed());
  std::shuffle(chosen.begin(), chosen.end(), random);
  std::string target = all_ipv4 ? "ipv4:///" : "ipv6:///";
  for (std::size_t i = 0; i < chosen.size(); ++i) target += (i == 0 ? "" : ",") + chosen[i];
  return target;
}

std::optional<std::string_view> SchemeOf(const std::string& text) {
  for (const std::string_view scheme : kSchemes) {
    if (text.size() > scheme.size() && text.compare(0, scheme.size(), scheme) == 0 &&
        text[scheme.size()] == ':') {
      return scheme;
    }
  }
  return std::nullopt;
}

void CheckUri(const std::string& text, std::string_view scheme) {
  std::string rest = text.substr(scheme.size() + 1);
  if (scheme == "unix" || scheme == "unix-abstract") {
    if (rest.empty() || rest == "//" || rest == "///") Refuse(text, "names no socket");
    return;
  }
  // dns:[//AUTHORITY/]HOST[:PORT]; ipv4:[///]A:P[,A:P...]
  if (rest.rfind("//", 0) == 0) {
    const std::size_t slash = rest.find('/', 2);
    if (slash == std::string::npos) Refuse(text, "has no '/' after the authority");
    rest = rest.substr(slash + 1);
  }
  if (rest.empty()) Refuse(text, "names no address");
  if (scheme == "dns") {
    (void)ParseHostPort(text, rest, /*port_required=*/false);
    return;
  }
  for (const std::string& entry : SplitCommas(rest)) {
    const HostPort parsed = ParseHostPort(text, entry, /*port_required=*/true);
    const bool right_family = scheme == "ipv4" ? IsIpv4(parsed.host) : IsIpv6(parsed.host);
    if (!right_family) {
      Refuse(text, "lists '" + entry + "', not a numeric " + std::string(scheme) + " address");
    }
  }
}

}  // namespace

ServerTarget ParseServerTarget(const std::string& text) {
  if (text.empty()) Refuse(text, "is empty");
  if (const std::optional<std::string_view> scheme = SchemeOf(text)) {
    CheckUri(text, *scheme);
    return {text, ""};
  }
  if (const std::size_t colon_slashes = text.find("://"); colon_slashes != std::string::npos) {
    Refuse(text, "has scheme '" + text.substr(0, colon_slashes) + "', which zermelo does not dial");
  }
  const std::vector<std::string> pieces = SplitCommas(text);
  std::vector<HostPort> entries;
  entries.reserve(pieces.size());
  for (const std::string& piece : pieces) {
    entries.push_back(ParseHostPort(text, piece, /*port_required=*/true));
  }
  if (entries.size() == 1) return {text, ""};
  return {ListTarget(text, entries), pieces.front()};
}

}  // namespace zermelo::client
