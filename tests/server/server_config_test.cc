#include "server/server_config.h"

#include <array>
#include <cmath>
#include <cstdlib>  // setenv, unsetenv (POSIX)
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/temp_dir.h"
#include "tests/support/test_paths.h"

namespace zermelo::server {
namespace {

using core::StatusCode;
using test_util::TempDir;

ParsedConfig Parse(std::vector<std::string> args) {
  args.insert(args.begin(), "zermelo-server");
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  std::ostringstream help;
  return ParseServerConfig(static_cast<int>(argv.size()), argv.data(), help);
}

// Sets an environment variable for the scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    setenv(name, value, 1);  // NOLINT(concurrency-mt-unsafe): the tests run on one thread
  }
  ~ScopedEnv() { unsetenv(name_); }  // NOLINT(concurrency-mt-unsafe)
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ScopedEnv(ScopedEnv&&) = delete;
  ScopedEnv& operator=(ScopedEnv&&) = delete;

 private:
  const char* name_;
};

// The message of a Validate() that must fail with INVALID_ARGUMENT.
std::string Invalid(const ServerConfig& config) {
  const core::Status status = config.Validate();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << status.ToString();
  return status.message();
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ServerConfigTest, DefaultsAreValid) {
  const ParsedConfig parsed = Parse({});
  ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
  const ServerConfig& config = *parsed.config;
  EXPECT_EQ(config.listen, "127.0.0.1:50051");
  EXPECT_EQ(config.cache_bytes, std::size_t{4} << 30);
  EXPECT_EQ(config.queue_size, 16);
  EXPECT_TRUE(config.builtins);
  EXPECT_FALSE(config.insecure);
  EXPECT_GE(config.ResolvedPoolThreads(), 1);
}

TEST(ServerConfigTest, ParsesEveryFlag) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string cert = dir.Write("cert.pem", "pem").string();
  const std::string key = dir.Write("key.pem", "pem").string();
  const std::string ca = dir.Write("ca.pem", "pem").string();
  const std::string tokens = dir.Write("tokens", "t0\n").string();
  const ParsedConfig parsed = Parse({"--listen",
                                     "0.0.0.0:6000",
                                     "--forecast-dir",
                                     "/data",
                                     "--preload",
                                     "a,b",
                                     "--preload",
                                     "c",
                                     "--cache-bytes",
                                     "512M",
                                     "--pool-threads",
                                     "3",
                                     "--queue-size",
                                     "0",
                                     "--max-grid-vertices",
                                     "1e5",
                                     "--max-departure-samples",
                                     "50",
                                     "--max-goals",
                                     "7",
                                     "--max-sample-points",
                                     "9",
                                     "--max-deadline",
                                     "30.5",
                                     "--grace-period",
                                     "0",
                                     "--tls-cert",
                                     cert,
                                     "--tls-key",
                                     key,
                                     "--tls-client-ca",
                                     ca,
                                     "--token-file",
                                     tokens,
                                     "--insecure",
                                     "--no-builtins",
                                     "--log-level",
                                     "debug"});
  ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
  const ServerConfig& config = *parsed.config;
  EXPECT_EQ(config.listen, "0.0.0.0:6000");
  EXPECT_EQ(config.forecast_dir, "/data");
  EXPECT_EQ(config.preload, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(config.cache_bytes, std::size_t{512} << 20);
  EXPECT_EQ(config.pool_threads, 3);
  EXPECT_EQ(config.ResolvedPoolThreads(), 3);
  EXPECT_EQ(config.queue_size, 0);
  EXPECT_EQ(config.max_grid_vertices, 1e5);
  EXPECT_EQ(config.max_departure_samples, 50);
  EXPECT_EQ(config.max_goals, 7);
  EXPECT_EQ(config.max_sample_points, 9);
  EXPECT_EQ(config.max_deadline_s, 30.5);
  EXPECT_EQ(config.grace_period_s, 0.0);
  EXPECT_EQ(config.tls_cert, cert);
  EXPECT_EQ(config.tls_key, key);
  EXPECT_EQ(config.tls_client_ca, ca);
  EXPECT_EQ(config.token_file, tokens);
  EXPECT_TRUE(config.insecure);
  EXPECT_FALSE(config.builtins);
  EXPECT_EQ(config.log_level, "debug");
}

