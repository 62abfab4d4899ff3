// The logging and connection flags of zermelo-server (--log-format, --keepalive-time, ...):
// parsed from flags, the config file and ZERMELO_* variables, and refused with the flag named.
#include "server/connection_settings.h"

#include <chrono>
#include <cstdlib>  // setenv, unsetenv (POSIX)
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "client/keepalive.h"
#include "server/server_config.h"
#include "tests/server/temp_dir.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::server {
namespace {

ParsedConfig Parse(std::vector<std::string> args) {
  args.insert(args.begin(), "zermelo-server");
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  std::ostringstream help;
  return ParseServerConfig(static_cast<int>(argv.size()), argv.data(), help);
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ConnectionSettingsTest, DefaultsSuitTenMinutePlans) {
  const ParsedConfig parsed = Parse({});
  ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
  const ServerConfig& config = *parsed.config;
  EXPECT_EQ(config.log_format, "text");
  const ConnectionSettings& connection = config.connection;
  // Pings well inside a 350 s (AWS NLB) and 240 s (Azure) idle timeout.
  EXPECT_LT(connection.keepalive_time_s, 240);
  EXPECT_GT(connection.keepalive_time_s, 0);
  // A connection reaching its age keeps its calls until the longest can have ended.
  EXPECT_GT(connection.max_connection_age_s, 0);
  EXPECT_GT(connection.ResolvedAgeGrace(config.max_deadline_s), config.max_deadline_s);
  EXPECT_EQ(connection.ResolvedAgeGrace(config.max_deadline_s), config.max_deadline_s + 60);
}

// The CLI must not ping more often than the server accepts, or it gets GOAWAY too_many_pings.
TEST(ConnectionSettingsTest, TheClientsKeepaliveIsAcceptedByDefault) {
  const ConnectionSettings server;
  EXPECT_LE(server.min_client_ping_interval_s * 1000, client::kKeepaliveTimeMs);
  EXPECT_GT(server.keepalive_time_s * 1000, 0);
}

TEST(ConnectionSettingsTest, ParsesFlagsFileAndEnvironment) {
  const ParsedConfig flags =
      Parse({"--log-format", "json", "--keepalive-time", "45", "--keepalive-timeout", "5",
             "--min-client-ping-interval", "10", "--max-connection-idle", "0",
             "--max-connection-age", "3600", "--max-connection-age-grace", "900"});
  ASSERT_TRUE(flags.config.has_value()) << flags.message;
  EXPECT_EQ(flags.config->log_format, "json");
  const ConnectionSettings& c = flags.config->connection;
  EXPECT_EQ(c.keepalive_time_s, 45);
  EXPECT_EQ(c.keepalive_timeout_s, 5);
  EXPECT_EQ(c.min_client_ping_interval_s, 10);
  EXPECT_EQ(c.max_connection_idle_s, 0);
  EXPECT_EQ(c.max_connection_age_s, 3600);
  EXPECT_EQ(c.ResolvedAgeGrace(600), 900);

  const test_util::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string file = dir.Write("server.toml",
                                     "log-format = \"json\"\n"
                                     "keepalive-time = 90\n"
                                     "max-connection-age-grace = 1200\n")
                               .string();
  const ParsedConfig from_file = Parse({"--config", file});
  ASSERT_TRUE(from_file.config.has_value()) << from_file.message;
  EXPECT_EQ(from_file.config->log_format, "json");
  EXPECT_EQ(from_file.config->connection.keepalive_time_s, 90);
  EXPECT_EQ(from_file.config->connection.ResolvedAgeGrace(600), 1200);

  setenv("ZERMELO_LOG_FORMAT", "json", 1);          // NOLINT(concurrency-mt-unsafe)
  setenv("ZERMELO_MAX_CONNECTION_AGE", "7200", 1);  // NOLINT(concurrency-mt-unsafe)
  const ParsedConfig from_env = Parse({});
  unsetenv("ZERMELO_LOG_FORMAT");          // NOLINT(concurrency-mt-unsafe)
  unsetenv("ZERMELO_MAX_CONNECTION_AGE");  // NOLINT(concurrency-mt-unsafe)
  ASSERT_TRUE(from_env.config.has_value()) << from_env.message;
  EXPECT_EQ(from_env.config->log_format, "json");
  EXPECT_EQ(from_env.config->connection.max_connection_age_s, 7200);
}

TEST(ConnectionSettingsTest, BadValuesNameTheFlagAndTheRange) {
  for (const auto& [args, part] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--log-format", "xml"}, "log_format (--log-format): 'xml' is not one of text, json"},
           {{"--log-format", "JSON"}, "--log-format"},
           {{"--keepalive-time", "-1"},
            "keepalive_time_s (--keepalive-time): -1 s is outside the allowed range 0 (never) or "
            "1 to 604800 s"},
           {{"--keepalive-time", "0.5"}, "--keepalive-time"},
           {{"--keepalive-timeout", "0"},
            "keepalive_timeout_s (--keepalive-timeout): 0 s is outside the allowed range 1 to "
            "604800 s"},
           {{"--min-client-ping-interval", "nan"}, "--min-client-ping-interval"},
           {{"--max-connection-idle", "1e9"}, "--max-connection-idle"},
           {{"--max-connection-age", "-5"}, "--max-connection-age"},
           {{"--max-connection-age-grace", "600"},
            "max_connection_age_grace_s (--max-connection-age-grace): 600 s must exceed "
            "--max-deadline (600 s)"},
           {{"--max-deadline", "3600", "--max-connection-age-grace", "700"},
            "700 s must exceed --max-deadline (3600 s)"},
           {{"--max-connection-age-grace", "-1"}, "--max-connection-age-grace"},
           {{"--keepalive-time", "soon"}, "--keepalive-time"},
       }) {
    const ParsedConfig parsed = Parse(args);
    EXPECT_FALSE(parsed.config.has_value()) << args[0] << " " << args[1];
    EXPECT_EQ(parsed.exit_code, 2);
    EXPECT_TRUE(Has(parsed.message, part)) << parsed.message;
  }
  // A grace shorter than --max-deadline is fine when connections never age out; a longer
  // deadline moves the default grace with it.
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--max-connection-age", "0", "--max-connection-age-grace", "0"},
           {"--max-deadline", "86400"},
           {"--keepalive-time", "0"}}) {
    const ParsedConfig parsed = Parse(args);
    EXPECT_TRUE(parsed.config.has_value()) << args[0] << ": " << parsed.message;
  }
}

