#include "server/auth.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <gtest/gtest.h>

#include "grpc/health/v1/health.grpc.pb.h"
#include "server/rate_limited_log.h"
#include "server/server_config.h"
#include "tests/server/log_capture.h"
#include "tests/server/temp_dir.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::server {
namespace {

using core::StatusCode;
using test_util::TempDir;

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

bool HaveOpenssl() {
  return std::system("openssl version > /dev/null 2>&1") == 0;  // NOLINT(concurrency-mt-unsafe)
}

// A throwaway self-signed certificate and key, `name`.crt and `name`.key in dir.
bool MakeCertificate(const std::filesystem::path& dir, const std::string& name,
                     const std::string& common_name) {
  const std::string base = (dir / name).string();
  const std::string command =
      "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 "
      "-subj /CN=" +
      common_name + " -addext subjectAltName=DNS:" + common_name + " -keyout '" + base +
      ".key' -out '" + base + ".crt' > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;  // NOLINT(concurrency-mt-unsafe)
}

// A TLS server on 127.0.0.1 (a port the kernel picks) serving the health service. (An
// unimplemented Planner service gives it the callback queue a server needs to start.)
class TlsServer {
 public:
  explicit TlsServer(const std::shared_ptr<grpc::ServerCredentials>& credentials) {
    grpc::EnableDefaultHealthCheckService(true);
    grpc::ServerBuilder builder;
    builder.RegisterService(&planner_);
    builder.AddListeningPort("127.0.0.1:0", credentials, &port_);
    server_ = builder.BuildAndStart();
  }
  ~TlsServer() {
    if (server_) server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
  }
  TlsServer(const TlsServer&) = delete;
  TlsServer& operator=(const TlsServer&) = delete;
  TlsServer(TlsServer&&) = delete;
  TlsServer& operator=(TlsServer&&) = delete;

  bool started() const { return server_ != nullptr && port_ > 0; }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  zermelo::v1::Planner::CallbackService planner_;
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
};

struct Client {
  std::string root_cert;          // trusted server certificate
  std::string cert, key;          // client certificate, if any
  std::string token;              // sent as a call credential, if any
  std::string raw_authorization;  // sent as metadata as is, if any
};

Client Trusting(const std::string& root_cert) {
  Client client;
  client.root_cert = root_cert;
  return client;
}
Client WithToken(const std::string& root_cert, const std::string& token) {
  Client client = Trusting(root_cert);
  client.token = token;
  return client;
}
Client WithAuthorization(const std::string& root_cert, const std::string& value) {
  Client client = Trusting(root_cert);
  client.raw_authorization = value;
  return client;
}
Client WithCertificate(const std::string& root_cert, const std::string& cert,
                       const std::string& key) {
  Client client = Trusting(root_cert);
  client.cert = cert;
  client.key = key;
  return client;
}

grpc::Status CheckHealth(const std::string& address, const Client& client) {
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = client.root_cert;
  ssl.pem_cert_chain = client.cert;
  ssl.pem_private_key = client.key;
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::SslCredentials(ssl);
  if (!client.token.empty()) {
    credentials =
        grpc::CompositeChannelCredentials(credentials, grpc::AccessTokenCredentials(client.token));
  }
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  const auto channel = grpc::CreateCustomChannel(address, credentials, args);
  const auto stub = grpc::health::v1::Health::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  if (!client.raw_authorization.empty()) {
    context.AddMetadata("authorization", client.raw_authorization);
  }
  grpc::health::v1::HealthCheckRequest request;
  grpc::health::v1::HealthCheckResponse response;
  grpc::Status status = stub->Check(&context, request, &response);
  if (status.ok() && response.status() != grpc::health::v1::HealthCheckResponse::SERVING) {
    return {grpc::StatusCode::INTERNAL, "health check answered but not SERVING"};
  }
  return status;
}

class AuthTlsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HaveOpenssl()) GTEST_SKIP() << "the openssl command is not installed: no certificates";
    ASSERT_FALSE(dir_.path().empty());
    ASSERT_TRUE(MakeCertificate(dir_.path(), "server", "localhost"));
    config_.listen = "127.0.0.1:0";
    config_.tls_cert = (dir_.path() / "server.crt").string();
    config_.tls_key = (dir_.path() / "server.key").string();
    server_cert_ = ReadFile(config_.tls_cert);
    ASSERT_FALSE(server_cert_.empty());
  }

  TempDir dir_;
  ServerConfig config_;
  std::string server_cert_;
};

