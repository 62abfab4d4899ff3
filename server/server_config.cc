#include "server/server_config.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/common/usable_cpus.h"
#include "server/log_format.h"

namespace zermelo::server {
namespace {

constexpr std::array<std::string_view, 7> kLogLevels = {"trace", "debug",    "info", "warn",
                                                        "error", "critical", "off"};
constexpr int kMaxPoolThreads = 4096;
constexpr int kMaxQueueSize = 1000000;
// Durations in seconds. A deadline below a second fails every plan at once while health says
// SERVING; past a day it is a typo (and near 1e10 s it overflows the clocks' nanoseconds).
constexpr double kMinDeadlineS = 1;
constexpr double kMaxDeadlineS = 86400;
constexpr double kMaxGracePeriodS = 3600;  // a supervisor kills a server that drains for longer

std::string Lower(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

// "ZERMELO_FORECAST_DIR" for "forecast-dir".
std::string EnvName(std::string_view flag) {
  std::string name = "ZERMELO_";
  for (const char c : flag) {
    name += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return name;
}

bool Readable(const std::string& path) {
  const std::ifstream file(path);
  return file.good();
}

// "field (--flag): ".
std::string Name(std::string_view field, std::string_view flag) {
  return std::string(field) + " (--" + std::string(flag) + "): ";
}

bool AllDigits(std::string_view text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Splits "host:port" / "[v6]:port"; false when it is not of that shape.
bool SplitHostPort(std::string_view address, std::string_view& host, std::string_view& port) {
  std::size_t colon = std::string_view::npos;
  if (address.starts_with('[')) {
    const std::size_t close = address.find(']');
    if (close == std::string_view::npos || close + 1 >= address.size() ||
        address[close + 1] != ':') {
      return false;
    }
    host = address.substr(0, close + 1);
    colon = close + 1;
  } else {
    colon = address.rfind(':');
    if (colon == std::string_view::npos) return false;
    host = address.substr(0, colon);
    if (host.find(':') != std::string_view::npos) return false;  // bare IPv6 needs brackets
  }
  port = address.substr(colon + 1);
  return true;
}

bool IsLoopbackHost(std::string_view host) {
  const std::string lower = Lower(host);
  if (lower == "localhost" || lower == "[::1]" || lower == "::1") return true;
  // 127.a.b.c: four dot-separated numbers 0..255, the first 127.
  std::vector<std::string_view> parts;
  std::string_view rest = lower;
  for (;;) {
    const std::size_t dot = rest.find('.');
    parts.push_back(rest.substr(0, dot));
    if (dot == std::string_view::npos) break;
    rest.remove_prefix(dot + 1);
  }
  if (parts.size() != 4) return false;
  for (const std::string_view part : parts) {
    if (!AllDigits(part) || part.size() > 3 || std::stoi(std::string(part)) > 255) return false;
  }
  return std::stoi(std::string(parts[0])) == 127;
}

// The optional plaintext listeners (health, metrics): host:port, and not the main address.
core::Status CheckSideListener(const std::string& value, std::string_view field,
                               std::string_view flag, const std::string& listen, bool ipv6) {
  if (value.empty()) return core::OkStatus();
  std::string_view host;
  std::string_view port;
  if (!SplitHostPort(value, host, port) || host.empty() || host == "[]" || !AllDigits(port) ||
      port.size() > 5 || std::stoi(std::string(port)) > 65535) {
    return core::InvalidArgument(Name(field, flag) + "'" + value + "' is not host:port (e.g. " +
                                 (ipv6 ? "127.0.0.1:50052, [::1]:50052, 0.0.0.0:50052)"
                                       : "127.0.0.1:9464, 0.0.0.0:9464; empty for none)"));
  }
  if (!ipv6 && host.starts_with('[')) {
    return core::InvalidArgument(Name(field, flag) + "'" + value +
                                 "': IPv6 is not supported here (Debian's civetweb, which serves "
                                 "/metrics, is built without it): give an IPv4 address or a host "
                                 "name, e.g. 0.0.0.0:9464");
  }
  if (value == listen && port != "0") {  // port 0: each listener takes a free port of its own
    return core::InvalidArgument(Name(field, flag) + "'" + value +
                                 "' is the main address (--listen): give it a port of its own");
  }
  return core::OkStatus();
}

}  // namespace

std::optional<std::size_t> ParseByteSize(std::string_view text) {
  std::size_t digits = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits])) != 0) {
    ++digits;
  }
  if (digits == 0) return std::nullopt;
  const std::string suffix = Lower(text.substr(digits));
  int shift = 0;
  if (suffix.empty() || suffix == "b") {
    shift = 0;
  } else {
    static constexpr std::string_view kPrefixes = "kmgt";
    const std::size_t at = kPrefixes.find(suffix.front());
    const std::string rest = suffix.substr(1);
    if (at == std::string_view::npos || !(rest.empty() || rest == "b" || rest == "ib")) {
      return std::nullopt;
    }
    shift = 10 * static_cast<int>(at + 1);
  }
  // Every count up to 2^64 - 1 (20 digits), so that any size it returns reads back as bytes.
  std::uint64_t value = 0;
  const char* const end = text.data() + digits;
  const std::from_chars_result read = std::from_chars(text.data(), end, value);
  if (read.ec != std::errc() || read.ptr != end) return std::nullopt;  // past 2^64 - 1
  if (value > (std::numeric_limits<std::size_t>::max() >> shift)) return std::nullopt;
  return static_cast<std::size_t>(value) << shift;
}

