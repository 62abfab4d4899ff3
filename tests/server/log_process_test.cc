// The real zermelo-server's log, read by a log collector: with --log-format json every line on
// stderr (gRPC's own included) is a JSON object with a UTC time, and the line about a call the
// real CLI made carries the request id the CLI printed with its error. The text format names
// the same id.
#include <csignal>
#include <cstdlib>  // setenv, unsetenv (POSIX)
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/temp_dir.h"
#include "tests/support/binary_paths.h"
#include "tests/support/child_process.h"

namespace zermelo::server {
namespace {

using test_support::ChildExit;
using test_support::ChildProcess;
using test_support::ChildRun;
using test_support::RunChild;

constexpr const char* kListening = "zermelo-server listening on ";

class LogProcessTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(dir_.path().empty()); }

  std::unique_ptr<ChildProcess> StartServer(const std::string& name,
                                            const std::vector<std::string>& flags) {
    std::vector<std::string> argv = {test_paths::ServerBinary(), "--listen", "127.0.0.1:0"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    auto server = std::make_unique<ChildProcess>(argv, dir_.path(), name);
    EXPECT_TRUE(server->WaitForStdout(kListening)) << server->Stderr();
    EXPECT_TRUE(server->WaitForStderr("serving")) << server->Stderr();
    const std::string out = server->Stdout();
    const std::size_t at = out.find(kListening);
    if (at != std::string::npos) {
      const std::size_t begin = at + std::string(kListening).size();
      address_ = out.substr(begin, out.find('\n', begin) - begin);
    }
    return server;
  }

  // `zermelo load ID`: the run, and the request id its error line names ("" if none).
  std::pair<ChildRun, std::string> Load(const std::string& id) {
    ChildRun run = RunChild({test_paths::ClientBinary(), "load", id, "--server", address_},
                            dir_.path(), "load");
    static const std::regex kId(R"(, request id ([^)]+)\)\n)");
    std::smatch match;
    std::string request_id;
    if (std::regex_search(run.err, match, kId)) request_id = match[1];
    return {std::move(run), request_id};
  }

  static void Stop(ChildProcess& server) {
    ASSERT_TRUE(server.Signal(SIGTERM));
    const std::optional<ChildExit> exit = server.WaitForExit();
    ASSERT_TRUE(exit.has_value());
    EXPECT_TRUE(exit->exited && exit->code == 0) << ToString(*exit);
  }

  test_util::TempDir dir_;
  std::string address_;
};

TEST_F(LogProcessTest, JsonLinesParseAndNameTheCallersRequestId) {
  // gRPC's own info lines too (routed through the same formatter).
  setenv("GRPC_VERBOSITY", "info", 1);  // NOLINT(concurrency-mt-unsafe): no threads yet
  const auto server = StartServer("json", {"--log-format", "json"});
  unsetenv("GRPC_VERBOSITY");  // NOLINT(concurrency-mt-unsafe)
  ASSERT_FALSE(address_.empty());
  // Quotes, a newline and a tab in the id the server echoes into its status and log.
  const auto [run, request_id] = Load("bad\"id\n\tx");
  ASSERT_TRUE(run.exit.has_value());
  EXPECT_EQ(run.exit->code, 2) << run.err;
  EXPECT_NE(run.err.find("zermelo: load failed: INVALID_ARGUMENT"), std::string::npos) << run.err;
  ASSERT_FALSE(request_id.empty()) << run.err;
  ASSERT_TRUE(server->WaitForStderr(request_id)) << server->Stderr();
  Stop(*server);

  const std::regex utc(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)");
  std::istringstream lines(server->Stderr());
  int parsed_lines = 0;
  int grpc_lines = 0;
  std::optional<nlohmann::json> call;
  for (std::string line; std::getline(lines, line);) {
    nlohmann::json parsed;
    ASSERT_NO_THROW(parsed = nlohmann::json::parse(line)) << line;
    ++parsed_lines;
    ASSERT_TRUE(parsed.is_object()) << line;
    EXPECT_TRUE(std::regex_match(parsed.value("time", ""), utc)) << line;
    EXPECT_TRUE(parsed.contains("level") && parsed.contains("message")) << line;
    if (parsed.value("message", "").rfind("grpc ", 0) == 0) ++grpc_lines;
    if (parsed.value("request_id", "") == request_id) call = parsed;
  }
  EXPECT_GE(parsed_lines, 4);  // listening, serving, the call, shutting down, stopped
  EXPECT_GT(grpc_lines, 0);
  ASSERT_TRUE(call.has_value()) << server->Stderr();
  EXPECT_EQ((*call)["message"], "rpc");
  EXPECT_EQ((*call)["method"], "LoadForecast");
  EXPECT_EQ((*call)["code"], "INVALID_ARGUMENT");
  EXPECT_TRUE((*call)["duration_ms"].is_number());
  EXPECT_EQ((*call)["peer"].get<std::string>().rfind("ipv4:127.0.0.1:", 0), 0U);
  EXPECT_NE((*call)["error"].get<std::string>().find("bad\"id\\n\\tx"), std::string::npos)
      << (*call)["error"];
}

TEST_F(LogProcessTest, TextLinesNameTheRequestIdInUtc) {
  const auto server = StartServer("text", {});
  ASSERT_FALSE(address_.empty());
  const auto [run, request_id] = Load("nosuch");
  ASSERT_TRUE(run.exit.has_value());
  EXPECT_EQ(run.exit->code, 2) << run.err;
  ASSERT_FALSE(request_id.empty()) << run.err;
  ASSERT_TRUE(server->WaitForStderr(request_id)) << server->Stderr();
  Stop(*server);
  const std::regex line(R"((^|\n)\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z info rpc )"
                        R"(method=LoadForecast request_id=)" +
                        request_id +
                        R"( code=NOT_FOUND duration_ms=[0-9.]+ peer=ipv4:127\.0\.0\.1:)");
  EXPECT_TRUE(std::regex_search(server->Stderr(), line)) << server->Stderr();
}

}  // namespace
}  // namespace zermelo::server