// The settings reach gRPC: a server with a 1 s idle limit, or a 1 s age, sends GOAWAY to a
// connected client channel, which then goes from READY to IDLE; with both off it stays READY.
// (The service answers UNIMPLEMENTED: the connection is all that is looked at.)
grpc_connectivity_state StateAfterConnecting(const ConnectionSettings& settings,
                                             std::chrono::seconds watch) {
  v1::Planner::CallbackService unimplemented;
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&unimplemented);
  ApplyConnectionSettings(settings, 1, &builder);
  const std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  EXPECT_NE(port, 0);
  if (!server) return GRPC_CHANNEL_SHUTDOWN;
  const std::shared_ptr<grpc::Channel> channel =
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials());
  EXPECT_TRUE(
      channel->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(60)));
  // Watches for a change away from READY until `watch` has passed.
  grpc_connectivity_state state = channel->GetState(false);
  const auto until = std::chrono::system_clock::now() + watch;
  while (state == GRPC_CHANNEL_READY && channel->WaitForStateChange(state, until)) {
    state = channel->GetState(false);
  }
  server->Shutdown(std::chrono::system_clock::now());
  return state;
}

ConnectionSettings Off() {
  ConnectionSettings settings;
  settings.max_connection_idle_s = 0;
  settings.max_connection_age_s = 0;
  return settings;
}

TEST(ConnectionSettingsTest, IdleAndAgeLimitsSendGoaway) {
  ConnectionSettings idle = Off();
  idle.max_connection_idle_s = 1;
  EXPECT_NE(StateAfterConnecting(idle, std::chrono::seconds(60)), GRPC_CHANNEL_READY);
  ConnectionSettings age = Off();
  age.max_connection_age_s = 1;
  age.max_connection_age_grace_s = 2;
  EXPECT_NE(StateAfterConnecting(age, std::chrono::seconds(60)), GRPC_CHANNEL_READY);
  EXPECT_EQ(StateAfterConnecting(Off(), std::chrono::seconds(3)), GRPC_CHANNEL_READY);
}

}  // namespace
}  // namespace zermelo::server