TEST_F(AuthTlsTest, BearerTokensOverTls) {
  const core::Result<std::shared_ptr<grpc::ServerCredentials>> credentials =
      BuildServerCredentials(config_, {"first-token", "second-token"});
  ASSERT_TRUE(credentials.ok()) << credentials.status().ToString();
  const TlsServer server(*credentials);
  ASSERT_TRUE(server.started());

  const grpc::Status none = CheckHealth(server.address(), Trusting(server_cert_));
  EXPECT_EQ(none.error_code(), grpc::StatusCode::UNAUTHENTICATED) << none.error_message();
  EXPECT_EQ(none.error_message(), "missing bearer token");

  const grpc::Status wrong = CheckHealth(server.address(), WithToken(server_cert_, "second-tokem"));
  EXPECT_EQ(wrong.error_code(), grpc::StatusCode::UNAUTHENTICATED) << wrong.error_message();
  EXPECT_EQ(wrong.error_message(), "invalid bearer token");

  const grpc::Status prefix = CheckHealth(server.address(), WithToken(server_cert_, "first"));
  EXPECT_EQ(prefix.error_code(), grpc::StatusCode::UNAUTHENTICATED);

  const grpc::Status basic =
      CheckHealth(server.address(), WithAuthorization(server_cert_, "Basic Zmlyc3Q="));
  EXPECT_EQ(basic.error_message(), "missing bearer token");

  const grpc::Status right = CheckHealth(server.address(), WithToken(server_cert_, "second-token"));
  EXPECT_TRUE(right.ok()) << right.error_code() << ": " << right.error_message();

  const grpc::Status metadata =
      CheckHealth(server.address(), WithAuthorization(server_cert_, "Bearer first-token"));
  EXPECT_TRUE(metadata.ok()) << metadata.error_code() << ": " << metadata.error_message();
}

TEST_F(AuthTlsTest, TlsWithoutTokensNeedsNone) {
  const core::Result<std::shared_ptr<grpc::ServerCredentials>> credentials =
      BuildServerCredentials(config_, {});
  ASSERT_TRUE(credentials.ok()) << credentials.status().ToString();
  const TlsServer server(*credentials);
  ASSERT_TRUE(server.started());
  const grpc::Status status = CheckHealth(server.address(), Trusting(server_cert_));
  EXPECT_TRUE(status.ok()) << status.error_code() << ": " << status.error_message();
}

TEST_F(AuthTlsTest, RequiredClientCertificates) {
  ASSERT_TRUE(MakeCertificate(dir_.path(), "client", "glider-ops"));
  ASSERT_TRUE(MakeCertificate(dir_.path(), "stranger", "stranger"));
  config_.tls_client_ca = (dir_.path() / "client.crt").string();  // self-signed: its own CA
  const core::Result<std::shared_ptr<grpc::ServerCredentials>> credentials =
      BuildServerCredentials(config_, {});
  ASSERT_TRUE(credentials.ok()) << credentials.status().ToString();
  const TlsServer server(*credentials);
  ASSERT_TRUE(server.started());

  const grpc::Status without = CheckHealth(server.address(), Trusting(server_cert_));
  EXPECT_FALSE(without.ok()) << "a client without a certificate was let in";
  std::cout << "without a client certificate: " << without.error_code() << " "
            << without.error_message() << "\n";

  const grpc::Status stranger = CheckHealth(
      server.address(), WithCertificate(server_cert_, ReadFile(dir_.path() / "stranger.crt"),
                                        ReadFile(dir_.path() / "stranger.key")));
  EXPECT_FALSE(stranger.ok()) << "a certificate the CA did not sign was let in";

  const grpc::Status with = CheckHealth(
      server.address(), WithCertificate(server_cert_, ReadFile(dir_.path() / "client.crt"),
                                        ReadFile(dir_.path() / "client.key")));
  EXPECT_TRUE(with.ok()) << with.error_code() << ": " << with.error_message();
}

