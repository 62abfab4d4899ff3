// server::ParseServerConfig's config file (--config, TOML or INI through CLI11; one
// ServerConfigParser for every input, the parser ParseServerConfig builds) and ReadTokens'
// token file (server/server_config.h): what an operator's files hold. The input is written to a
// file of this process and read both ways. Properties: no exception escapes; a parse either gives
// a config that Validate()s with exit code 0, or no config, exit code 2 and a message; tokens
// read are non-empty and hold no space or control character; ParseByteSize reads back what it
// accepted, written as a plain number.
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include <unistd.h>

#include "fuzz/fuzz_check.h"
#include "server/server_config.h"

namespace {

std::string& ConfigPath() {
  static std::string path;
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  // The environment must not add settings of its own (ZERMELO_CONFIG, ZERMELO_LISTEN, ...).
  for (const char* name : {"ZERMELO_CONFIG",
                           "ZERMELO_LISTEN",
                           "ZERMELO_FORECAST_DIR",
                           "ZERMELO_PRELOAD",
                           "ZERMELO_CACHE_BYTES",
                           "ZERMELO_POOL_THREADS",
                           "ZERMELO_QUEUE_SIZE",
                           "ZERMELO_MAX_GRID_VERTICES",
                           "ZERMELO_MAX_DEPARTURE_SAMPLES",
                           "ZERMELO_MAX_GOALS",
                           "ZERMELO_MAX_SAMPLE_POINTS",
                           "ZERMELO_MAX_DEADLINE",
                           "ZERMELO_GRACE_PERIOD",
                           "ZERMELO_TLS_CERT",
                           "ZERMELO_TLS_KEY",
                           "ZERMELO_TLS_CLIENT_CA",
                           "ZERMELO_TOKEN_FILE",
                           "ZERMELO_INSECURE",
                           "ZERMELO_BUILTINS",
                           "ZERMELO_LOG_LEVEL"}) {
    unsetenv(name);  // NOLINT(concurrency-mt-unsafe): before any thread
  }
  const char* tmp = std::getenv("TMPDIR");  // NOLINT(concurrency-mt-unsafe)
  ConfigPath() = std::string(tmp != nullptr ? tmp : "/tmp") + "/zermelo-fuzz-config-" +
                 std::to_string(getpid()) + ".toml";
  std::atexit([] { std::remove(ConfigPath().c_str()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = zermelo::fuzz::AsText(data, size);
  const std::string& path = ConfigPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  // Built once, after LLVMFuzzerInitialize cleared the environment: building CLI11's App (about
  // 60 options) for every input was most of the target's time (about 140 inputs a second).
  static zermelo::server::ServerConfigParser parser;
  const char* argv[] = {"zermelo-server", "--config", path.c_str()};
  std::ostringstream help;
  const zermelo::server::ParsedConfig parsed =
      parser.Parse(3, static_cast<const char* const*>(argv), help);
  if (parsed.config) {
    FUZZ_CHECK(parsed.exit_code == 0, parsed.message);
    const zermelo::core::Status valid = parsed.config->Validate();
    FUZZ_CHECK(valid.ok(), valid.message());
    FUZZ_CHECK(parsed.config->ResolvedPoolThreads() >= 1, "pool threads");
  } else {
    FUZZ_CHECK(parsed.exit_code == 2, parsed.message);
    FUZZ_CHECK(!parsed.message.empty(), "an error without a message");
  }

  const auto tokens = zermelo::server::ReadTokens(path);
  if (tokens.ok()) {
    FUZZ_CHECK(!tokens->empty(), "no token, yet OK");
    for (const std::string& token : *tokens) {
      FUZZ_CHECK(!token.empty() && std::none_of(token.begin(), token.end(),
                                                [](unsigned char c) {
                                                  return std::isspace(c) != 0 ||
                                                         std::iscntrl(c) != 0;
                                                }),
                 "a token with a space or control character");
    }
  }

  if (const auto bytes = zermelo::server::ParseByteSize(text)) {
    FUZZ_CHECK(zermelo::server::ParseByteSize(std::to_string(*bytes)) == bytes, text);
  }
  return 0;
}
