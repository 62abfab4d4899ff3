// Security for remote clients: TLS server credentials (optionally requiring verified client
// certificates) and bearer tokens checked by an AuthMetadataProcessor before any handler runs.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/security/auth_metadata_processor.h>
#include <grpcpp/security/server_credentials.h>

#include "core/common/status.h"
#include "server/rate_limited_log.h"
#include "server/server_config.h"

namespace zermelo::server {

// TLS credentials (server cert and key, plus verified client certificates required when
// config.tls_client_ca is set) when config has tls_cert, with a BearerTokenProcessor attached
// when tokens are given; InsecureServerCredentials otherwise. INVALID_ARGUMENT naming the field
// and file when a PEM cannot be read or holds no PEM block, and when tokens are given without
// TLS.
core::Result<std::shared_ptr<grpc::ServerCredentials>> BuildServerCredentials(
    const ServerConfig& config, std::vector<std::string> tokens);

// Accepts a call whose "authorization" metadata is "Bearer <token>" (scheme case-insensitive)
// for one of the tokens, compared in time independent of where they differ; refuses others with
// UNAUTHENTICATED ("missing bearer token" / "invalid bearer token"). It never logs a token, and
// consumes the authorization metadata so handlers do not see it. On success it adds the auth
// context property "zermelo.token_index" (the token's line among the non-comment lines, from 0)
// so a server can say which client called without naming the token. Failed authentications are
// counted and logged at warn level, at most one line per kFailureLogInterval (saying how many it
// stands for), so that a client looping on a bad token cannot flood the log. Non-blocking,
// thread-safe.
class BearerTokenProcessor : public grpc::AuthMetadataProcessor {
 public:
  static constexpr const char* kTokenIndexProperty = "zermelo.token_index";
  static constexpr std::chrono::seconds kFailureLogInterval{10};

  explicit BearerTokenProcessor(std::vector<std::string> tokens);

  // Calls refused since start.
  std::uint64_t failures() const { return failures_.load(); }

  bool IsBlocking() const override { return false; }
  grpc::Status Process(const InputMetadata& auth_metadata, grpc::AuthContext* context,
                       OutputMetadata* consumed_auth_metadata,
                       OutputMetadata* response_metadata) override;

 private:
  grpc::Status Refuse(bool presented);

  const std::vector<std::string> tokens_;
  std::atomic<std::uint64_t> failures_{0};
  RateLimitedLog failure_log_{kFailureLogInterval};
};

// True when a and b are equal, in time that depends only on b's length.
bool ConstantTimeEquals(std::string_view a, std::string_view b);

}  // namespace zermelo::server