TEST(ServerConfigTest, HelpIsNotAnError) {
  const std::array<const char*, 2> argv = {"zermelo-server", "--help"};
  std::ostringstream out;
  const ParsedConfig parsed = ParseServerConfig(static_cast<int>(argv.size()), argv.data(), out);
  EXPECT_FALSE(parsed.config.has_value());
  EXPECT_EQ(parsed.exit_code, 0);
  EXPECT_TRUE(Has(parsed.message, "--forecast-dir"));
  EXPECT_TRUE(Has(parsed.message, "--token-file"));
  EXPECT_EQ(out.str(), parsed.message);
}

TEST(ServerConfigTest, BadFlagsNameTheFlag) {
  for (const auto& [args, flag] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--queue-size", "many"}, "--queue-size"},
           {{"--max-deadline", "soon"}, "--max-deadline"},
           {{"--bogus"}, "--bogus"},
           {{"--cache-bytes", "4X"}, "--cache-bytes"},
           {{"--cache-bytes", "99999999999999999999"}, "--cache-bytes"},
           {{"--log-level", "loud"}, "--log-level"},
           {{"--queue-size", "-1"}, "--queue-size"},
           {{"--max-goals", "0"}, "--max-goals"},
       }) {
    const ParsedConfig parsed = Parse(args);
    EXPECT_FALSE(parsed.config.has_value()) << flag;
    EXPECT_EQ(parsed.exit_code, 2) << flag;
    EXPECT_TRUE(Has(parsed.message, flag)) << flag << ": " << parsed.message;
  }
}

TEST(ServerConfigTest, ByteSizes) {
  EXPECT_EQ(ParseByteSize("1048576"), std::size_t{1048576});
  EXPECT_EQ(ParseByteSize("512M"), std::size_t{512} << 20);
  EXPECT_EQ(ParseByteSize("4G"), std::size_t{4} << 30);
  EXPECT_EQ(ParseByteSize("4g"), std::size_t{4} << 30);
  EXPECT_EQ(ParseByteSize("64KiB"), std::size_t{64} << 10);
  EXPECT_EQ(ParseByteSize("2TB"), std::size_t{2} << 40);
  EXPECT_EQ(ParseByteSize("100B"), std::size_t{100});
  for (const char* bad : {"", "G", "4X", "4 G", "-1", "1.5G", "4GG", "17179869184T",
                          "18446744073709551616", "99999999999999999999999"}) {
    EXPECT_FALSE(ParseByteSize(bad).has_value()) << bad;
  }
  // Every size it gives reads back from its own digits (the fuzzer's "9999999999g" did not: 20
  // digits of bytes were refused).
  EXPECT_EQ(ParseByteSize("18446744073709551615"), std::numeric_limits<std::size_t>::max());
  const std::optional<std::size_t> large = ParseByteSize("9999999999g");
  ASSERT_TRUE(large.has_value());
  EXPECT_EQ(*large, std::size_t{9999999999} << 30);
  EXPECT_EQ(ParseByteSize(std::to_string(*large)), large);
}

