// The real zermelo-server process: its --help, its signals, a busy port, bad TLS files and
// duration flags out of range, a missing probe program. Each test starts the binary on 127.0.0.1
// (port 0 unless the test needs a busy one) and reads its stdout and log (stderr).
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/temp_dir.h"
#include "tests/support/binary_paths.h"
#include "tests/support/child_process.h"
#include "tests/support/test_pem.h"

namespace zermelo::server {
namespace {

using test_support::ChildExit;
using test_support::ChildProcess;
using test_support::ChildRun;
using test_support::CountOccurrences;
using test_support::RunChild;
using test_util::TempDir;

constexpr const char* kListening = "zermelo-server listening on ";

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class ServerProcessTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(dir_.path().empty()); }

  // A server started with `flags` after --listen; the test fails unless it says it listens.
  std::unique_ptr<ChildProcess> StartServer(const std::string& name,
                                            const std::vector<std::string>& flags,
                                            const std::string& listen = "127.0.0.1:0") {
    std::vector<std::string> argv = {test_paths::ServerBinary(), "--listen", listen};
    argv.insert(argv.end(), flags.begin(), flags.end());
    auto server = std::make_unique<ChildProcess>(argv, dir_.path(), name);
    EXPECT_TRUE(server->started());
    EXPECT_TRUE(server->WaitForStdout(kListening)) << server->Stderr();
    EXPECT_TRUE(server->WaitForStderr("serving")) << server->Stderr();
    return server;
  }

  // The address from the server's "listening on HOST:PORT" line.
  static std::string AddressOf(const ChildProcess& server) {
    const std::string out = server.Stdout();
    const std::size_t at = out.find(kListening);
    if (at == std::string::npos) return "";
    const std::size_t begin = at + std::string(kListening).size();
    return out.substr(begin, out.find('\n', begin) - begin);
  }

  // `zermelo health` against the server: 0 when it answers SERVING.
  ChildRun Health(const std::string& address) {
    return RunChild({test_paths::ClientBinary(), "health", "--server", address}, dir_.path(),
                    "health");
  }

  ChildRun RunServer(const std::vector<std::string>& flags) {
    std::vector<std::string> argv = {test_paths::ServerBinary()};
    argv.insert(argv.end(), flags.begin(), flags.end());
    return RunChild(argv, dir_.path(), "run");
  }

  TempDir dir_;
};

