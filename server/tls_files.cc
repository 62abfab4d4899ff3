#include "server/tls_files.h"

#include <cstdio>
#include <memory>
#include <string>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include "core/common/safe_text.h"

namespace zermelo::server {
namespace {

struct BioFree {
  void operator()(BIO* bio) const { BIO_free(bio); }
};
struct X509Free {
  void operator()(X509* certificate) const { X509_free(certificate); }
};
struct KeyFree {
  void operator()(EVP_PKEY* key) const { EVP_PKEY_free(key); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Certificate = std::unique_ptr<X509, X509Free>;
using PrivateKey = std::unique_ptr<EVP_PKEY, KeyFree>;

// "field (--flag): 'path' ".
std::string Name(const char* field, const char* flag, const std::string& path) {
  return std::string(field) + " (--" + flag + "): " + core::QuoteText(path) + " ";
}

// OpenSSL's reason for the first failure on this thread (and clears its queue), e.g. "no start
// line" for a file without a PEM block.
std::string OpenSslReason() {
  const unsigned long error = ERR_peek_error();  // NOLINT(google-runtime-int): its API
  ERR_clear_error();
  const char* reason = error == 0 ? nullptr : ERR_reason_error_string(error);
  return reason == nullptr ? "unknown error" : reason;
}

core::Result<Certificate> ReadCertificate(const char* field, const char* flag,
                                          const std::string& path) {
  const Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) return core::InvalidArgument(Name(field, flag, path) + "cannot be read");
  Certificate certificate(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!certificate) {
    return core::InvalidArgument(Name(field, flag, path) +
                                 "holds no PEM certificate (OpenSSL: " + OpenSslReason() + ")");
  }
  return certificate;
}

core::Result<PrivateKey> ReadPrivateKey(const std::string& path) {
  const Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) return core::InvalidArgument(Name("tls_key", "tls-key", path) + "cannot be read");
  // An empty passphrase callback: an encrypted key fails here rather than prompting on a tty.
  const auto no_passphrase = [](char* /*buffer*/, int /*size*/, int /*rwflag*/, void* /*user*/) {
    return 0;
  };
  PrivateKey key(PEM_read_bio_PrivateKey(bio.get(), nullptr, no_passphrase, nullptr));
  if (!key) {
    return core::InvalidArgument(
        Name("tls_key", "tls-key", path) +
        "holds no unencrypted PEM private key (OpenSSL: " + OpenSslReason() + ")");
  }
  return key;
}

}  // namespace

core::Status CheckTlsFiles(const ServerConfig& config) {
  if (config.tls_cert.empty()) return core::OkStatus();
  core::Result<Certificate> certificate = ReadCertificate("tls_cert", "tls-cert", config.tls_cert);
  if (!certificate.ok()) return certificate.status();
  core::Result<PrivateKey> key = ReadPrivateKey(config.tls_key);
  if (!key.ok()) return key.status();
  if (X509_check_private_key(certificate->get(), key->get()) != 1) {
    ERR_clear_error();
    return core::InvalidArgument(Name("tls_key", "tls-key", config.tls_key) +
                                 "is not the private key of the certificate in " +
                                 core::QuoteText(config.tls_cert));
  }
  if (!config.tls_client_ca.empty()) {
    core::Result<Certificate> ca =
        ReadCertificate("tls_client_ca", "tls-client-ca", config.tls_client_ca);
    if (!ca.ok()) return ca.status();
  }
  return core::OkStatus();
}

}  // namespace zermelo::server
