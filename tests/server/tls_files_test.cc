#include "server/tls_files.h"

#include <string>

#include <gtest/gtest.h>

#include "tests/server/temp_dir.h"
#include "tests/support/test_pem.h"

namespace zermelo::server {
namespace {

using test_util::TempDir;

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ServerConfig Tls(const std::string& cert, const std::string& key) {
  ServerConfig config;
  config.tls_cert = cert;
  config.tls_key = key;
  return config;
}

class TlsFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(dir_.path().empty());
    const test_support::PemPair pair = test_support::SelfSignedLocalhost();
    const test_support::PemPair other = test_support::SelfSignedLocalhost();
    ASSERT_FALSE(pair.certificate.empty() || other.certificate.empty());
    cert_ = dir_.Write("server.crt", pair.certificate).string();
    key_ = dir_.Write("server.key", pair.private_key).string();
    other_key_ = dir_.Write("other.key", other.private_key).string();
    garbage_ = dir_.Write("garbage.pem", "-----BEGIN NONSENSE-----\nxyz\n").string();
  }

  TempDir dir_;
  std::string cert_, key_, other_key_, garbage_;
};

TEST_F(TlsFilesTest, AMatchingPairAndNoTlsPass) {
  EXPECT_TRUE(CheckTlsFiles(ServerConfig{}).ok());
  EXPECT_TRUE(CheckTlsFiles(Tls(cert_, key_)).ok()) << CheckTlsFiles(Tls(cert_, key_)).ToString();
  ServerConfig with_ca = Tls(cert_, key_);
  with_ca.tls_client_ca = cert_;
  EXPECT_TRUE(CheckTlsFiles(with_ca).ok());
}

TEST_F(TlsFilesTest, AKeyOfAnotherCertificateIsNamed) {
  const core::Status status = CheckTlsFiles(Tls(cert_, other_key_));
  EXPECT_EQ(status.code(), core::StatusCode::kInvalidArgument);
  EXPECT_TRUE(Has(status.message(), "tls_key (--tls-key): '" + other_key_ +
                                        "' is not the private key of the certificate in '" + cert_ +
                                        "'"))
      << status.message();
}

TEST_F(TlsFilesTest, GarbageAndSwappedFilesAreNamed) {
  std::string message = CheckTlsFiles(Tls(garbage_, key_)).message();
  EXPECT_TRUE(Has(message, "tls_cert (--tls-cert): '" + garbage_ + "' holds no PEM certificate"))
      << message;
  message = CheckTlsFiles(Tls(cert_, garbage_)).message();
  EXPECT_TRUE(Has(message, "tls_key (--tls-key): '" + garbage_ + "' holds no unencrypted PEM"))
      << message;
  message = CheckTlsFiles(Tls(key_, cert_)).message();  // the two flags swapped
  EXPECT_TRUE(Has(message, "tls_cert (--tls-cert): '" + key_ + "' holds no PEM certificate"))
      << message;
  ServerConfig bad_ca = Tls(cert_, key_);
  bad_ca.tls_client_ca = garbage_;
  message = CheckTlsFiles(bad_ca).message();
  EXPECT_TRUE(Has(message, "tls_client_ca (--tls-client-ca): '" + garbage_ + "'")) << message;
}

}  // namespace
}  // namespace zermelo::server