TEST_F(ServerProcessTest, HelpPrintsTheUsageOnce) {
  const ChildRun run = RunServer({"--help"});
  ASSERT_TRUE(run.exit.has_value());
  EXPECT_TRUE(run.exit->exited && run.exit->code == 0) << ToString(*run.exit);
  EXPECT_EQ(CountOccurrences(run.out, "Usage:"), 1) << run.out;
  EXPECT_EQ(CountOccurrences(run.out, "--max-deadline"), 1) << run.out;
  EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST_F(ServerProcessTest, HupUsrAndPipeSignalsLeaveItServing) {
  dir_.Write("north.nc", "");  // the rescan counts files; it does not open them
  const auto server = StartServer("signals", {"--forecast-dir", dir_.path().string()});
  const std::string address = AddressOf(*server);
  ASSERT_FALSE(address.empty());

  // SIGPIPE is ignored without a log line: the next signal's line shows the server outlived it.
  ASSERT_TRUE(server->Signal(SIGPIPE));
  ASSERT_TRUE(server->Signal(SIGHUP));
  EXPECT_TRUE(server->WaitForStderr("SIGHUP: forecast directory")) << server->Stderr();
  EXPECT_TRUE(Has(server->Stderr(), "1 forecast files")) << server->Stderr();
  ASSERT_TRUE(server->Signal(SIGUSR1));
  EXPECT_TRUE(server->WaitForStderr("SIGUSR1: ignored")) << server->Stderr();
  ASSERT_TRUE(server->Signal(SIGUSR2));
  EXPECT_TRUE(server->WaitForStderr("SIGUSR2: ignored")) << server->Stderr();
  ASSERT_TRUE(server->Running()) << server->Stderr();

  const ChildRun health = Health(address);
  ASSERT_TRUE(health.exit.has_value());
  EXPECT_EQ(health.exit->code, 0) << health.err;
  EXPECT_TRUE(Has(health.out, "SERVING")) << health.out;

  ASSERT_TRUE(server->Signal(SIGTERM));
  const std::optional<ChildExit> exit = server->WaitForExit();
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(exit->exited && exit->code == 0) << ToString(*exit);
  EXPECT_TRUE(Has(server->Stderr(), "SIGTERM: shutting down")) << server->Stderr();
}

TEST_F(ServerProcessTest, SecondSigtermEndsADrainAtOnce) {
  // An hour's grace: only the second signal can end this drain before the plan does.
  const auto server = StartServer("drain", {"--grace-period", "3600", "--log-level", "info"});
  const std::string address = AddressOf(*server);
  ASSERT_FALSE(address.empty());
  // A plan of millions of vertices (minutes of work on any machine), held by the drain.
  ChildProcess plan({test_paths::ClientBinary(), "plan", "--server", address, "--forecast", "jet",
                     "--start", "1.2,-2", "--goal", "8.8,2", "--speed", "0.5", "--grid-m", "0.006",
                     "--method", "tve", "--path", "graph"},
                    dir_.path(), "plan");
  ASSERT_TRUE(plan.WaitForStderr("searching")) << plan.Stderr();

  ASSERT_TRUE(server->Signal(SIGTERM));
  ASSERT_TRUE(server->WaitForStderr("SIGTERM: shutting down")) << server->Stderr();
  ASSERT_TRUE(server->Signal(SIGTERM));
  const std::optional<ChildExit> exit = server->WaitForExit();
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(exit->exited) << ToString(*exit);
  EXPECT_EQ(exit->code, 128 + SIGTERM);
  EXPECT_TRUE(Has(server->Stderr(), "SIGTERM while stopping after SIGTERM: exiting now"))
      << server->Stderr();
  EXPECT_FALSE(Has(server->Stderr(), "stopped (")) << "the drain finished first";
}

TEST_F(ServerProcessTest, SecondServerOnABusyPortFailsAndTheFirstKeepsServing) {
  const auto first = StartServer("first", {});
  const std::string address = AddressOf(*first);
  ASSERT_FALSE(address.empty());

  const ChildRun second = RunServer({"--listen", address});
  ASSERT_TRUE(second.exit.has_value());
  EXPECT_TRUE(second.exit->exited && second.exit->code == 3) << ToString(*second.exit);
  EXPECT_TRUE(Has(second.err, "cannot listen on " + address + ": address in use")) << second.err;
  EXPECT_FALSE(Has(second.out, kListening)) << second.out;

  EXPECT_TRUE(first->Running());
  const ChildRun health = Health(address);
  ASSERT_TRUE(health.exit.has_value());
  EXPECT_EQ(health.exit->code, 0) << health.err;
}

TEST_F(ServerProcessTest, BadTlsFilesNameTheirCauseNotTheAddress) {
  const test_support::PemPair pair = test_support::SelfSignedLocalhost();
  const test_support::PemPair other = test_support::SelfSignedLocalhost();
  ASSERT_FALSE(pair.certificate.empty() || other.private_key.empty());
  const std::string cert = dir_.Write("server.crt", pair.certificate).string();
  const std::string other_key = dir_.Write("other.key", other.private_key).string();
  const std::string garbage = dir_.Write("garbage.pem", "not a PEM file\n").string();

  const ChildRun mismatched =
      RunServer({"--listen", "127.0.0.1:0", "--tls-cert", cert, "--tls-key", other_key});
  ASSERT_TRUE(mismatched.exit.has_value());
  EXPECT_TRUE(mismatched.exit->exited && mismatched.exit->code == 2) << ToString(*mismatched.exit);
  EXPECT_TRUE(Has(mismatched.err, "tls_key (--tls-key): '" + other_key +
                                      "' is not the private key of the certificate in '" + cert +
                                      "'"))
      << mismatched.err;
  EXPECT_FALSE(Has(mismatched.err, "address in use")) << mismatched.err;

  const ChildRun bad_cert =
      RunServer({"--listen", "127.0.0.1:0", "--tls-cert", garbage, "--tls-key", other_key});
  ASSERT_TRUE(bad_cert.exit.has_value());
  EXPECT_EQ(bad_cert.exit->code, 2);
  EXPECT_TRUE(
      Has(bad_cert.err, "tls_cert (--tls-cert): '" + garbage + "' holds no PEM certificate"))
      << bad_cert.err;
  EXPECT_FALSE(Has(bad_cert.err, "address in use")) << bad_cert.err;
}

TEST_F(ServerProcessTest, DurationFlagsOutOfRangeAreRefusedAtStart) {
  for (const auto& [flag, value] : std::vector<std::pair<std::string, std::string>>{
           {"--max-deadline", "1e10"}, {"--max-deadline", "0.001"}, {"--grace-period", "1e300"}}) {
    const ChildRun run = RunServer({"--listen", "127.0.0.1:0", flag, value});
    ASSERT_TRUE(run.exit.has_value()) << flag;
    EXPECT_TRUE(run.exit->exited && run.exit->code == 2) << flag << ": " << ToString(*run.exit);
    EXPECT_TRUE(Has(run.err, "(" + flag + "): ")) << run.err;
    EXPECT_TRUE(Has(run.err, "is outside the allowed range")) << run.err;
    EXPECT_FALSE(Has(run.out, kListening)) << run.out;
  }
}

// Without its metadata probe program (core/forecast/metadata_probe.h) the server does not start,
// and says which path it looked for: beside itself (a hard link of the binary in a folder of its
// own: /proc/self/exe names the link), or the path ZERMELO_NETCDF_PROBE names.
TEST_F(ServerProcessTest, AMissingProbeProgramStopsTheStartNamingItsPath) {
  const std::filesystem::path alone = dir_.path() / "alone";
  std::filesystem::create_directories(alone);
  // A hard link where /tmp is on the build's file system, else a copy.
  std::error_code error;
  std::filesystem::create_hard_link(test_paths::ServerBinary(), alone / "zermelo-server", error);
  if (error) std::filesystem::copy_file(test_paths::ServerBinary(), alone / "zermelo-server");
  {
    const ChildRun run = RunChild({"/usr/bin/env", "-u", "ZERMELO_NETCDF_PROBE",
                                   (alone / "zermelo-server").string(), "--listen", "127.0.0.1:0"},
                                  dir_.path(), "alone");
    ASSERT_TRUE(run.exit.has_value());
    EXPECT_TRUE(run.exit->exited && run.exit->code == 2) << ToString(*run.exit);
    EXPECT_TRUE(Has(run.err, (alone / "zermelo-netcdf-probe").string() + " cannot be run"))
        << run.err;
    EXPECT_FALSE(Has(run.out, kListening)) << run.out;
  }

  const std::string named = (dir_.path() / "no-such-probe").string();
  const ChildRun run = RunChild({"/usr/bin/env", "ZERMELO_NETCDF_PROBE=" + named,
                                 test_paths::ServerBinary(), "--listen", "127.0.0.1:0"},
                                dir_.path(), "named");
  ASSERT_TRUE(run.exit.has_value());
  EXPECT_TRUE(run.exit->exited && run.exit->code == 2) << ToString(*run.exit);
  EXPECT_TRUE(Has(run.err, named + " cannot be run (")) << run.err;
  EXPECT_TRUE(Has(run.err, "ZERMELO_NETCDF_PROBE")) << run.err;
  EXPECT_FALSE(Has(run.out, kListening)) << run.out;
}

}  // namespace
}  // namespace zermelo::server