bool IsLoopback(std::string_view listen_address) {
  std::string_view host;
  std::string_view port;
  if (SplitHostPort(listen_address, host, port)) return IsLoopbackHost(host);
  return IsLoopbackHost(listen_address);
}

int ServerConfig::ResolvedPoolThreads() const {
  if (pool_threads > 0) return pool_threads;
  return core::UsableCpus();  // the container's CPU quota, not the host's cores
}

core::Status ServerConfig::Validate() const {
  std::string_view host;
  std::string_view port;
  if (listen.empty()) return core::InvalidArgument(Name("listen", "listen") + "must not be empty");
  if (!SplitHostPort(listen, host, port) || host.empty() || host == "[]" || !AllDigits(port) ||
      port.size() > 5 || std::stoi(std::string(port)) > 65535) {
    return core::InvalidArgument(Name("listen", "listen") + "'" + listen +
                                 "' is not host:port (e.g. 127.0.0.1:50051, [::1]:50051, "
                                 "0.0.0.0:50051)");
  }
  const bool tls = !tls_cert.empty();
  if (tls_cert.empty() != tls_key.empty()) {
    return core::InvalidArgument(tls ? Name("tls_key", "tls-key") + "must be given with --tls-cert"
                                     : Name("tls_cert", "tls-cert") +
                                           "must be given with --tls-key");
  }
  for (const auto& [value, field, flag] :
       {std::tuple{&tls_cert, "tls_cert", "tls-cert"}, std::tuple{&tls_key, "tls_key", "tls-key"},
        std::tuple{&tls_client_ca, "tls_client_ca", "tls-client-ca"},
        std::tuple{&token_file, "token_file", "token-file"}}) {
    if (!value->empty() && !Readable(*value)) {
      return core::InvalidArgument(Name(field, flag) + "cannot read '" + *value + "'");
    }
  }
  if (!tls_client_ca.empty() && !tls) {
    return core::InvalidArgument(Name("tls_client_ca", "tls-client-ca") +
                                 "client certificates need TLS: give --tls-cert and --tls-key");
  }
  if (!token_file.empty() && !tls) {
    return core::InvalidArgument(Name("token_file", "token-file") +
                                 "bearer tokens need TLS (--tls-cert and --tls-key): over "
                                 "plaintext a token can be read on the wire by anyone between "
                                 "client and server");
  }
  if (!tls && !insecure && !IsLoopback(listen)) {
    return core::InvalidArgument(Name("listen", "listen") + "'" + listen +
                                 "' is not a loopback address, and without TLS anyone on the "
                                 "network could read and send requests: give --tls-cert and "
                                 "--tls-key, or --insecure to serve plaintext anyway");
  }
  if (core::Status s =
          CheckSideListener(health_listen, "health_listen", "health-listen", listen, true);
      !s.ok()) {
    return s;
  }
  if (core::Status s =
          CheckSideListener(metrics_listen, "metrics_listen", "metrics-listen", listen, false);
      !s.ok()) {
    return s;
  }
  if (!health_listen.empty() && health_listen == metrics_listen && !health_listen.ends_with(":0")) {
    return core::InvalidArgument(Name("metrics_listen", "metrics-listen") + "'" + metrics_listen +
                                 "' is the health address (--health-listen)");
  }
  if (!preload.empty() && forecast_dir.empty()) {
    return core::InvalidArgument(Name("preload", "preload") +
                                 "needs a forecast directory (--forecast-dir)");
  }
  for (std::size_t i = 0; i < preload.size(); ++i) {
    if (preload[i].empty()) {
      return core::InvalidArgument("preload[" + std::to_string(i) +
                                   "] (--preload): " + "a forecast id must not be empty");
    }
  }
  if (cache_bytes == 0) {
    return core::InvalidArgument(Name("cache_bytes", "cache-bytes") + "must be positive");
  }
  if (pool_threads < 0 || pool_threads > kMaxPoolThreads) {
    return core::InvalidArgument(Name("pool_threads", "pool-threads") + "must be 0 (one per " +
                                 "hardware thread) up to " + std::to_string(kMaxPoolThreads) +
                                 " (got " + std::to_string(pool_threads) + ")");
  }
  if (queue_size < 0 || queue_size > kMaxQueueSize) {
    return core::InvalidArgument(Name("queue_size", "queue-size") + "must be 0 up to " +
                                 std::to_string(kMaxQueueSize) + " (got " +
                                 std::to_string(queue_size) + ")");
  }
  for (const auto& [value, field, flag] :
       {std::tuple{max_departure_samples, "max_departure_samples", "max-departure-samples"},
        std::tuple{max_goals, "max_goals", "max-goals"},
        std::tuple{max_sample_points, "max_sample_points", "max-sample-points"}}) {
    if (value <= 0) {
      return core::InvalidArgument(Name(field, flag) + "must be positive (got " +
                                   std::to_string(value) + ")");
    }
  }
  if (!std::isfinite(max_grid_vertices) || max_grid_vertices <= 0) {
    std::ostringstream got;
    got << max_grid_vertices;
    return core::InvalidArgument(Name("max_grid_vertices", "max-grid-vertices") +
                                 "must be finite and positive (got " + got.str() + ")");
  }
  for (const auto& [value, field, flag, low, high] :
       {std::tuple{max_deadline_s, "max_deadline_s", "max-deadline", kMinDeadlineS, kMaxDeadlineS},
        std::tuple{grace_period_s, "grace_period_s", "grace-period", 0.0, kMaxGracePeriodS}}) {
    // Written so that NaN fails too.
    if (!(value >= low && value <= high)) {
      std::ostringstream message;
      message << Name(field, flag) << value << " s is outside the allowed range " << low << " to "
              << high << " s";
      return core::InvalidArgument(message.str());
    }
  }
  if (std::find(kLogLevels.begin(), kLogLevels.end(), log_level) == kLogLevels.end()) {
    return core::InvalidArgument(Name("log_level", "log-level") + "'" + log_level +
                                 "' is not one of trace, debug, info, warn, error, critical, off");
  }
  if (!ParseLogFormat(log_format)) {
    return core::InvalidArgument(Name("log_format", "log-format") + "'" + log_format +
                                 "' is not one of text, json");
  }
  return connection.Validate(max_deadline_s);
}

