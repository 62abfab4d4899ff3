// `zermelo` against fake Planner servers that refuse on cue: gRPC retries unary calls on
// UNAVAILABLE (client/service_config.h), the CLI retries a refused stream once
// (client/stream_retry.h), a --server list spreads calls over its servers, and a call that finds
// no server ends UNAVAILABLE.
#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "client/channel.h"
#include "client/client_flags.h"
#include "client/commands.h"
#include "client/service_config.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

const grpc::Status kShuttingDown{grpc::StatusCode::UNAVAILABLE, "the server is shutting down"};

// Refuses the next `list_refusals` ListForecasts and `plan_refusals` PlanMission calls with
// UNAVAILABLE; with `fail_after_message`, a plan sends one progress event and then fails so.
class FlakyPlanner final : public v1::Planner::Service {
 public:
  void Refuse(int list_refusals, int plan_refusals, bool fail_after_message) {
    const std::lock_guard lock(mutex_);
    list_refusals_ = list_refusals;
    plan_refusals_ = plan_refusals;
    fail_after_message_ = fail_after_message;
  }
  int list_calls() {
    const std::lock_guard lock(mutex_);
    return list_calls_;
  }
  int plan_calls() {
    const std::lock_guard lock(mutex_);
    return plan_calls_;
  }

  grpc::Status ListForecasts(grpc::ServerContext* /*context*/,
                             const v1::ListForecastsRequest* /*request*/,
                             v1::ListForecastsResponse* response) override {
    const std::lock_guard lock(mutex_);
    ++list_calls_;
    if (list_refusals_ > 0) {
      --list_refusals_;
      return kShuttingDown;
    }
    v1::Forecast& jet = *response->add_forecasts();
    jet.set_id("jet");
    jet.set_kind(v1::FORECAST_KIND_ANALYTIC);
    jet.set_loaded(true);
    return grpc::Status::OK;
  }

  grpc::Status PlanMission(grpc::ServerContext* /*context*/,
                           const v1::PlanMissionRequest* /*request*/,
                           grpc::ServerWriter<v1::PlanMissionEvent>* writer) override {
    bool fail_after_message = false;
    {
      const std::lock_guard lock(mutex_);
      ++plan_calls_;
      if (plan_refusals_ > 0) {
        --plan_refusals_;
        return kShuttingDown;
      }
      fail_after_message = fail_after_message_;
    }
    v1::PlanMissionEvent progress;
    progress.mutable_progress()->set_stage(v1::STAGE_SEARCHING);
    writer->Write(progress);
    if (fail_after_message) return kShuttingDown;
    v1::PlanMissionEvent result;
    result.mutable_result()->set_outcome(v1::OUTCOME_REACHED);
    v1::Plan& plan = *result.mutable_result()->mutable_plan();
    plan.set_forecast_id("jet");
    for (const double x : {1.2, 8.8}) {
      v1::Waypoint& waypoint = *plan.add_waypoints();
      waypoint.mutable_position()->mutable_frame()->set_x(x);
      waypoint.mutable_position()->mutable_frame()->set_y(0.0);
      waypoint.mutable_arrival()->set_field_time(x);
      waypoint.set_is_goal(x > 5.0);
    }
    plan.mutable_arrival()->set_field_time(8.8);
    writer->Write(result);
    return grpc::Status::OK;
  }

 private:
  std::mutex mutex_;
  int list_refusals_ = 0;
  int plan_refusals_ = 0;
  bool fail_after_message_ = false;
  int list_calls_ = 0;
  int plan_calls_ = 0;
};

struct FakeServer {
  FlakyPlanner planner;
  std::unique_ptr<grpc::Server> server;
  std::string address;

  void Start() {
    int port = 0;
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(&planner);
    server = builder.BuildAndStart();
    ASSERT_NE(server, nullptr);
    address = "127.0.0.1:" + std::to_string(port);
  }
  ~FakeServer() {
    if (server) server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
  }
  FakeServer() = default;
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;
  FakeServer(FakeServer&&) = delete;
  FakeServer& operator=(FakeServer&&) = delete;
};

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CliRun Zermelo(const std::vector<std::string>& args) {
  std::ostringstream out;
  std::ostringstream err;
  CliRun run;
  run.exit_code = RunZermelo(args, out, err, /*err_is_terminal=*/false);
  run.out = out.str();
  run.err = err.str();
  return run;
}

const std::vector<std::string> kPlanFlags = {"--forecast", "jet",   "--start", "1.2,0",
                                             "--goal",     "8.8,0", "--quiet"};

std::vector<std::string> PlanArgs(const std::string& address) {
  std::vector<std::string> args = {"plan", "--server", address};
  args.insert(args.end(), kPlanFlags.begin(), kPlanFlags.end());
  return args;
}

class LoadBalancingTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_NO_FATAL_FAILURE(fake_.Start()); }
  FakeServer fake_;
};

TEST_F(LoadBalancingTest, UnaryCallIsRetriedOnUnavailable) {
  fake_.planner.Refuse(kUnaryMaxAttempts - 1, 0, false);
  const CliRun run = Zermelo({"forecasts", "--server", fake_.address});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("jet"), std::string::npos) << run.out;
  EXPECT_EQ(fake_.planner.list_calls(), kUnaryMaxAttempts);
}

