// TLS material made when a test runs (nothing that expires is kept in the repository): a fresh
// P-256 key and a self-signed certificate for "localhost", as PEM text.
#pragma once

#include <string>

namespace zermelo::test_support {

struct PemPair {
  std::string certificate;  // empty when OpenSSL failed
  std::string private_key;
};

// A new key each call, so two calls give a certificate and a key that do not match.
PemPair SelfSignedLocalhost();

}  // namespace zermelo::test_support