TEST(ServerConfigTest, EnvironmentFillsWhatFlagsLeaveOut) {
  const ScopedEnv listen("ZERMELO_LISTEN", "127.0.0.2:7000");
  const ScopedEnv queue("ZERMELO_QUEUE_SIZE", "5");
  const ScopedEnv preload("ZERMELO_PRELOAD", "x,y");
  const ScopedEnv dir("ZERMELO_FORECAST_DIR", "/data");
  const ScopedEnv builtins("ZERMELO_BUILTINS", "false");
  const ScopedEnv bytes("ZERMELO_CACHE_BYTES", "1G");
  const ParsedConfig from_env = Parse({});
  ASSERT_TRUE(from_env.config.has_value()) << from_env.message;
  EXPECT_EQ(from_env.config->listen, "127.0.0.2:7000");
  EXPECT_EQ(from_env.config->queue_size, 5);
  EXPECT_EQ(from_env.config->preload, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(from_env.config->forecast_dir, "/data");
  EXPECT_FALSE(from_env.config->builtins);
  EXPECT_EQ(from_env.config->cache_bytes, std::size_t{1} << 30);

  const ParsedConfig flag_wins = Parse({"--queue-size", "9"});
  ASSERT_TRUE(flag_wins.config.has_value()) << flag_wins.message;
  EXPECT_EQ(flag_wins.config->queue_size, 9);
  EXPECT_EQ(flag_wins.config->listen, "127.0.0.2:7000");
}

TEST(ServerConfigTest, ReadsTheExampleConfigFile) {
  const std::string file = test_paths::DeployDir() + "/zermelo-server.toml";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const ParsedConfig parsed = Parse({"--config", file});
  ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
  const ServerConfig& config = *parsed.config;
  EXPECT_EQ(config.forecast_dir, "/var/lib/zermelo/forecasts");  // the one non-default value
  EXPECT_EQ(config.listen, "127.0.0.1:50051");
  EXPECT_TRUE(config.preload.empty());
  EXPECT_EQ(config.cache_bytes, std::size_t{4} << 30);
  EXPECT_EQ(config.queue_size, 16);
  EXPECT_EQ(config.max_grid_vertices, 4.0e6);
  EXPECT_EQ(config.max_deadline_s, 600.0);
  EXPECT_TRUE(config.builtins);
  EXPECT_EQ(config.log_level, "info");
  // Flags override the file.
  const ParsedConfig overridden = Parse({"--config", file, "--queue-size", "3"});
  ASSERT_TRUE(overridden.config.has_value()) << overridden.message;
  EXPECT_EQ(overridden.config->queue_size, 3);
  EXPECT_EQ(overridden.config->forecast_dir, "/var/lib/zermelo/forecasts");
}

TEST(ServerConfigTest, ConfigFileValuesAndErrors) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string good = dir.Write("good.toml",
                                     "listen = \"[::1]:9000\"\n"
                                     "forecast-dir = \"/srv/nc\"\n"
                                     "preload = [\"a\", \"b\"]\n"
                                     "cache-bytes = 1048576\n"
                                     "builtins = false\n")
                               .string();
  const ParsedConfig parsed = Parse({"--config", good});
  ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
  EXPECT_EQ(parsed.config->listen, "[::1]:9000");
  EXPECT_EQ(parsed.config->preload, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(parsed.config->cache_bytes, std::size_t{1048576});
  EXPECT_FALSE(parsed.config->builtins);

  const std::string typo = dir.Write("typo.toml", "queue-sise = 3\n").string();
  const ParsedConfig bad_key = Parse({"--config", typo});
  EXPECT_FALSE(bad_key.config.has_value());
  EXPECT_EQ(bad_key.exit_code, 2);
  EXPECT_TRUE(Has(bad_key.message, "queue-sise")) << bad_key.message;

  const ParsedConfig missing = Parse({"--config", (dir.path() / "none.toml").string()});
  EXPECT_FALSE(missing.config.has_value());
  EXPECT_TRUE(Has(missing.message, "--config")) << missing.message;
  EXPECT_TRUE(Has(missing.message, "none.toml")) << missing.message;
}

// One parser for many command lines (the config fuzz target's way): each parse starts from the
// defaults, whatever the one before set, failed on or printed.
TEST(ServerConfigTest, AParserKeepsNothingBetweenParses) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string file = dir.Write("set.toml",
                                     "forecast-dir = \"/srv/nc\"\n"
                                     "preload = [\"a\", \"b\"]\n"
                                     "cache-bytes = 1048576\n"
                                     "builtins = false\n"
                                     "keepalive-time = 30\n"
                                     "max-connection-age-grace = 700\n")
                               .string();
  const std::string typo =
      dir.Write("typo.toml", "listen = \"0.0.0.0:1\"\nqueue-sise = 3\n").string();
  ServerConfigParser parser;
  const auto parse = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "zermelo-server");
    std::vector<const char*> argv;
    argv.reserve(args.size());
    for (const std::string& arg : args) argv.push_back(arg.c_str());
    std::ostringstream help;
    return parser.Parse(static_cast<int>(argv.size()), argv.data(), help);
  };
  const ServerConfig defaults;
  const auto expect_defaults = [&](const ParsedConfig& parsed) {
    ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
    EXPECT_EQ(parsed.config->listen, defaults.listen);
    EXPECT_TRUE(parsed.config->forecast_dir.empty());
    EXPECT_TRUE(parsed.config->preload.empty());
    EXPECT_EQ(parsed.config->cache_bytes, defaults.cache_bytes);
    EXPECT_EQ(parsed.config->queue_size, defaults.queue_size);
    EXPECT_TRUE(parsed.config->builtins);
    EXPECT_EQ(parsed.config->connection.keepalive_time_s, defaults.connection.keepalive_time_s);
    EXPECT_FALSE(parsed.config->connection.max_connection_age_grace_s.has_value());
  };

  const ParsedConfig set = parse({"--config", file, "--queue-size", "3"});
  ASSERT_TRUE(set.config.has_value()) << set.message;
  EXPECT_EQ(set.config->preload, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(set.config->cache_bytes, std::size_t{1048576});
  EXPECT_FALSE(set.config->builtins);
  EXPECT_EQ(set.config->queue_size, 3);
  EXPECT_EQ(set.config->connection.keepalive_time_s, 30.0);
  EXPECT_EQ(set.config->connection.max_connection_age_grace_s, 700.0);
  expect_defaults(parse({}));

  const ParsedConfig failed = parse({"--config", typo});
  EXPECT_EQ(failed.exit_code, 2);
  EXPECT_TRUE(Has(failed.message, "queue-sise")) << failed.message;
  expect_defaults(parse({}));

  const ParsedConfig bad_value = parse({"--queue-size", "3", "--max-goals", "many"});
  EXPECT_EQ(bad_value.exit_code, 2);
  expect_defaults(parse({}));

  const ParsedConfig help = parse({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(Has(help.message, "--forecast-dir")) << help.message;
  expect_defaults(parse({}));
  // The same help as a fresh parser's.
  EXPECT_EQ(parse({"--help"}).message, Parse({"--help"}).message);
}

TEST(ServerConfigTest, ConfigFileFromTheEnvironment) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string file = dir.Write("env.toml", "forecast-dir = \"/env/nc\"\n").string();
  {
    const ScopedEnv config("ZERMELO_CONFIG", file.c_str());
    const ParsedConfig parsed = Parse({});
    ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
    EXPECT_EQ(parsed.config->forecast_dir, "/env/nc");
  }
  const std::string missing = (dir.path() / "gone.toml").string();
  const ScopedEnv config("ZERMELO_CONFIG", missing.c_str());
  const ParsedConfig parsed = Parse({});
  EXPECT_FALSE(parsed.config.has_value());
  EXPECT_TRUE(Has(parsed.message, "gone.toml")) << parsed.message;
}

TEST(ServerConfigTest, ConfigFileOverridesTheEnvironment) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string file = dir.Write("q.toml", "queue-size = 4\n").string();
  const ScopedEnv queue("ZERMELO_QUEUE_SIZE", "7");
  const ScopedEnv goals("ZERMELO_MAX_GOALS", "8");
  const ParsedConfig parsed = Parse({"--config", file});
  ASSERT_TRUE(parsed.config.has_value()) << parsed.message;
  EXPECT_EQ(parsed.config->queue_size, 4);
  EXPECT_EQ(parsed.config->max_goals, 8);
}

