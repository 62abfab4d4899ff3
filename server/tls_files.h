// The server's TLS material, checked at start with OpenSSL: gRPC reports a certificate and key
// that do not match, or a file of garbage, only as a failure to listen.
#pragma once

#include "core/common/status.h"
#include "server/server_config.h"

namespace zermelo::server {

// OK when config has no TLS, or when tls_cert holds a PEM certificate, tls_key a PEM private key
// (unencrypted) that is the certificate's, and tls_client_ca (if set) a PEM certificate.
// INVALID_ARGUMENT naming the field, its flag, the file and what is wrong with it, e.g.
// "tls_key (--tls-key): 'k.pem' is not the private key of the certificate in 'c.pem'".
core::Status CheckTlsFiles(const ServerConfig& config);

}  // namespace zermelo::server
