// ServerConfig: everything zermelo-server is told at start, from flags, a config file and
// ZERMELO_* environment variables (flags override the file, which overrides the environment:
// CLI11's order).
// Parsed once in main and passed explicitly; no singletons.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/request_conversion.h"
#include "core/common/status.h"
#include "server/connection_settings.h"

namespace zermelo::server {

struct ServerConfig {
  std::string listen = "127.0.0.1:50051";  // host:port, [v6]:port
  std::string forecast_dir;                // empty: built-ins only
  std::vector<std::string> preload;        // ids loaded at start, before SERVING
  std::size_t cache_bytes = 4ULL << 30;    // flag accepts 512M, 4G, 1048576 (K/M/G/T are 1024^n)
  int pool_threads = 0;                    // 0 = core::UsableCpus() (cgroup CPU quota)
  int queue_size = 16;                     // jobs waiting beyond those running; 0 = none wait
  // A request's limits: api::MissionLimits's defaults, which zermelo-plan keeps too.
  double max_grid_vertices = api::MissionLimits{}.max_grid_vertices;  // per leg graph
  int max_departure_samples = api::MissionLimits{}.max_departure_samples;
  int max_goals = api::MissionLimits{}.max_goals;
  int max_sample_points = 10000;
  double max_deadline_s = 600;     // cap on a call's deadline, also used when it has none; 1..86400
  double grace_period_s = 10;      // SIGTERM: time to finish work before cancelling it; 0..3600
  std::string tls_cert, tls_key;   // PEM files; both or neither
  std::string tls_client_ca;       // PEM: require and verify client certificates
  std::string token_file;          // bearer tokens, one per line ('#' comments); needs TLS
  bool insecure = false;           // allow plaintext on a non-loopback address
  std::string health_listen;       // host:port of the plaintext health-only server; empty: none
  std::string metrics_listen;      // IPv4 host:port serving /metrics (Prometheus); empty: none
  bool builtins = true;            // serve the built-in analytic fields ("jet")
  std::string log_level = "info";  // trace, debug, info, warn, error, critical, off
  std::string log_format = "text";  // text or json (server/log_format.h)
  ConnectionSettings connection;    // keepalive and connection age (--keepalive-time, ...)

  // pool_threads, or the hardware's thread count (at least 1) when it is 0.
  int ResolvedPoolThreads() const;
  // INVALID_ARGUMENT naming the field and its flag ("queue_size (--queue-size): ...") and the
  // reason. Checks that the PEM and token files can be opened, not what they hold.
  core::Status Validate() const;
};

struct ParsedConfig {
  std::optional<ServerConfig> config;  // set when the server should start
  int exit_code = 0;    // when config is empty: 0 after --help or --version, 2 on an error
  std::string message;  // the usage text after --help, the version after --version, else the error
};

// Parses flags with CLI11, a config file (`--config FILE` or $ZERMELO_CONFIG, TOML or INI; keys
// are the flag names without "--", e.g. `forecast-dir = "/data"`; an unknown key is an error),
// and ZERMELO_* environment variables (the flag name in upper case with '_' for '-':
// ZERMELO_LISTEN, ZERMELO_FORECAST_DIR; ZERMELO_BUILTINS=false for --no-builtins), then
// Validate()s. --preload is repeatable and takes comma lists. On --help prints the usage to
// stdout and returns no config with exit code 0 (message holds the usage too); on a bad flag or
// value, returns no config, exit code 2 and a message naming the flag (nothing printed).
ParsedConfig ParseServerConfig(int argc, const char* const* argv);
// The same, printing --help's usage to `help_out`.
ParsedConfig ParseServerConfig(int argc, const char* const* argv, std::ostream& help_out);

// ParseServerConfig's parser, built once (CLI11's App of about 60 options, ZERMELO_CONFIG read
// then) and used for any number of command lines: each Parse starts from ServerConfig's
// defaults. ParseServerConfig builds one per call; a caller that parses many (the config fuzz
// target) keeps one. Not thread-safe.
class ServerConfigParser {
 public:
  ServerConfigParser();
  ~ServerConfigParser();
  ServerConfigParser(const ServerConfigParser&) = delete;
  ServerConfigParser& operator=(const ServerConfigParser&) = delete;

  ParsedConfig Parse(int argc, const char* const* argv, std::ostream& help_out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads token_file: one token per line, blank lines and '#' comments skipped, surrounding
// whitespace trimmed. INVALID_ARGUMENT naming the file when it cannot be read, holds no token or
// a token with whitespace or control characters inside (the line is named, never the token).
core::Result<std::vector<std::string>> ReadTokens(const std::string& path);

// True for 127.0.0.0/8, localhost and [::1] (with or without ":port").
bool IsLoopback(std::string_view listen_address);

// "512M", "4G", "1048576", "64KiB" -> bytes (K, M, G, T are powers of 1024; case ignored);
// nullopt when malformed or too large for size_t.
std::optional<std::size_t> ParseByteSize(std::string_view text);

}  // namespace zermelo::server