TEST_F(LoadBalancingTest, UnaryRetriesStopAtMaxAttempts) {
  fake_.planner.Refuse(kUnaryMaxAttempts + 5, 0, false);
  const CliRun run = Zermelo({"forecasts", "--server", fake_.address});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("UNAVAILABLE: the server is shutting down"), std::string::npos) << run.err;
  EXPECT_EQ(fake_.planner.list_calls(), kUnaryMaxAttempts);
}

TEST_F(LoadBalancingTest, PlanRefusedBeforeItsFirstMessageIsRetriedOnce) {
  fake_.planner.Refuse(0, 1, false);
  const CliRun run = Zermelo(PlanArgs(fake_.address));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("ETA"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("zermelo: plan: server unavailable (the server is shutting down); "
                         "retrying once"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(fake_.planner.plan_calls(), 2);
}

TEST_F(LoadBalancingTest, PlanRefusedTwiceFailsAfterOneRetry) {
  fake_.planner.Refuse(0, 2, false);
  const CliRun run = Zermelo(PlanArgs(fake_.address));
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("(after one retry)"), std::string::npos) << run.err;
  EXPECT_EQ(fake_.planner.plan_calls(), 2);
}

TEST_F(LoadBalancingTest, PlanFailingAfterItsFirstMessageIsNotRetried) {
  fake_.planner.Refuse(0, 0, true);
  const CliRun run = Zermelo(PlanArgs(fake_.address));
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("not retried: the server had already started the work"), std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("retrying once"), std::string::npos) << run.err;
  EXPECT_EQ(fake_.planner.plan_calls(), 1);
}

// Each run is a new channel, as each `zermelo` process is: its first call goes to the server that
// connects first, which the shuffled list makes any of them.
TEST(LoadBalancingListTest, SeparateRunsStartOnDifferentServers) {
  std::array<FakeServer, 3> fakes;
  std::string list;
  for (FakeServer& fake : fakes) {
    ASSERT_NO_FATAL_FAILURE(fake.Start());
    list += (list.empty() ? "" : ",") + fake.address;
  }
  constexpr int kRuns = 45;
  for (int i = 0; i < kRuns; ++i) {
    const CliRun run = Zermelo({"forecasts", "--server", list});
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  int total = 0;
  for (FakeServer& fake : fakes) {
    // The list is shuffled per run: a server missed by all 45 has probability 3 * (2/3)^45.
    EXPECT_GT(fake.planner.list_calls(), 0) << fake.address;
    total += fake.planner.list_calls();
  }
  EXPECT_EQ(total, kRuns);
}

TEST(LoadBalancingListTest, OneChannelRotatesOverItsServers) {
  std::array<FakeServer, 3> fakes;
  CommonFlags flags;
  flags.server.clear();
  for (FakeServer& fake : fakes) {
    ASSERT_NO_FATAL_FAILURE(fake.Start());
    flags.server += (flags.server.empty() ? "" : ",") + fake.address;
  }
  const std::shared_ptr<grpc::Channel> channel = MakeChannel(flags);
  const std::unique_ptr<v1::Planner::Stub> stub = v1::Planner::NewStub(channel);
  const auto list = [&] {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    v1::ListForecastsResponse response;
    return stub->ListForecasts(&context, {}, &response).ok();
  };
  const auto hit = [&] {
    return std::all_of(fakes.begin(), fakes.end(),
                       [](FakeServer& fake) { return fake.planner.list_calls() > 0; });
  };
  // Until every connection is up (round_robin picks among the ready ones); pick_first would stay
  // on one server for ever, so this is bounded far above any loopback connect.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!hit() && std::chrono::steady_clock::now() < give_up) {
    ASSERT_TRUE(list());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(hit()) << "a server got no call from one round_robin channel";
  std::array<int, 3> before{};
  for (std::size_t i = 0; i < fakes.size(); ++i) before[i] = fakes[i].planner.list_calls();
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(list());
  for (std::size_t i = 0; i < fakes.size(); ++i) {
    EXPECT_EQ(fakes[i].planner.list_calls() - before[i], 10) << "strict rotation: " << i;
  }
}

TEST(LoadBalancingListTest, ListWithAStoppedServerFailsNoCall) {
  std::array<FakeServer, 2> fakes;
  for (FakeServer& fake : fakes) ASSERT_NO_FATAL_FAILURE(fake.Start());
  const std::string stopped = fakes[1].address;
  fakes[1].server->Shutdown(std::chrono::system_clock::now());
  fakes[1].server->Wait();
  for (int i = 0; i < 20; ++i) {
    const CliRun run = Zermelo({"forecasts", "--server", stopped + "," + fakes[0].address});
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  EXPECT_EQ(fakes[0].planner.list_calls(), 20);
}

TEST(LoadBalancingNoServerTest, DeadlineWithNoServerReachableIsUnavailable) {
  // A port nothing listens on: bound to 127.0.0.1:0 to learn a free one, then closed.
  const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(socket_fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  ASSERT_EQ(bind(socket_fd, reinterpret_cast<sockaddr*>(&address), length), 0);
  ASSERT_EQ(getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const int port = ntohs(address.sin_port);
  close(socket_fd);
  // forecasts waits for a ready server (waitForReady) until --timeout.
  const CliRun run =
      Zermelo({"forecasts", "--server", "127.0.0.1:" + std::to_string(port), "--timeout", "1s"});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("forecasts failed: UNAVAILABLE: no server was reachable before the "
                         "deadline"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace zermelo::client