TEST(ServerConfigTest, ValidateListenAddress) {
  ServerConfig config;
  for (const char* bad : {"", "localhost", "localhost:", ":50051", "host:port", "host:99999",
                          "::1:50051", "[::1]50051", "[]:1"}) {
    config.listen = bad;
    EXPECT_TRUE(Has(Invalid(config), "listen (--listen)")) << bad;
  }
  for (const char* good : {"127.0.0.1:50051", "localhost:1", "[::1]:50051", "127.9.9.9:0"}) {
    config.listen = good;
    EXPECT_TRUE(config.Validate().ok()) << good << ": " << config.Validate().ToString();
  }
}

TEST(ServerConfigTest, PlaintextOffLoopbackNeedsInsecure) {
  ServerConfig config;
  config.listen = "0.0.0.0:50051";
  const std::string message = Invalid(config);
  EXPECT_TRUE(Has(message, "listen (--listen)")) << message;
  EXPECT_TRUE(Has(message, "--insecure")) << message;
  config.insecure = true;
  EXPECT_TRUE(config.Validate().ok());
}

TEST(ServerConfigTest, ValidateTlsAndTokens) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string cert = dir.Write("cert.pem", "pem").string();
  const std::string key = dir.Write("key.pem", "pem").string();
  const std::string tokens = dir.Write("tokens", "t\n").string();
  const std::string missing = (dir.path() / "missing.pem").string();

  ServerConfig config;
  config.token_file = tokens;
  std::string message = Invalid(config);
  EXPECT_TRUE(Has(message, "token_file (--token-file)")) << message;
  EXPECT_TRUE(Has(message, "on the wire")) << message;

  config = {};
  config.tls_cert = cert;
  EXPECT_TRUE(Has(Invalid(config), "tls_key (--tls-key)"));
  config = {};
  config.tls_key = key;
  EXPECT_TRUE(Has(Invalid(config), "tls_cert (--tls-cert)"));

  config = {};
  config.tls_cert = missing;
  config.tls_key = key;
  message = Invalid(config);
  EXPECT_TRUE(Has(message, "tls_cert (--tls-cert)") && Has(message, missing)) << message;

  config = {};
  config.tls_client_ca = cert;
  EXPECT_TRUE(Has(Invalid(config), "tls_client_ca (--tls-client-ca)"));

  config = {};
  config.tls_cert = cert;
  config.tls_key = key;
  config.tls_client_ca = cert;
  config.token_file = tokens;
  config.listen = "0.0.0.0:443";  // TLS: no --insecure needed
  EXPECT_TRUE(config.Validate().ok()) << config.Validate().ToString();
  config.token_file = missing;
  EXPECT_TRUE(Has(Invalid(config), "token_file (--token-file)"));
}

