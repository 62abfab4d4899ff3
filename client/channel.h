// The connection to the planning server: target, TLS (server CA, client certificate, name
// override) and the bearer token each call carries.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>

#include "client/client_flags.h"

namespace zermelo::client {

// A channel to flags.server (client/server_target.h: HOST:PORT, a list, or a gRPC target URI)
// with the default service config (client/service_config.h: round_robin, retries): insecure, or
// TLS with the given PEM files. Throws UsageError naming the flag when --server is malformed, a
// file cannot be read or --cert comes without --key.
std::shared_ptr<grpc::Channel> MakeChannel(const CommonFlags& flags);

// The token from --token-file (trailing whitespace dropped), else env ZERMELO_TOKEN, else "".
// Throws UsageError naming its source when it is more than one line, or when there is a token
// and no --tls: over plaintext anyone on the path could read it.
std::string ReadToken(const CommonFlags& flags);

// Puts the token ("authorization: Bearer <token>", if any), the request id ("x-request-id", if
// not empty) and the deadline (if any) on a call.
void PrepareContext(grpc::ClientContext* context, const std::string& token,
                    const std::string& request_id, std::optional<double> timeout_s);

}  // namespace zermelo::client
