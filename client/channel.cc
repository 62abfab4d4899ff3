#include "client/channel.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>

#include "client/exit_codes.h"
#include "client/keepalive.h"
#include "client/request_id.h"
#include "client/server_target.h"
#include "client/service_config.h"
#include "client/unreachable_status.h"

namespace zermelo::client {
namespace {

std::string ReadFile(const std::string& flag, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(flag + ": cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::shared_ptr<grpc::Channel> Create(const std::string& target,
                                      const std::shared_ptr<grpc::ChannelCredentials>& credentials,
                                      const grpc::ChannelArguments& arguments) {
  std::vector<std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(MakeUnreachableStatusFactory());
  return grpc::experimental::CreateCustomChannelWithInterceptors(target, credentials, arguments,
                                                                 std::move(interceptors));
}

}  // namespace

std::shared_ptr<grpc::Channel> MakeChannel(const CommonFlags& flags) {
  const ServerTarget target = ParseServerTarget(flags.server);
  grpc::ChannelArguments arguments;
  SetKeepalive(&arguments);
  arguments.SetServiceConfigJSON(DefaultServiceConfigJson());
  // On by default in gRPC 1.51; set so that the retry policy never silently goes unused.
  arguments.SetInt(GRPC_ARG_ENABLE_RETRIES, 1);
  if (!target.authority.empty()) arguments.SetString(GRPC_ARG_DEFAULT_AUTHORITY, target.authority);
  if (!flags.tls) {
    if (!flags.ca_file.empty() || !flags.cert_file.empty() || !flags.key_file.empty()) {
      throw UsageError("--tls: needed with --ca, --cert and --key");
    }
    return Create(target.uri, grpc::InsecureChannelCredentials(), arguments);
  }
  if (flags.cert_file.empty() != flags.key_file.empty()) {
    throw UsageError(flags.cert_file.empty() ? "--cert: needed with --key"
                                             : "--key: needed with --cert");
  }
  grpc::SslCredentialsOptions options;
  if (!flags.ca_file.empty()) options.pem_root_certs = ReadFile("--ca", flags.ca_file);
  if (!flags.cert_file.empty()) {
    options.pem_cert_chain = ReadFile("--cert", flags.cert_file);
    options.pem_private_key = ReadFile("--key", flags.key_file);
  }
  if (!flags.tls_name.empty()) arguments.SetSslTargetNameOverride(flags.tls_name);
  return Create(target.uri, grpc::SslCredentials(options), arguments);
}

std::string ReadToken(const CommonFlags& flags) {
  std::string token;
  if (!flags.token_file.empty()) {
    token = ReadFile("--token-file", flags.token_file);
  } else {
    // Nothing in the client calls setenv, so this read cannot race a write.
    const char* env = std::getenv("ZERMELO_TOKEN");  // NOLINT(concurrency-mt-unsafe)
    if (env != nullptr) token = env;
  }
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r' || token.back() == ' ')) {
    token.pop_back();
  }
  const std::string source = flags.token_file.empty() ? "ZERMELO_TOKEN" : "--token-file";
  if (token.find_first_of("\r\n") != std::string::npos) {
    throw UsageError(source + ": the token must be one line");
  }
  // No opt-out, not even on loopback: a server never checks tokens without TLS (it refuses
  // --token-file without it), so a token sent in plaintext can only leak.
  if (!token.empty() && !flags.tls) {
    throw UsageError(source +
                     ": a bearer token is sent only over TLS: add --tls (and --ca for a "
                     "private CA), or " +
                     (flags.token_file.empty() ? "unset ZERMELO_TOKEN" : "drop --token-file") +
                     " for a plaintext server");
  }
  return token;
}

void PrepareContext(grpc::ClientContext* context, const std::string& token,
                    const std::string& request_id, std::optional<double> timeout_s) {
  if (!token.empty()) context->AddMetadata("authorization", "Bearer " + token);
  if (!request_id.empty()) context->AddMetadata(kRequestIdKey, request_id);
  if (timeout_s) {
    context->set_deadline(std::chrono::system_clock::now() +
                          std::chrono::duration_cast<std::chrono::system_clock::duration>(
                              std::chrono::duration<double>(*timeout_s)));
  }
}

}  // namespace zermelo::client