TEST(ServerConfigTest, ValidateLimits) {
  const auto check = [](auto set, const std::string& name) {
    ServerConfig config;
    set(config);
    const std::string message = Invalid(config);
    EXPECT_TRUE(Has(message, name)) << name << ": " << message;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  check([](ServerConfig& c) { c.cache_bytes = 0; }, "cache_bytes (--cache-bytes)");
  check([](ServerConfig& c) { c.pool_threads = -1; }, "pool_threads (--pool-threads)");
  check([](ServerConfig& c) { c.queue_size = -1; }, "queue_size (--queue-size)");
  check([](ServerConfig& c) { c.max_departure_samples = 0; }, "max_departure_samples");
  check([](ServerConfig& c) { c.max_goals = -5; }, "max_goals (--max-goals)");
  check([](ServerConfig& c) { c.max_sample_points = 0; }, "max_sample_points");
  check([&](ServerConfig& c) { c.max_grid_vertices = nan; }, "max_grid_vertices");
  check([&](ServerConfig& c) { c.max_deadline_s = inf; }, "max_deadline_s (--max-deadline)");
  check([](ServerConfig& c) { c.max_deadline_s = 0; }, "max_deadline_s (--max-deadline)");
  check([](ServerConfig& c) { c.grace_period_s = -1; }, "grace_period_s (--grace-period)");
  check([&](ServerConfig& c) { c.grace_period_s = nan; }, "grace_period_s (--grace-period)");
  check([](ServerConfig& c) { c.log_level = "verbose"; }, "log_level (--log-level)");
  check([](ServerConfig& c) { c.preload = {"a"}; }, "preload (--preload)");
  check(
      [](ServerConfig& c) {
        c.forecast_dir = "/data";
        c.preload = {"a", ""};
      },
      "preload[1]");
}

// 1e10 s overflowed the nanosecond clocks: every call then failed at once while health said
// SERVING. Each duration flag has a range, named in the message with the value.
TEST(ServerConfigTest, DurationFlagsHaveARange) {
  for (const auto& [args, part] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--max-deadline", "1e10"},
            "max_deadline_s (--max-deadline): 1e+10 s is outside the "
            "allowed range 1 to 86400 s"},
           {{"--max-deadline", "0.5"}, "max_deadline_s (--max-deadline): 0.5 s is outside"},
           {{"--grace-period", "3601"},
            "grace_period_s (--grace-period): 3601 s is outside the "
            "allowed range 0 to 3600 s"},
       }) {
    const ParsedConfig parsed = Parse(args);
    EXPECT_FALSE(parsed.config.has_value()) << args[0];
    EXPECT_EQ(parsed.exit_code, 2);
    EXPECT_TRUE(Has(parsed.message, part)) << parsed.message;
  }
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--max-deadline", "1"}, {"--max-deadline", "86400"}, {"--grace-period", "3600"}}) {
    const ParsedConfig parsed = Parse(args);
    EXPECT_TRUE(parsed.config.has_value()) << args[0] << " " << args[1] << ": " << parsed.message;
  }
}

