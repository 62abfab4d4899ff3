#include "server/auth.h"

#include <cctype>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include <grpcpp/security/auth_context.h>
#include <grpcpp/support/status.h>
#include <spdlog/spdlog.h>

namespace zermelo::server {
namespace {

// The file's contents, or INVALID_ARGUMENT naming field, flag and file.
core::Result<std::string> ReadPem(const std::string& path, std::string_view field,
                                  std::string_view flag) {
  const std::string name = std::string(field) + " (--" + std::string(flag) + "): '" + path + "'";
  std::ifstream file(path, std::ios::binary);
  if (!file) return core::InvalidArgument(name + " cannot be read");
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) return core::InvalidArgument(name + " cannot be read");
  if (text.find("-----BEGIN ") == std::string::npos) {
    return core::InvalidArgument(name + " holds no PEM block (-----BEGIN ...)");
  }
  return text;
}

constexpr std::string_view kScheme = "bearer ";

}  // namespace

bool ConstantTimeEquals(std::string_view a, std::string_view b) {
  unsigned diff = a.size() == b.size() ? 0U : 1U;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto left = static_cast<unsigned char>(i < a.size() ? a[i] : 0);
    diff |= static_cast<unsigned>(left ^ static_cast<unsigned char>(b[i]));
  }
  return diff == 0;
}

BearerTokenProcessor::BearerTokenProcessor(std::vector<std::string> tokens)
    : tokens_(std::move(tokens)) {}

grpc::Status BearerTokenProcessor::Process(const InputMetadata& auth_metadata,
                                           grpc::AuthContext* context,
                                           OutputMetadata* consumed_auth_metadata,
                                           OutputMetadata* /*response_metadata*/) {
  const auto [begin, end] = auth_metadata.equal_range("authorization");
  bool presented = false;
  for (auto it = begin; it != end; ++it) {
    const std::string_view value(it->second.data(), it->second.size());
    if (value.size() < kScheme.size()) continue;
    bool scheme = true;
    for (std::size_t i = 0; i < kScheme.size(); ++i) {
      scheme = scheme && std::tolower(static_cast<unsigned char>(value[i])) == kScheme[i];
    }
    if (!scheme) continue;
    presented = true;
    const std::string_view token = value.substr(kScheme.size());
    // Every token is compared, so the time does not tell which one (or whether one) matched.
    int match = -1;
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (ConstantTimeEquals(token, tokens_[i]) && match < 0) match = static_cast<int>(i);
    }
    if (match >= 0) {
      consumed_auth_metadata->insert(
          {std::string(it->first.data(), it->first.size()), std::string(value)});
      if (context != nullptr) context->AddProperty(kTokenIndexProperty, std::to_string(match));
      return grpc::Status::OK;
    }
  }
  return Refuse(presented);
}

grpc::Status BearerTokenProcessor::Refuse(bool presented) {
  const char* reason = presented ? "invalid bearer token" : "missing bearer token";
  const std::uint64_t total = ++failures_;
  if (const std::optional<std::uint64_t> events =
          failure_log_.Record(RateLimitedLog::Clock::now())) {
    spdlog::warn(
        "auth: refused {} call(s) since the last such line, the latest for a {} ({} "
        "refused since start)",
        *events, reason, total);
  }
  return {grpc::StatusCode::UNAUTHENTICATED, reason};
}

core::Result<std::shared_ptr<grpc::ServerCredentials>> BuildServerCredentials(
    const ServerConfig& config, std::vector<std::string> tokens) {
  if (config.tls_cert.empty()) {
    if (!tokens.empty()) {
      return core::InvalidArgument(
          "token_file (--token-file): bearer tokens need TLS (--tls-cert and --tls-key): over "
          "plaintext a token can be read on the wire");
    }
    if (!config.tls_client_ca.empty()) {
      return core::InvalidArgument(
          "tls_client_ca (--tls-client-ca): client certificates need TLS (--tls-cert)");
    }
    return grpc::InsecureServerCredentials();
  }
  core::Result<std::string> cert = ReadPem(config.tls_cert, "tls_cert", "tls-cert");
  if (!cert.ok()) return cert.status();
  core::Result<std::string> key = ReadPem(config.tls_key, "tls_key", "tls-key");
  if (!key.ok()) return key.status();

  grpc::SslServerCredentialsOptions options(GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE);
  if (!config.tls_client_ca.empty()) {
    core::Result<std::string> ca = ReadPem(config.tls_client_ca, "tls_client_ca", "tls-client-ca");
    if (!ca.ok()) return ca.status();
    options.pem_root_certs = std::move(ca).value();
    options.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
  }
  options.pem_key_cert_pairs.push_back({std::move(key).value(), std::move(cert).value()});
  std::shared_ptr<grpc::ServerCredentials> credentials = grpc::SslServerCredentials(options);
  if (credentials == nullptr) {
    return core::InvalidArgument("tls_cert (--tls-cert): gRPC refused the certificate '" +
                                 config.tls_cert + "' or key '" + config.tls_key + "'");
  }
  if (!tokens.empty()) {
    credentials->SetAuthMetadataProcessor(
        std::make_shared<BearerTokenProcessor>(std::move(tokens)));
  }
  return credentials;
}

}  // namespace zermelo::server
