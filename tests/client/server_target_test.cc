// --server's forms (client/server_target.h): what each becomes as a gRPC target, and the
// refusals, each naming --server and the reason.
#include "client/server_target.h"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "client/exit_codes.h"

namespace zermelo::client {
namespace {

// The entries of an ipv4:/// or ipv6:/// target, sorted (a list's order is shuffled).
std::vector<std::string> Entries(const std::string& uri, const std::string& scheme) {
  EXPECT_EQ(uri.rfind(scheme, 0), 0U) << uri;
  std::vector<std::string> entries;
  std::string rest = uri.substr(scheme.size());
  std::size_t begin = 0;
  while (begin <= rest.size()) {
    const std::size_t comma = rest.find(',', begin);
    entries.push_back(
        rest.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  std::sort(entries.begin(), entries.end());
  return entries;
}

TEST(ServerTargetTest, OneAddressIsDialledAsGiven) {
  for (const std::string text :
       {"127.0.0.1:50051", "localhost:50051", "[::1]:50051", "zermelo.example.org:443"}) {
    const ServerTarget target = ParseServerTarget(text);
    EXPECT_EQ(target.uri, text);
    EXPECT_EQ(target.authority, "") << text;
  }
}

TEST(ServerTargetTest, TargetUrisPassThrough) {
  for (const std::string text :
       {"dns:///zermelo-headless.ocean.svc.cluster.local:50051", "dns:localhost:50051",
        "dns://8.8.8.8/zermelo.example.org:443", "ipv4:///127.0.0.1:1,127.0.0.2:2",
        "ipv4:127.0.0.1:1", "ipv6:///[::1]:1,[::1]:2", "unix:/run/zermelo.sock",
        "unix:///run/zermelo.sock", "unix-abstract:zermelo"}) {
    const ServerTarget target = ParseServerTarget(text);
    EXPECT_EQ(target.uri, text);
    EXPECT_EQ(target.authority, "") << text;
  }
}

TEST(ServerTargetTest, NumericListBecomesOneIpv4Target) {
  const ServerTarget target = ParseServerTarget("127.0.0.1:7001,127.0.0.2:7002,10.1.2.3:7003");
  EXPECT_EQ(Entries(target.uri, "ipv4:///"),
            (std::vector<std::string>{"10.1.2.3:7003", "127.0.0.1:7001", "127.0.0.2:7002"}));
  EXPECT_EQ(target.authority, "127.0.0.1:7001");
}

TEST(ServerTargetTest, Ipv6ListBecomesOneIpv6Target) {
  const ServerTarget target = ParseServerTarget("[::1]:7001,[fd00::5]:7002");
  EXPECT_EQ(Entries(target.uri, "ipv6:///"),
            (std::vector<std::string>{"[::1]:7001", "[fd00::5]:7002"}));
  EXPECT_EQ(target.authority, "[::1]:7001");
}

TEST(ServerTargetTest, NamesInAListAreResolvedHere) {
  // localhost is 127.0.0.1 (and maybe ::1): every entry has an IPv4 address, so IPv4.
  const ServerTarget target = ParseServerTarget("localhost:7001,127.0.0.2:7002");
  EXPECT_EQ(Entries(target.uri, "ipv4:///"),
            (std::vector<std::string>{"127.0.0.1:7001", "127.0.0.2:7002"}));
  EXPECT_EQ(target.authority, "localhost:7001") << "TLS checks the first name";
}

TEST(ServerTargetTest, RepeatedAddressIsDialledOnce) {
  EXPECT_EQ(ParseServerTarget("127.0.0.1:7001,127.0.0.1:7001").uri, "ipv4:///127.0.0.1:7001");
}

TEST(ServerTargetTest, ListOrderIsShuffledPerParse) {
  std::set<std::string> firsts;
  for (int i = 0; i < 60; ++i) {
    const std::string uri = ParseServerTarget("127.0.0.1:1,127.0.0.1:2,127.0.0.1:3").uri;
    firsts.insert(uri.substr(0, uri.find(',')));
  }
  // Each of 3 first entries with chance 1/3: all 60 alike has probability 3^-59.
  EXPECT_GT(firsts.size(), 1U);
}

TEST(ServerTargetTest, MalformedValuesNameTheFlagAndTheReason) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "is empty"},
      {"localhost", "has no port"},
      {"127.0.0.1:", "not a number 1..65535"},
      {"127.0.0.1:0", "not a number 1..65535"},
      {"127.0.0.1:65536", "not a number 1..65535"},
      {"127.0.0.1:http", "not a number 1..65535"},
      {":50051", "has no host"},
      {"::1:50051", "put it in brackets"},
      {"[::1:50051", "without a closing ']'"},
      {"[127.0.0.1]:5", "no IPv6 address inside"},
      {"[::1]x", "text after ']'"},
      {"127.0.0.1:1,,127.0.0.1:2", "empty address"},
      {"127.0.0.1:1,", "empty address"},
      {"127.0.0.1:1,localhost", "has no port"},
      {"http://zermelo:80", "scheme 'http'"},
      {"xds:///zermelo", "scheme 'xds'"},
      {"ipv4:///localhost:1", "not a numeric ipv4 address"},
      {"ipv4:///127.0.0.1", "has no port"},
      {"ipv6:///127.0.0.1:5", "not a numeric ipv6 address"},
      {"ipv4:", "names no address"},
      {"dns:///", "names no address"},
      {"dns://8.8.8.8", "no '/' after the authority"},
      {"unix:", "names no socket"},
      {"zermelo.invalid:1,127.0.0.1:2", "'zermelo.invalid', which does not resolve"},
      {"[::1]:1,127.0.0.1:2", "mixes IPv4-only and IPv6-only"},
      {"host name:1", "not a host name or address"},
  };
  for (const auto& [text, reason] : cases) {
    try {
      (void)ParseServerTarget(text);
      ADD_FAILURE() << "'" << text << "' was accepted";
    } catch (const UsageError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("--server: ", 0), 0U) << message;
      EXPECT_NE(message.find(reason), std::string::npos) << text << ": " << message;
    }
  }
}

}  // namespace
}  // namespace zermelo::client