TEST(ServerConfigTest, LoopbackAddresses) {
  for (const char* yes : {"127.0.0.1:50051", "127.1.2.3:1", "localhost:50051", "LOCALHOST:1",
                          "[::1]:50051", "127.0.0.1", "localhost", "[::1]", "::1"}) {
    EXPECT_TRUE(IsLoopback(yes)) << yes;
  }
  for (const char* no :
       {"0.0.0.0:50051", "10.0.0.1:1", "[::]:50051", "example.org:1", "128.0.0.1:1", "127.0.0:1",
        "127.0.0.1.5:1", "127.0.0.256:1", "localhost.evil.com:1", ""}) {
    EXPECT_FALSE(IsLoopback(no)) << no;
  }
}

TEST(ServerConfigTest, ReadTokensSkipsCommentsAndBlanks) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string file =
      dir.Write("tokens", "# pilots\n  alpha-123  \n\n\t# ops\nbeta_456\r\n").string();
  const core::Result<std::vector<std::string>> tokens = ReadTokens(file);
  ASSERT_TRUE(tokens.ok()) << tokens.status().ToString();
  EXPECT_EQ(*tokens, (std::vector<std::string>{"alpha-123", "beta_456"}));
}

TEST(ServerConfigTest, ReadTokensErrorsNameTheFileNotTheToken) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string none = dir.Write("none", "# nothing\n\n").string();
  const core::Result<std::vector<std::string>> empty = ReadTokens(none);
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Has(empty.status().message(), none));
  EXPECT_TRUE(Has(empty.status().message(), "no token"));

  const std::string missing = (dir.path() / "missing").string();
  const core::Result<std::vector<std::string>> unreadable = ReadTokens(missing);
  ASSERT_FALSE(unreadable.ok());
  EXPECT_TRUE(Has(unreadable.status().message(), missing));

  const std::string spaced = dir.Write("spaced", "good\nsecret half\n").string();
  const core::Result<std::vector<std::string>> bad = ReadTokens(spaced);
  ASSERT_FALSE(bad.ok());
  EXPECT_TRUE(Has(bad.status().message(), "line 2"));
  EXPECT_FALSE(Has(bad.status().message(), "secret"));
}

