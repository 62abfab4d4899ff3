// The real zermelo-server's plaintext side listeners: --health-listen (grpc.health.v1 alone, no
// credentials, its status following the main server's) and --metrics-listen (/metrics over
// HTTP), beside a main port that wants TLS and a bearer token; and their startup errors.
#include <array>
#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "tests/server/temp_dir.h"
#include "tests/support/binary_paths.h"
#include "tests/support/child_process.h"
#include "tests/support/test_pem.h"

namespace zermelo::server {
namespace {

using test_support::ChildExit;
using test_support::ChildProcess;
using test_support::ChildRun;
using test_support::RunChild;
using test_util::TempDir;

constexpr const char* kListening = "zermelo-server listening on ";
constexpr const char* kHealthListening = "zermelo-server health listening on ";
constexpr const char* kMetricsListening = "zermelo-server metrics listening on ";

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// HOST:PORT after `prefix` at the start of a line of `out`; empty when absent.
std::string AddressAfter(const std::string& out, const std::string& prefix) {
  std::size_t at = out.rfind("\n" + prefix);
  at = out.starts_with(prefix) ? 0 : (at == std::string::npos ? at : at + 1);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + prefix.size();
  return out.substr(begin, out.find('\n', begin) - begin);
}

int PortOf(const std::string& address) {
  return std::stoi(address.substr(address.rfind(':') + 1));
}

// GET `path` from 127.0.0.1:`port` over HTTP/1.0: the whole response (status line, headers,
// body), or empty when the connection fails.
std::string HttpGet(int port, const std::string& path) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string response;
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the sockets API
  if (connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0) {
    const std::string request = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
    if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) ==
        static_cast<ssize_t>(request.size())) {
      std::array<char, 4096> buffer{};
      for (ssize_t got = 0; (got = recv(fd, buffer.data(), buffer.size(), 0)) > 0;) {
        response.append(buffer.data(), static_cast<std::size_t>(got));
      }
    }
  }
  close(fd);
  return response;
}

class SideListenersProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(dir_.path().empty());
    const test_support::PemPair pair = test_support::SelfSignedLocalhost();
    ASSERT_FALSE(pair.certificate.empty());
    cert_ = dir_.Write("server.crt", pair.certificate).string();
    key_ = dir_.Write("server.key", pair.private_key).string();
    tokens_ = dir_.Write("tokens", "side-listener-token\n").string();
  }

  // A server whose main port wants TLS and a token, with both side listeners on free ports;
  // the test fails unless it prints all three addresses and reports serving.
  std::unique_ptr<ChildProcess> StartServer(const std::string& name,
                                            const std::vector<std::string>& flags = {}) {
    std::vector<std::string> argv = {test_paths::ServerBinary(),
                                     "--listen",
                                     "127.0.0.1:0",
                                     "--tls-cert",
                                     cert_,
                                     "--tls-key",
                                     key_,
                                     "--token-file",
                                     tokens_,
                                     "--health-listen",
                                     "127.0.0.1:0",
                                     "--metrics-listen",
                                     "127.0.0.1:0"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    auto server = std::make_unique<ChildProcess>(argv, dir_.path(), name);
    EXPECT_TRUE(server->started());
    EXPECT_TRUE(server->WaitForStdout(kMetricsListening)) << server->Stderr();
    EXPECT_TRUE(server->WaitForStderr("serving")) << server->Stderr();
    return server;
  }

  // `zermelo health` in plaintext, without a token: 0 SERVING, 4 not serving.
  ChildRun Health(const std::string& address) {
    return RunChild({test_paths::ClientBinary(), "health", "--server", address}, dir_.path(),
                    "health");
  }

  // The CLI's flags for the main port.
  std::vector<std::string> Credentials() const {
    return {"--tls", "--ca", cert_, "--tls-name", "localhost", "--token-file", tokens_};
  }

  ChildRun RunServer(const std::vector<std::string>& flags) {
    std::vector<std::string> argv = {test_paths::ServerBinary()};
    argv.insert(argv.end(), flags.begin(), flags.end());
    return RunChild(argv, dir_.path(), "run");
  }

  TempDir dir_;
  std::string cert_, key_, tokens_;
};