ParsedConfig ParseServerConfig(int argc, const char* const* argv) {
  return ParseServerConfig(argc, argv, std::cout);
}

ParsedConfig ParseServerConfig(int argc, const char* const* argv, std::ostream& help_out) {
  ServerConfigParser parser;
  return parser.Parse(argc, argv, help_out);
}

// The App's options write into `config` and `cache_bytes`, which Parse resets before each parse
// (an option not given leaves its variable alone).
struct ServerConfigParser::Impl {
  ServerConfig config;
  std::string cache_bytes;
  CLI::App app{"zermelo-server: plans glider routes over gRPC (zermelo.v1.Planner).",
               "zermelo-server"};

  Impl();
};

ServerConfigParser::Impl::Impl() {
  app.set_version_flag("--version", "zermelo-server " ZERMELO_VERSION);
  app.allow_config_extras(false);  // a misspelt key in the file is an error, not ignored
  // CLI11 reads the file before it looks at the environment, so ZERMELO_CONFIG is the default
  // here rather than an envname (a file it names must then exist).
  const char* env_config = std::getenv("ZERMELO_CONFIG");  // NOLINT(concurrency-mt-unsafe)
  const std::string config_file = env_config != nullptr ? env_config : "";
  app.set_config("--config", config_file,
                 "TOML or INI file of settings (keys are the flag names without '--'; default "
                 "$ZERMELO_CONFIG); flags override it, it overrides ZERMELO_* variables",
                 !config_file.empty());
  const auto env = [](CLI::Option* option) {
    return option->envname(EnvName(option->get_name(false, true).substr(2)));
  };
  env(app.add_option("--listen", config.listen, "host:port to serve on")->capture_default_str());
  env(app.add_option("--forecast-dir", config.forecast_dir,
                     "directory of the .nc forecasts clients may load (empty: built-ins only)"));
  env(app.add_option("--preload", config.preload,
                     "forecast ids to load before serving (repeatable, or a comma list)")
          ->delimiter(','));
  env(app.add_option("--cache-bytes", cache_bytes,
                     "bound on loaded forecasts' memory: 512M, 4G, 1048576 [default: 4G]")
          ->type_name("BYTES"));
  env(app.add_option("--pool-threads", config.pool_threads,
                     "planning threads; 0 = one per usable CPU (affinity mask, cgroup CPU quota)")
          ->capture_default_str());
  env(app.add_option("--queue-size", config.queue_size,
                     "requests that may wait beyond those running (more: RESOURCE_EXHAUSTED)")
          ->capture_default_str());
  env(app.add_option("--max-grid-vertices", config.max_grid_vertices, "largest graph per leg")
          ->capture_default_str());
  env(app.add_option("--max-departure-samples", config.max_departure_samples,
                     "largest departure window in samples ((length / step) + 1)")
          ->capture_default_str());
  env(app.add_option("--max-goals", config.max_goals, "most goals in a mission")
          ->capture_default_str());
  env(app.add_option("--max-sample-points", config.max_sample_points,
                     "most points in one SampleCurrents call")
          ->capture_default_str());
  env(app.add_option("--max-deadline", config.max_deadline_s,
                     "seconds (1 to 86400): cap on a call's deadline, and the deadline of calls "
                     "without one")
          ->type_name("FLOAT (s)")
          ->capture_default_str());
  env(app.add_option("--grace-period", config.grace_period_s,
                     "seconds (0 to 3600) given to running work at SIGTERM before it is cancelled")
          ->type_name("FLOAT (s)")
          ->capture_default_str());
  env(app.add_option("--tls-cert", config.tls_cert, "server certificate chain (PEM)"));
  env(app.add_option("--tls-key", config.tls_key, "server private key (PEM)"));
  env(app.add_option("--tls-client-ca", config.tls_client_ca,
                     "CA certificates (PEM): require client certificates signed by them"));
  env(app.add_option("--token-file", config.token_file,
                     "bearer tokens clients must send, one per line ('#' comments); needs TLS"));
  env(app.add_flag("--insecure", config.insecure, "allow plaintext on a non-loopback address"));
  env(app.add_option("--health-listen", config.health_listen,
                     "host:port of a plaintext server answering only grpc.health.v1 checks (for "
                     "probes when --listen needs TLS and a token); empty: none"));
  env(app.add_option("--metrics-listen", config.metrics_listen,
                     "IPv4 host:port serving Prometheus metrics at /metrics over plain HTTP; "
                     "empty: none"));
  app.add_flag("--builtins,!--no-builtins", config.builtins,
               "serve (or not) the built-in analytic fields such as \"jet\" [default: on]")
      ->envname("ZERMELO_BUILTINS");
  env(app.add_option("--log-level", config.log_level,
                     "trace, debug, info, warn, error, critical or off")
          ->capture_default_str());
  env(app.add_option("--log-format", config.log_format,
                     "text, or json (one object per line, for log collectors); UTC times")
          ->capture_default_str());
  AddConnectionFlags(app, &config.connection, env);
}