TEST(ServerConfigTest, SideListenersComeFromFlagsFileAndEnvironment) {
  const ParsedConfig defaults = Parse({});
  ASSERT_TRUE(defaults.config.has_value()) << defaults.message;
  EXPECT_EQ(defaults.config->health_listen, "");
  EXPECT_EQ(defaults.config->metrics_listen, "");

  const ParsedConfig flags =
      Parse({"--health-listen", "0.0.0.0:50052", "--metrics-listen", "0.0.0.0:9464"});
  ASSERT_TRUE(flags.config.has_value()) << flags.message;
  EXPECT_EQ(flags.config->health_listen, "0.0.0.0:50052");
  EXPECT_EQ(flags.config->metrics_listen, "0.0.0.0:9464");

  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const std::string file =
      dir.Write("server.toml",
                "health-listen = \"[::1]:50052\"\nmetrics-listen = \"localhost:9464\"\n")
          .string();
  const ParsedConfig from_file = Parse({"--config", file});
  ASSERT_TRUE(from_file.config.has_value()) << from_file.message;
  EXPECT_EQ(from_file.config->health_listen, "[::1]:50052");
  EXPECT_EQ(from_file.config->metrics_listen, "localhost:9464");

  const ScopedEnv health("ZERMELO_HEALTH_LISTEN", "127.0.0.1:7001");
  const ScopedEnv metrics("ZERMELO_METRICS_LISTEN", "127.0.0.1:7002");
  const ParsedConfig from_env = Parse({});
  ASSERT_TRUE(from_env.config.has_value()) << from_env.message;
  EXPECT_EQ(from_env.config->health_listen, "127.0.0.1:7001");
  EXPECT_EQ(from_env.config->metrics_listen, "127.0.0.1:7002");
}

TEST(ServerConfigTest, SideListenersMustBeHostPortsOfTheirOwn) {
  ServerConfig config;
  config.health_listen = "50052";
  EXPECT_EQ(Invalid(config),
            "health_listen (--health-listen): '50052' is not host:port (e.g. 127.0.0.1:50052, "
            "[::1]:50052, 0.0.0.0:50052)");
  config.health_listen = config.listen;
  EXPECT_TRUE(Has(Invalid(config),
                  "health_listen (--health-listen): '127.0.0.1:50051' is the main "
                  "address (--listen)"));
  config.health_listen = "";
  config.metrics_listen = "127.0.0.1:99999";
  EXPECT_TRUE(Has(Invalid(config),
                  "metrics_listen (--metrics-listen): '127.0.0.1:99999' is not "
                  "host:port"));
  config.metrics_listen = "[::]:9464";
  EXPECT_TRUE(Has(Invalid(config),
                  "metrics_listen (--metrics-listen): '[::]:9464': IPv6 is not "
                  "supported here"));
  config.metrics_listen = "0.0.0.0:9464";
  config.health_listen = "0.0.0.0:9464";
  EXPECT_TRUE(Has(Invalid(config),
                  "metrics_listen (--metrics-listen): '0.0.0.0:9464' is the "
                  "health address (--health-listen)"));
  // Port 0: every listener takes a free port of its own.
  config.listen = "127.0.0.1:0";
  config.health_listen = "127.0.0.1:0";
  config.metrics_listen = "127.0.0.1:0";
  EXPECT_TRUE(config.Validate().ok()) << config.Validate().ToString();
  // Plaintext side listeners need no --insecure: they serve health and counts only.
  config.health_listen = "0.0.0.0:50052";
  config.metrics_listen = "0.0.0.0:9464";
  EXPECT_TRUE(config.Validate().ok()) << config.Validate().ToString();
}

}  // namespace
}  // namespace zermelo::server