TEST_F(SideListenersProcessTest, HealthNeedsNoCredentialsAndMetricsCountThePlan) {
  const auto server = StartServer("tls");
  const std::string out = server->Stdout();
  EXPECT_TRUE(out.starts_with(kListening)) << "the main line comes first: " << out;
  const std::string main = AddressAfter(out, kListening);
  const std::string health = AddressAfter(out, kHealthListening);
  const std::string metrics = AddressAfter(out, kMetricsListening);
  ASSERT_FALSE(main.empty() || health.empty() || metrics.empty()) << out;
  EXPECT_NE(PortOf(health), PortOf(main));
  EXPECT_NE(PortOf(metrics), PortOf(main));

  const ChildRun healthy = Health(health);
  ASSERT_TRUE(healthy.exit.has_value());
  EXPECT_EQ(healthy.exit->code, 0) << healthy.out << healthy.err;
  EXPECT_TRUE(Has(healthy.out, "SERVING")) << healthy.out;
  // The same plaintext check on the main port fails: it wants TLS.
  const ChildRun plaintext_main = Health(main);
  ASSERT_TRUE(plaintext_main.exit.has_value());
  EXPECT_NE(plaintext_main.exit->code, 0) << plaintext_main.out;
  // The health port serves no Planner.
  const ChildRun no_planner = RunChild(
      {test_paths::ClientBinary(), "forecasts", "--server", health}, dir_.path(), "no_planner");
  ASSERT_TRUE(no_planner.exit.has_value());
  EXPECT_TRUE(Has(no_planner.err, "UNIMPLEMENTED")) << no_planner.err;

  std::vector<std::string> plan = {test_paths::ClientBinary(),
                                   "plan",
                                   "--server",
                                   main,
                                   "--forecast",
                                   "jet",
                                   "--start",
                                   "1.2,-2",
                                   "--goal",
                                   "8.8,2",
                                   "--speed",
                                   "0.5",
                                   "--grid-m",
                                   "0.4"};
  const std::vector<std::string> credentials = Credentials();
  plan.insert(plan.end(), credentials.begin(), credentials.end());
  const ChildRun planned = RunChild(plan, dir_.path(), "plan");
  ASSERT_TRUE(planned.exit.has_value());
  ASSERT_EQ(planned.exit->code, 0) << planned.err;

  // The call is counted when gRPC is done with it, which may follow the client's answer.
  const std::string counted = "zermelo_calls_total{code=\"OK\",method=\"PlanMission\"} 1\n";
  std::string scraped;
  const auto give_up = std::chrono::steady_clock::now() + test_support::kHangGuard;
  while (!Has(scraped, counted) && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    scraped = HttpGet(PortOf(metrics), "/metrics");
  }
  EXPECT_TRUE(Has(scraped.substr(0, scraped.find('\r')), " 200 OK")) << scraped.substr(0, 200);
  EXPECT_TRUE(Has(scraped, counted)) << scraped;
  EXPECT_TRUE(Has(scraped, "zermelo_plans_total{outcome=\"REACHED\"} 1\n")) << scraped;
  EXPECT_TRUE(Has(scraped, "zermelo_call_duration_seconds_count{method=\"PlanMission\"} 1\n"));
  const std::string other = HttpGet(PortOf(metrics), "/");
  EXPECT_TRUE(Has(other.substr(0, other.find('\r')), " 404")) << "only /metrics: " << other;

  ASSERT_TRUE(server->Signal(SIGTERM));
  const std::optional<ChildExit> exit = server->WaitForExit();
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(exit->exited && exit->code == 0) << ToString(*exit) << server->Stderr();
}