ServerConfigParser::ServerConfigParser() : impl_(std::make_unique<Impl>()) {}

ServerConfigParser::~ServerConfigParser() = default;

ParsedConfig ServerConfigParser::Parse(int argc, const char* const* argv, std::ostream& help_out) {
  impl_->config = ServerConfig{};
  impl_->cache_bytes.clear();
  CLI::App& app = impl_->app;
  app.clear();  // also after a parse that threw half-way
  ServerConfig& config = impl_->config;
  const std::string& cache_bytes = impl_->cache_bytes;
  ParsedConfig parsed;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    parsed.message = app.help();
    help_out << parsed.message;
    parsed.exit_code = 0;
    return parsed;
  } catch (const CLI::CallForVersion& e) {
    parsed.message = e.what();
    help_out << parsed.message << '\n';
    parsed.exit_code = 0;
    return parsed;
  } catch (const CLI::FileError& e) {
    parsed.message = std::string("config (--config): ") + e.what();
    parsed.exit_code = 2;
    return parsed;
  } catch (const CLI::ParseError& e) {
    parsed.message = e.what();
    parsed.exit_code = 2;
    return parsed;
  }
  if (!cache_bytes.empty()) {
    const std::optional<std::size_t> bytes = ParseByteSize(cache_bytes);
    if (!bytes) {
      parsed.message = Name("cache_bytes", "cache-bytes") + "'" + cache_bytes +
                       "' is not a byte count (e.g. 512M, 4G, 1048576)";
      parsed.exit_code = 2;
      return parsed;
    }
    config.cache_bytes = *bytes;
  }
  if (core::Status status = config.Validate(); !status.ok()) {
    parsed.message = status.message();
    parsed.exit_code = 2;
    return parsed;
  }
  parsed.config = std::move(config);
  return parsed;
}

core::Result<std::vector<std::string>> ReadTokens(const std::string& path) {
  const std::string name = "token_file (--token-file): '" + path + "'";
  std::ifstream file(path);
  if (!file) return core::InvalidArgument(name + " cannot be read");
  std::vector<std::string> tokens;
  std::string line;
  int line_number = 0;
  while (std::getline(file, line)) {
    ++line_number;
    const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
    const auto first = std::find_if_not(line.begin(), line.end(), space);
    const auto last = std::find_if_not(line.rbegin(), line.rend(), space).base();
    if (first >= last || *first == '#') continue;
    std::string token(first, last);
    if (std::any_of(token.begin(), token.end(),
                    [&](unsigned char c) { return space(c) || std::iscntrl(c) != 0; })) {
      return core::InvalidArgument(name + " line " + std::to_string(line_number) +
                                   ": a token must not hold spaces or control characters");
    }
    tokens.push_back(std::move(token));
  }
  if (file.bad()) return core::InvalidArgument(name + " cannot be read");
  if (tokens.empty()) return core::InvalidArgument(name + " holds no token");
  return tokens;
}

}  // namespace zermelo::server