TEST(AuthTest, PlaintextWithoutTls) {
  const core::Result<std::shared_ptr<grpc::ServerCredentials>> credentials =
      BuildServerCredentials(ServerConfig{}, {});
  ASSERT_TRUE(credentials.ok());
  EXPECT_NE(*credentials, nullptr);
  const core::Result<std::shared_ptr<grpc::ServerCredentials>> tokens =
      BuildServerCredentials(ServerConfig{}, {"t"});
  ASSERT_FALSE(tokens.ok());
  EXPECT_EQ(tokens.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(tokens.status().message().find("token_file"), std::string::npos);
}

TEST(AuthTest, UnreadableOrNonPemFilesAreNamed) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  ServerConfig config;
  config.tls_cert = (dir.path() / "missing.crt").string();
  config.tls_key = dir.Write("key.pem", "-----BEGIN PRIVATE KEY-----\n").string();
  core::Result<std::shared_ptr<grpc::ServerCredentials>> credentials =
      BuildServerCredentials(config, {});
  ASSERT_FALSE(credentials.ok());
  EXPECT_EQ(credentials.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(credentials.status().message().find("tls_cert"), std::string::npos);
  EXPECT_NE(credentials.status().message().find(config.tls_cert), std::string::npos);

  config.tls_cert = dir.Write("cert.txt", "not a certificate").string();
  credentials = BuildServerCredentials(config, {});
  ASSERT_FALSE(credentials.ok());
  EXPECT_NE(credentials.status().message().find("no PEM"), std::string::npos);
  EXPECT_NE(credentials.status().message().find(config.tls_cert), std::string::npos);
}

TEST(AuthTest, ConstantTimeEquals) {
  EXPECT_TRUE(ConstantTimeEquals("abc", "abc"));
  EXPECT_TRUE(ConstantTimeEquals("", ""));
  EXPECT_FALSE(ConstantTimeEquals("abd", "abc"));
  EXPECT_FALSE(ConstantTimeEquals("ab", "abc"));
  EXPECT_FALSE(ConstantTimeEquals("abcd", "abc"));
  EXPECT_FALSE(ConstantTimeEquals(std::string("ab\0", 3), "ab"));
}

// Refusals are counted, and logged at once but not once per attempt.
TEST(AuthTest, FailedAuthenticationsAreCountedAndLoggedRateLimited) {
  test::LogCapture log;
  BearerTokenProcessor processor({"s3cret"});
  grpc::AuthMetadataProcessor::InputMetadata metadata;
  const std::string bad = "Bearer wrong";
  metadata.insert({grpc::string_ref("authorization"), grpc::string_ref(bad)});
  for (int i = 0; i < 5; ++i) {
    grpc::AuthMetadataProcessor::OutputMetadata consumed;
    grpc::AuthMetadataProcessor::OutputMetadata response;
    EXPECT_EQ(processor.Process(metadata, nullptr, &consumed, &response).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
  }
  EXPECT_EQ(processor.failures(), 5U);
  const std::vector<std::string> lines = log.LinesWith("auth: refused");
  ASSERT_EQ(lines.size(), 1U) << "one line per interval, however many attempts";
  EXPECT_NE(lines[0].find("invalid bearer token"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[0].find("wrong"), std::string::npos) << "never the token";
}

TEST(RateLimitedLogTest, HeldBackEventsAreCountedInTheNextLine) {
  using Clock = RateLimitedLog::Clock;
  RateLimitedLog limiter(std::chrono::seconds(10));
  const Clock::time_point t0{};
  EXPECT_EQ(limiter.Record(t0 + std::chrono::hours(1)), 1U) << "the first is logged at once";
  EXPECT_FALSE(limiter.Record(t0 + std::chrono::hours(1) + std::chrono::seconds(1)));
  EXPECT_FALSE(limiter.Record(t0 + std::chrono::hours(1) + std::chrono::seconds(9)));
  EXPECT_EQ(limiter.Record(t0 + std::chrono::hours(1) + std::chrono::seconds(10)), 3U);
}

}  // namespace
}  // namespace zermelo::server