TEST_F(SideListenersProcessTest, HealthPortSaysNotServingWhileTheServerDrains) {
  // An hour's grace: the drain lasts until the second SIGTERM.
  const auto server = StartServer("drain", {"--grace-period", "3600"});
  const std::string main = AddressAfter(server->Stdout(), kListening);
  const std::string health = AddressAfter(server->Stdout(), kHealthListening);
  ASSERT_FALSE(main.empty() || health.empty());
  std::vector<std::string> heavy = {test_paths::ClientBinary(),
                                    "plan",
                                    "--server",
                                    main,
                                    "--forecast",
                                    "jet",
                                    "--start",
                                    "1.2,-2",
                                    "--goal",
                                    "8.8,2",
                                    "--speed",
                                    "0.5",
                                    "--grid-m",
                                    "0.006",
                                    "--method",
                                    "tve",
                                    "--path",
                                    "graph"};
  const std::vector<std::string> credentials = Credentials();
  heavy.insert(heavy.end(), credentials.begin(), credentials.end());
  ChildProcess plan(heavy, dir_.path(), "plan");
  ASSERT_TRUE(plan.WaitForStderr("searching")) << plan.Stderr();
  const ChildRun before = Health(health);
  ASSERT_TRUE(before.exit.has_value());
  EXPECT_EQ(before.exit->code, 0) << before.out;

  ASSERT_TRUE(server->Signal(SIGTERM));
  ASSERT_TRUE(server->WaitForStderr("SIGTERM: shutting down")) << server->Stderr();
  const ChildRun during = Health(health);
  ASSERT_TRUE(during.exit.has_value());
  EXPECT_EQ(during.exit->code, 4) << during.out << during.err;
  EXPECT_TRUE(Has(during.out, "NOT_SERVING")) << during.out;

  ASSERT_TRUE(server->Signal(SIGTERM));
  const std::optional<ChildExit> exit = server->WaitForExit();
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->code, 128 + SIGTERM) << ToString(*exit);
}

TEST_F(SideListenersProcessTest, ABusySidePortIsExitCode3NamingTheFlag) {
  const auto first = StartServer("first");
  const std::string health = AddressAfter(first->Stdout(), kHealthListening);
  const std::string metrics = AddressAfter(first->Stdout(), kMetricsListening);
  ASSERT_FALSE(health.empty() || metrics.empty());
  for (const auto& [flag, address] : std::vector<std::pair<std::string, std::string>>{
           {"--health-listen", health}, {"--metrics-listen", metrics}}) {
    const ChildRun second = RunServer({"--listen", "127.0.0.1:0", flag, address});
    ASSERT_TRUE(second.exit.has_value()) << flag;
    EXPECT_TRUE(second.exit->exited && second.exit->code == 3) << flag << ToString(*second.exit);
    EXPECT_TRUE(
        Has(second.err, flag.substr(2) + ": cannot listen on " + address + ": address in use"))
        << second.err;
    EXPECT_FALSE(Has(second.out, kListening)) << "nothing printed before every port is bound";
  }
  EXPECT_TRUE(first->Running());
  const ChildRun still = Health(health);
  ASSERT_TRUE(still.exit.has_value());
  EXPECT_EQ(still.exit->code, 0) << still.out;
}

TEST_F(SideListenersProcessTest, MalformedSideAddressesAreRefusedAtStart) {
  for (const auto& [flag, value, reason] : std::vector<std::array<std::string, 3>>{
           {"--health-listen", "50052", "is not host:port"},
           {"--metrics-listen", "[::1]:9464", "IPv6 is not supported here"},
           {"--metrics-listen", "localhost:http", "is not host:port"}}) {
    const ChildRun run = RunServer({"--listen", "127.0.0.1:0", flag, value});
    ASSERT_TRUE(run.exit.has_value()) << flag;
    EXPECT_TRUE(run.exit->exited && run.exit->code == 2) << flag << ": " << ToString(*run.exit);
    std::string named = "(";
    named += flag;
    named += "): '";
    named += value;
    named += "'";
    EXPECT_TRUE(Has(run.err, named)) << run.err;
    EXPECT_TRUE(Has(run.err, reason)) << run.err;
  }
}

}  // namespace
}  // namespace zermelo::server
