// The whole `zermelo` command line run against a fake Planner (and Health) service on
// 127.0.0.1:0 with canned streams and errors: the server of issue 5 is written elsewhere.
#include "client/commands.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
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
#include <nlohmann/json.hpp>
#include <sys/socket.h>
#include <unistd.h>

#include "client/time_text.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "plan/plan_command.h"
#include "tests/support/test_pem.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;
using grpc::health::v1::HealthCheckRequest;
using grpc::health::v1::HealthCheckResponse;

class FakePlanner final : public v1::Planner::Service {
 public:
  // What PlanMission and OptimizeDeparture answer: these events, then this status; with
  // `wait_for_cancel`, the call is held open until the client's deadline cancels it.
  void Answer(std::vector<v1::PlanMissionEvent> plan_events,
              std::vector<v1::OptimizeDepartureEvent> departure_events, grpc::Status status,
              bool wait_for_cancel) {
    const std::lock_guard lock(mutex_);
    plan_events_ = std::move(plan_events);
    departure_events_ = std::move(departure_events);
    status_ = std::move(status);
    wait_for_cancel_ = wait_for_cancel;
  }

  grpc::Status ListForecasts(grpc::ServerContext* /*context*/,
                             const v1::ListForecastsRequest* /*request*/,
                             v1::ListForecastsResponse* response) override {
    const std::lock_guard lock(mutex_);
    ++list_calls_;
    v1::Forecast& jet = *response->add_forecasts();
    jet.set_id("jet");
    jet.set_kind(v1::FORECAST_KIND_ANALYTIC);
    jet.set_loaded(true);
    jet.mutable_first_time()->set_field_time(0.0);
    v1::Forecast& wcofs = *response->add_forecasts();
    wcofs.set_id("wcofs");
    wcofs.set_kind(v1::FORECAST_KIND_CURVILINEAR);
    wcofs.set_loaded(true);
    wcofs.mutable_area()->set_west_deg(-130.0);
    wcofs.mutable_area()->set_east_deg(-120.0);
    wcofs.mutable_area()->set_south_deg(40.0);
    wcofs.mutable_area()->set_north_deg(50.0);
    *wcofs.mutable_first_time()->mutable_utc() = *ParseRfc3339("2024-10-29T00:00:00Z");
    *wcofs.mutable_last_time()->mutable_utc() = *ParseRfc3339("2024-11-01T00:00:00Z");
    wcofs.set_time_steps(73);
    wcofs.add_depth_levels_m(0.0);
    wcofs.add_depth_levels_m(500.0);
    wcofs.set_bytes_in_memory(64ULL * 1024 * 1024);
    if (!extra_id_.empty()) response->add_forecasts()->set_id(extra_id_);
    response->set_cache_bytes_used(64ULL * 1024 * 1024);
    response->set_cache_bytes_limit(1024ULL * 1024 * 1024);
    return grpc::Status::OK;
  }

  grpc::Status LoadForecast(grpc::ServerContext* context, const v1::LoadForecastRequest* request,
                            v1::LoadForecastResponse* response) override {
    const std::lock_guard lock(mutex_);
    last_load_ = *request;
    const auto sent = context->client_metadata().find("x-request-id");
    load_request_ids_.push_back(sent == context->client_metadata().end()
                                    ? "<none>"
                                    : std::string(sent->second.data(), sent->second.size()));
    if (!trailer_request_id_.empty()) {
      context->AddTrailingMetadata("x-request-id", trailer_request_id_);
    }
    if (request->id() != "wcofs") {
      return {grpc::StatusCode::NOT_FOUND, "no file " + request->id() + ".nc"};
    }
    response->mutable_forecast()->set_id("wcofs");
    response->mutable_forecast()->set_description("WCOFS subset");
    *response->mutable_load_time() = ToDuration(2.5);
    response->add_evicted("hycom");
    return grpc::Status::OK;
  }

  grpc::Status SampleCurrents(grpc::ServerContext* /*context*/,
                              const v1::SampleCurrentsRequest* request,
                              v1::SampleCurrentsResponse* response) override {
    const std::lock_guard lock(mutex_);
    last_sample_ = *request;
    for (int i = 0; i < request->points_size(); ++i) {
      v1::CurrentSample& sample = *response->add_samples();
      *sample.mutable_point() = request->points(i);
      sample.set_valid(i == 0);
      sample.set_east_mps(i == 0 ? 0.3 : 0.0);
      sample.set_north_mps(i == 0 ? 0.4 : 0.0);
    }
    return grpc::Status::OK;
  }

  grpc::Status PlanMission(grpc::ServerContext* context, const v1::PlanMissionRequest* request,
                           grpc::ServerWriter<v1::PlanMissionEvent>* writer) override {
    std::vector<v1::PlanMissionEvent> events;
    {
      const std::lock_guard lock(mutex_);
      ++plan_calls_;
      last_mission_ = request->mission();
      const auto token = context->client_metadata().find("authorization");
      last_authorization_ = token == context->client_metadata().end()
                                ? ""
                                : std::string(token->second.data(), token->second.size());
      events = plan_events_;
    }
    for (const v1::PlanMissionEvent& event : events) writer->Write(event);
    return Finish(context);
  }

  grpc::Status OptimizeDeparture(grpc::ServerContext* context,
                                 const v1::OptimizeDepartureRequest* request,
                                 grpc::ServerWriter<v1::OptimizeDepartureEvent>* writer) override {
    std::vector<v1::OptimizeDepartureEvent> events;
    {
      const std::lock_guard lock(mutex_);
      ++departure_calls_;
      last_departure_ = *request;
      events = departure_events_;
    }
    for (const v1::OptimizeDepartureEvent& event : events) writer->Write(event);
    return Finish(context);
  }

  // LoadForecast answers with this x-request-id in its trailers (empty: none, as an old server).
  void ReturnRequestId(std::string id) {
    const std::lock_guard lock(mutex_);
    trailer_request_id_ = std::move(id);
  }
  // The x-request-id of each LoadForecast call ("<none>" when it had none).
  std::vector<std::string> load_request_ids() {
    const std::lock_guard lock(mutex_);
    return load_request_ids_;
  }

  // A third forecast in ListForecasts, with this id.
  void AddForecast(std::string id) {
    const std::lock_guard lock(mutex_);
    extra_id_ = std::move(id);
  }

  // Waits (bounded) until a held call has seen its cancellation.
  bool WaitForCancelSeen() {
    std::unique_lock lock(mutex_);
    return cancel_seen_changed_.wait_for(lock, std::chrono::seconds(60),
                                         [this] { return cancel_seen_; });
  }

  int list_calls() {
    const std::lock_guard lock(mutex_);
    return list_calls_;
  }
  int plan_calls() {
    const std::lock_guard lock(mutex_);
    return plan_calls_;
  }
  int departure_calls() {
    const std::lock_guard lock(mutex_);
    return departure_calls_;
  }
  v1::MissionRequest last_mission() {
    const std::lock_guard lock(mutex_);
    return last_mission_;
  }
  v1::OptimizeDepartureRequest last_departure() {
    const std::lock_guard lock(mutex_);
    return last_departure_;
  }
  v1::LoadForecastRequest last_load() {
    const std::lock_guard lock(mutex_);
    return last_load_;
  }
  v1::SampleCurrentsRequest last_sample() {
    const std::lock_guard lock(mutex_);
    return last_sample_;
  }
  std::string last_authorization() {
    const std::lock_guard lock(mutex_);
    return last_authorization_;
  }

 private:
  grpc::Status Finish(grpc::ServerContext* context) {
    bool wait = false;
    grpc::Status status;
    {
      const std::lock_guard lock(mutex_);
      wait = wait_for_cancel_;
      status = status_;
    }
    if (wait) {
      // The sync API has no cancellation callback: poll, bounded so nothing hangs.
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      while (!context->IsCancelled() && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      const std::lock_guard lock(mutex_);
      cancel_seen_ = context->IsCancelled();
      cancel_seen_changed_.notify_all();
      return grpc::Status::CANCELLED;
    }
    return status;
  }

  std::mutex mutex_;
  std::condition_variable cancel_seen_changed_;
  std::vector<v1::PlanMissionEvent> plan_events_;
  std::vector<v1::OptimizeDepartureEvent> departure_events_;
  grpc::Status status_;
  bool wait_for_cancel_ = false;
  bool cancel_seen_ = false;
  int list_calls_ = 0;
  int plan_calls_ = 0;
  int departure_calls_ = 0;
  v1::MissionRequest last_mission_;
  v1::OptimizeDepartureRequest last_departure_;
  v1::LoadForecastRequest last_load_;
  v1::SampleCurrentsRequest last_sample_;
  std::string last_authorization_;
  std::string extra_id_;
  std::string trailer_request_id_;
  std::vector<std::string> load_request_ids_;
};

class FakeHealth final : public grpc::health::v1::Health::Service {
 public:
  void Set(HealthCheckResponse::ServingStatus status) {
    const std::lock_guard lock(mutex_);
    status_ = status;
  }
  grpc::Status Check(grpc::ServerContext* /*context*/, const HealthCheckRequest* /*request*/,
                     HealthCheckResponse* response) override {
    const std::lock_guard lock(mutex_);
    response->set_status(status_);
    return grpc::Status::OK;
  }

 private:
  std::mutex mutex_;
  HealthCheckResponse::ServingStatus status_ = HealthCheckResponse::SERVING;
};

v1::PlanMissionEvent ProgressEvent(v1::Stage stage, double fraction) {
  v1::PlanMissionEvent event;
  event.mutable_progress()->set_stage(stage);
  event.mutable_progress()->set_fraction(fraction);
  event.mutable_progress()->set_settled_vertices(static_cast<std::int64_t>(fraction * 1000));
  return event;
}

v1::PlanResult ReachedResult() {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_REACHED);
  v1::Plan& plan = *result.mutable_plan();
  plan.set_forecast_id("wcofs");
  for (const double lon : {-124.5, -124.0}) {
    v1::Waypoint& waypoint = *plan.add_waypoints();
    waypoint.mutable_position()->mutable_geo()->set_lon_deg(lon);
    waypoint.mutable_position()->mutable_geo()->set_lat_deg(48.25);
    *waypoint.mutable_arrival()->mutable_utc() =
        *ParseRfc3339(lon < -124.2 ? "2024-10-29T00:00:00Z" : "2024-10-29T10:30:00Z");
    waypoint.set_is_goal(lon > -124.2);
  }
  v1::Leg& leg = *plan.add_legs();
  *leg.mutable_duration()->mutable_duration() = ToDuration(10.5 * 3600);
  leg.set_heading_deg(95.0);
  leg.set_course_deg(90.0);
  *plan.mutable_arrival()->mutable_utc() = *ParseRfc3339("2024-10-29T10:30:00Z");
  *plan.mutable_travel_time()->mutable_duration() = ToDuration(10.5 * 3600);
  for (const char* name : {"goto_l10.ma", "goto_l11.ma"}) {
    v1::ExportedFile& file = *result.add_exports();
    file.set_format(v1::EXPORT_FORMAT_SLOCUM_GOTO);
    file.set_file_name(name);
    file.set_content(std::string("contents of ") + name);
  }
  v1::ExportedFile& geojson = *result.add_exports();
  geojson.set_format(v1::EXPORT_FORMAT_GEOJSON);
  geojson.set_file_name("plan.geojson");
  geojson.set_content(R"({"type": "FeatureCollection"})");
  return result;
}

v1::PlanMissionEvent ResultEvent(const v1::PlanResult& result) {
  v1::PlanMissionEvent event;
  *event.mutable_result() = result;
  return event;
}

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

class CommandsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = std::filesystem::temp_directory_path() / "zermelo_cli_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", ServerCredentials(), &port_);
    builder.RegisterService(&planner_);
    builder.RegisterService(&health_);
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
    ASSERT_GT(port_, 0);
    server_address_ = "127.0.0.1:" + std::to_string(port_);
  }
  // The fake server's credentials (dir_ exists when this is called).
  virtual std::shared_ptr<grpc::ServerCredentials> ServerCredentials() {
    return grpc::InsecureServerCredentials();
  }
  void TearDown() override {
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
    std::filesystem::remove_all(dir_);
  }

  CliRun Zermelo(const std::string& command, std::vector<std::string> flags) {
    std::vector<std::string> args = {command, "--server", server_address_};
    args.insert(args.end(), flags.begin(), flags.end());
    std::ostringstream out;
    std::ostringstream err;
    CliRun run;
    run.exit_code = RunZermelo(args, out, err, /*err_is_terminal=*/false);
    run.out = out.str();
    run.err = err.str();
    std::cout << "$ zermelo " << command << " ... -> " << run.exit_code << "\n"
              << run.out << run.err;
    return run;
  }

  static std::vector<std::string> GeoPlanFlags() {
    return {"--forecast", "wcofs",      "--start",  "-124.5,48.25",
            "--goal",     "-124,48.25", "--depart", "2024-10-29T00:00:00Z"};
  }

  FakePlanner planner_;
  FakeHealth health_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  std::string server_address_;
  std::string dir_;
};

TEST_F(CommandsTest, PlanShowsProgressThenTheTableAndWritesTheFiles) {
  planner_.Answer({ProgressEvent(v1::STAGE_SEARCHING, 0.2), ProgressEvent(v1::STAGE_SEARCHING, 0.6),
                   ProgressEvent(v1::STAGE_SMOOTHING, 0.9), ResultEvent(ReachedResult())},
                  {}, grpc::Status::OK, false);
  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"-o", dir_ + "/goto_l10.ma", "--geojson", dir_ + "/route.geojson"});
  const CliRun run = Zermelo("plan", flags);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.err.find(" 20% searching"), std::string::npos);
  EXPECT_EQ(run.err.find(" 60% searching"), std::string::npos);  // one line per stage
  EXPECT_NE(run.err.find(" 90% smoothing"), std::string::npos);
  EXPECT_NE(run.out.find("-12430.0000"), std::string::npos);
  EXPECT_NE(run.out.find("ETA 2024-10-29T10:30:00Z (travel 10 h 30 min, 2 waypoints)"),
            std::string::npos);
  EXPECT_NE(run.out.find("wrote " + dir_ + "/goto_l11.ma"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/goto_l10.ma"));
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/route.geojson"));

  const v1::MissionRequest mission = planner_.last_mission();
  EXPECT_EQ(mission.forecast_id(), "wcofs");
  EXPECT_TRUE(mission.start().has_geo());
  EXPECT_TRUE(mission.depart().has_utc());
  ASSERT_EQ(mission.exports_size(), 2);
  EXPECT_EQ(mission.exports(0), v1::EXPORT_FORMAT_SLOCUM_GOTO);
  EXPECT_EQ(mission.exports(1), v1::EXPORT_FORMAT_GEOJSON);
  EXPECT_EQ(mission.goto_options().list_number(), 10);
  EXPECT_EQ(planner_.list_calls(), 1);
}

TEST_F(CommandsTest, DashIsStandardInputAndOutput) {
  planner_.Answer({ResultEvent(ReachedResult())}, {}, grpc::Status::OK, false);
  std::istringstream in(
      "behavior_name=goto_list\n<start:b_arg>\nb_arg: num_waypoints(nodim) 1\n"
      "<end:b_arg>\n<start:waypoints>\n-12400 4815\n<end:waypoints>\n");
  std::ostringstream out;
  std::ostringstream err;
  const int code = RunZermelo({"plan", "--server", server_address_, "--forecast", "wcofs",
                               "--start", "-124.5,48.25", "--goals-file", "-", "--geojson", "-"},
                              in, out, err, false);
  EXPECT_EQ(code, 0) << err.str();
  const v1::MissionRequest mission = planner_.last_mission();
  EXPECT_EQ(mission.goals_goto().file_name(), "stdin");
  EXPECT_NE(mission.goals_goto().text().find("-12400 4815"), std::string::npos);
  // Standard output holds the file alone; the plan goes to stderr.
  std::string geojson;
  const v1::PlanResult reached = ReachedResult();
  for (const v1::ExportedFile& file : reached.exports()) {
    if (file.format() == v1::EXPORT_FORMAT_GEOJSON) geojson = file.content();
  }
  ASSERT_FALSE(geojson.empty());
  EXPECT_EQ(out.str(), geojson);
  EXPECT_NE(err.str().find("ETA 2024-10-29T10:30:00Z"), std::string::npos);
  EXPECT_NE(err.str().find("wrote standard output"), std::string::npos);
}

TEST_F(CommandsTest, StandardOutputHasOneTaker) {
  std::vector<std::string> two = GeoPlanFlags();
  two.insert(two.end(), {"--geojson", "-", "--kml", "-"});
  const CliRun both = Zermelo("plan", two);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_EQ(both.err,
            "zermelo: --kml: standard output (-) is --geojson's already; give a file name\n");
  std::vector<std::string> json = GeoPlanFlags();
  json.insert(json.end(), {"-o", "-", "--json"});
  const CliRun with_json = Zermelo("plan", json);
  EXPECT_EQ(with_json.exit_code, 2);
  EXPECT_EQ(with_json.err, "zermelo: --json: standard output is -o's file (-o -)\n");
  std::istringstream nothing;
  std::ostringstream out;
  std::ostringstream err;
  EXPECT_EQ(RunZermelo({"plan", "--server", server_address_, "--forecast", "wcofs", "--start",
                        "-124.5,48.25", "--goals-file", "-"},
                       nothing, out, err, false),
            2);
  EXPECT_EQ(err.str(), "zermelo: --goals-file: standard input is empty\n");
  EXPECT_EQ(planner_.list_calls(), 0);
}

TEST_F(CommandsTest, AnalyticForecastSendsFramePositionsAndFieldTimes) {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_UNREACHABLE);
  result.set_reason("no route before the field's end");
  planner_.Answer({ResultEvent(result)}, {}, grpc::Status::OK, false);
  const CliRun run = Zermelo("plan", {"--forecast", "jet", "--start", "1.2,-2", "--goal", "8.8,2",
                                      "--depart", "0", "--speed", "1"});
  const v1::MissionRequest mission = planner_.last_mission();
  EXPECT_EQ(mission.forecast_id(), "jet");
  EXPECT_TRUE(mission.start().has_frame());
  EXPECT_TRUE(mission.goals(0).has_frame());
  EXPECT_TRUE(mission.depart().has_field_time());
  EXPECT_EQ(mission.grid_spacing_m(), 0.4);
  EXPECT_EQ(run.exit_code, 4);
}

TEST_F(CommandsTest, UnreachableExitsWithFourAndTheReason) {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_UNREACHABLE);
  result.set_reason("the current at the goal exceeds the glider's speed");
  planner_.Answer({ProgressEvent(v1::STAGE_SEARCHING, 0.5), ResultEvent(result)}, {},
                  grpc::Status::OK, false);
  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"-o", dir_ + "/goto_l10.ma"});
  const CliRun run = Zermelo("plan", flags);
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_NE(run.out.find("unreachable: the current at the goal exceeds the glider's speed"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/goto_l10.ma"));
}

TEST_F(CommandsTest, ErrorStatusIsOneLineAndItsExitCode) {
  planner_.Answer({ProgressEvent(v1::STAGE_QUEUED, 0.0)}, {},
                  grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                               "goals[0].geo: lat_deg must be within -90..90"),
                  false);
  const CliRun run = Zermelo("plan", GeoPlanFlags());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("zermelo: plan failed: INVALID_ARGUMENT: goals[0].geo: lat_deg must be "
                         "within -90..90 (server " +
                         server_address_ + ", request id "),
            std::string::npos)
      << run.err;
  EXPECT_TRUE(run.out.empty());

  planner_.Answer({}, {}, grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, "queue full"), false);
  EXPECT_EQ(Zermelo("plan", GeoPlanFlags()).exit_code, 5);
  planner_.Answer({}, {}, grpc::Status(grpc::StatusCode::INTERNAL, "bug"), false);
  EXPECT_EQ(Zermelo("plan", GeoPlanFlags()).exit_code, 1);
  planner_.Answer({}, {}, grpc::Status::OK, false);  // a stream without a result
  const CliRun empty = Zermelo("plan", GeoPlanFlags());
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.err.find("the stream had no result"), std::string::npos);
}

// Every call carries an x-request-id, and an error prints it so that the server's log line can
// be found: the one the server returned, else the one sent.
TEST_F(CommandsTest, ErrorsPrintTheRequestId) {
  const CliRun given = Zermelo("load", {"nosuch", "--request-id", "ticket-17"});
  EXPECT_EQ(given.exit_code, 2);
  EXPECT_NE(given.err.find("zermelo: load failed: NOT_FOUND: no file nosuch.nc (server " +
                           server_address_ + ", request id ticket-17)\n"),
            std::string::npos)
      << given.err;

  const CliRun generated = Zermelo("load", {"nosuch"});
  EXPECT_EQ(generated.exit_code, 2);
  ASSERT_EQ(planner_.load_request_ids().size(), 2U);
  const std::string sent = planner_.load_request_ids()[1];
  EXPECT_EQ(planner_.load_request_ids()[0], "ticket-17");
  EXPECT_EQ(sent.size(), 32U) << sent;
  EXPECT_EQ(sent.find_first_not_of("0123456789abcdef"), std::string::npos) << sent;
  EXPECT_NE(generated.err.find(", request id " + sent + ")\n"), std::string::npos) << generated.err;

  planner_.ReturnRequestId("server-chose-this");
  const CliRun returned = Zermelo("load", {"nosuch", "--request-id", "ticket-18"});
  EXPECT_NE(returned.err.find(", request id server-chose-this)\n"), std::string::npos)
      << returned.err;
  EXPECT_EQ(planner_.load_request_ids().back(), "ticket-18");

  // Not sent: refused before any call, naming the flag.
  const CliRun too_long = Zermelo("load", {"nosuch", "--request-id", std::string(129, 'x')});
  EXPECT_EQ(too_long.exit_code, 2);
  EXPECT_NE(too_long.err.find("zermelo: --request-id: at most 128 bytes (got 129)"),
            std::string::npos)
      << too_long.err;
  const CliRun control = Zermelo("load", {"nosuch", "--request-id", "a\tb"});
  EXPECT_EQ(control.exit_code, 2);
  EXPECT_NE(control.err.find("--request-id: only printable ASCII"), std::string::npos);
  EXPECT_EQ(planner_.load_request_ids().size(), 3U);
}

TEST_F(CommandsTest, DeadlineStopsTheCallWithFive) {
  planner_.Answer({ProgressEvent(v1::STAGE_SEARCHING, 0.1)}, {}, grpc::Status::OK, true);
  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"--timeout", "0.5s"});
  const CliRun run = Zermelo("plan", flags);
  EXPECT_EQ(run.exit_code, 5);
  EXPECT_NE(run.err.find("zermelo: plan failed: DEADLINE_EXCEEDED"), std::string::npos);
  EXPECT_TRUE(planner_.WaitForCancelSeen());
}

TEST_F(CommandsTest, UnknownForecastListsTheIdsAndPlansNothing) {
  const CliRun run = Zermelo("plan", {"--forecast", "hycom", "--start", "0,0", "--goal", "1,1"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--forecast: the server has no forecast 'hycom' (it has: jet, wcofs)"),
            std::string::npos);
  EXPECT_EQ(planner_.plan_calls(), 0);
}

TEST_F(CommandsTest, OutputTableJsonOrCsv) {
  planner_.Answer({ResultEvent(ReachedResult())}, {}, grpc::Status::OK, false);
  const CliRun csv = Zermelo("plan", [&] {
    std::vector<std::string> flags = GeoPlanFlags();
    flags.insert(flags.end(), {"--output", "csv", "--quiet"});
    return flags;
  }());
  EXPECT_EQ(csv.exit_code, 0);
  EXPECT_EQ(csv.out.rfind("#,lon,lat,lon DDMM,lat DDMM,arrival (UTC),", 0), 0U) << csv.out;
  EXPECT_NE(csv.out.find("\n0,-124.50000,48.25000,"), std::string::npos) << csv.out;
  // --json's flat fields for scripts, from the plan's arrival and travel time.
  const CliRun plan_json = Zermelo("plan", [&] {
    std::vector<std::string> flags = GeoPlanFlags();
    flags.emplace_back("--json");
    return flags;
  }());
  ASSERT_EQ(plan_json.exit_code, 0) << plan_json.err;
  const nlohmann::json document = nlohmann::json::parse(plan_json.out);
  EXPECT_EQ(document["eta_utc"], "2024-10-29T10:30:00Z");
  EXPECT_EQ(document["travel_time_s"], 10.5 * 3600);
  EXPECT_EQ(document["result"]["plan"]["arrival"]["utc"], "2024-10-29T10:30:00Z");
  const CliRun forecasts = Zermelo("forecasts", {"--output", "csv"});
  EXPECT_EQ(forecasts.out.rfind("id,kind,loaded,", 0), 0U) << forecasts.out;
  EXPECT_EQ(forecasts.out.find("cache "), std::string::npos);  // rows only
  const CliRun json = Zermelo("forecasts", {"--output", "json"});
  const CliRun alias = Zermelo("forecasts", {"--json"});
  EXPECT_EQ(json.out, alias.out);
  EXPECT_EQ(nlohmann::json::parse(json.out)["forecasts"][0]["id"], "jet");
  const CliRun table = Zermelo("forecasts", {"--output", "table"});
  EXPECT_NE(table.out.find("cache "), std::string::npos);

  const CliRun unknown = Zermelo("forecasts", {"--output", "xml"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "zermelo: --output: 'xml' is not one of table, json, csv\n");
  const CliRun both = Zermelo("forecasts", {"--output", "csv", "--json"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_EQ(both.err, "zermelo: --json: contradicts --output csv (--json is --output json)\n");
  const CliRun load = Zermelo("load", {"wcofs", "--output", "csv"});
  EXPECT_EQ(load.exit_code, 2);
  EXPECT_EQ(load.err, "zermelo: --output: csv has no rows for load; use table or json\n");
}

TEST_F(CommandsTest, NoForecastIsAssumed) {
  // A geographic start with no --forecast: the jet's frame would take it as X,Y.
  const CliRun plan = Zermelo("plan", {"--start", "-124.5,48.25", "--goal", "-124,48.25"});
  EXPECT_EQ(plan.exit_code, 2);
  EXPECT_EQ(plan.err.rfind("zermelo: --forecast: required: name the forecast", 0), 0U) << plan.err;
  const CliRun sample = Zermelo("sample", {"--points", "-124.5,48.25"});
  EXPECT_EQ(sample.exit_code, 2);
  EXPECT_EQ(sample.err.rfind("zermelo: --forecast: required", 0), 0U) << sample.err;
  const CliRun departure =
      Zermelo("departure", {"--start", "4815.000N,12430.000W", "--goal", "-124,48", "--window",
                            "2024-10-29T00:00:00Z,2024-10-29T06:00:00Z", "--step", "1h"});
  EXPECT_EQ(departure.exit_code, 2);
  EXPECT_EQ(departure.err.rfind("zermelo: --forecast: required", 0), 0U) << departure.err;
  EXPECT_EQ(planner_.list_calls(), 0);
}

TEST_F(CommandsTest, BadInputIsRefusedBeforeAnyCall) {
  const CliRun nan = Zermelo("plan", {"--forecast", "jet", "--start", "0,0", "--goal", "1,nan"});
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_NE(nan.err.find("--goal[0]: 'nan' is not a finite number"), std::string::npos);
  const CliRun time =
      Zermelo("plan", {"--forecast", "jet", "--start", "0,0", "--goal", "1,1", "--depart", "noon"});
  EXPECT_EQ(time.exit_code, 2);
  EXPECT_NE(time.err.find("--depart: 'noon'"), std::string::npos);
  const CliRun flag =
      Zermelo("plan", {"--forecast", "jet", "--start", "0,0", "--goal", "1,1", "--sectors", "4"});
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_NE(flag.err.find("--sectors"), std::string::npos);
  EXPECT_EQ(planner_.list_calls(), 0);
  EXPECT_EQ(planner_.plan_calls(), 0);
}

TEST_F(CommandsTest, CommonFlagsGoBeforeOrAfterTheCommand) {
  std::ostringstream out;
  std::ostringstream err;
  EXPECT_EQ(RunZermelo({"--server", server_address_, "--json", "health"}, out, err, false), 0);
  EXPECT_NE(out.str().find("\"status\": \"SERVING\""), std::string::npos) << out.str();
  const CliRun after = Zermelo("health", {"--json"});
  EXPECT_EQ(after.exit_code, 0);
  EXPECT_EQ(after.out, out.str());
}

TEST_F(CommandsTest, AMistypedFlagIsOneLineWithTheNearestName) {
  const CliRun run = Zermelo("plan", {"--forcast", "jet", "--start", "0,0", "--goal", "1,1"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "zermelo: plan: unknown flag --forcast (did you mean --forecast?)\n");
  EXPECT_EQ(planner_.list_calls(), 0);
}

// The fake server over TLS, with a certificate for "localhost" made for the test.
class TlsCommandsTest : public CommandsTest {
 protected:
  std::shared_ptr<grpc::ServerCredentials> ServerCredentials() override {
    const test_support::PemPair pair = test_support::SelfSignedLocalhost();
    EXPECT_FALSE(pair.certificate.empty());
    std::ofstream(dir_ + "/ca.pem") << pair.certificate;
    grpc::SslServerCredentialsOptions options;
    options.pem_key_cert_pairs.push_back({pair.private_key, pair.certificate});
    return grpc::SslServerCredentials(options);
  }
  std::vector<std::string> TlsFlags() const {
    return {"--tls", "--ca", dir_ + "/ca.pem", "--tls-name", "localhost"};
  }
};

TEST_F(TlsCommandsTest, TokenGoesAsBearerMetadata) {
  planner_.Answer({ResultEvent(ReachedResult())}, {}, grpc::Status::OK, false);
  const std::string token_file = dir_ + "/token";
  std::ofstream(token_file) << "s3cret\n";
  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"--token-file", token_file, "--quiet"});
  const std::vector<std::string> tls = TlsFlags();
  flags.insert(flags.end(), tls.begin(), tls.end());
  const CliRun run = Zermelo("plan", flags);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(planner_.last_authorization(), "Bearer s3cret");
  EXPECT_TRUE(run.err.empty());
}

// The server refuses --token-file without TLS; the client refuses to send one the same way,
// before any call, from the file or from the environment.
TEST_F(CommandsTest, TokenOverPlaintextIsRefusedBeforeAnyCall) {
  planner_.Answer({ResultEvent(ReachedResult())}, {}, grpc::Status::OK, false);
  const std::string token_file = dir_ + "/token";
  std::ofstream(token_file) << "s3cret\n";
  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"--token-file", token_file, "--quiet"});
  const CliRun run = Zermelo("plan", flags);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("zermelo: --token-file: a bearer token is sent only over TLS: add --tls"),
            std::string::npos);

  // NOLINTNEXTLINE(concurrency-mt-unsafe): nothing reads the environment while it changes
  setenv("ZERMELO_TOKEN", "s3cret", 1);
  const CliRun from_env = Zermelo("forecasts", {});
  unsetenv("ZERMELO_TOKEN");  // NOLINT(concurrency-mt-unsafe)
  EXPECT_EQ(from_env.exit_code, 2);
  EXPECT_NE(from_env.err.find("zermelo: ZERMELO_TOKEN: a bearer token is sent only over TLS"),
            std::string::npos);
  EXPECT_NE(from_env.err.find("unset ZERMELO_TOKEN"), std::string::npos);
  EXPECT_EQ(planner_.list_calls(), 0);
  EXPECT_EQ(planner_.plan_calls(), 0);
  EXPECT_EQ(planner_.last_authorization(), "");
}

// A hostile id in the list: the table keeps one row per forecast, the terminal gets no escape
// sequence, and --json is printable ASCII that still holds the id exactly.
TEST_F(CommandsTest, ServerTextReachesTheTerminalEscaped) {
  const std::string hostile = "evil\x1b[2J\nforged\xc2\x9b";
  planner_.AddForecast(hostile);
  const CliRun table = Zermelo("forecasts", {});
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_EQ(std::count(table.out.begin(), table.out.end(), '\n'), 6) << table.out;
  EXPECT_EQ(table.out.find('\x1b'), std::string::npos);
  EXPECT_NE(table.out.find("evil\\x1b[2J\\nforged\\xc2\\x9b"), std::string::npos);

  const CliRun json = Zermelo("forecasts", {"--json"});
  EXPECT_EQ(json.exit_code, 0);
  EXPECT_TRUE(std::all_of(json.out.begin(), json.out.end(), [](char c) {
    return (c >= 0x20 && c < 0x7f) || c == '\n';
  })) << json.out;
  EXPECT_EQ(nlohmann::json::parse(json.out)["forecasts"][2]["id"], hostile);

  const CliRun unknown =
      Zermelo("plan", {"--forecast", "hycom", "--start", "0,0", "--goal", "1,1"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(std::count(unknown.err.begin(), unknown.err.end(), '\n'), 1) << unknown.err;
  EXPECT_EQ(unknown.err.find('\x1b'), std::string::npos);
}

TEST_F(CommandsTest, JsonIsOneDocumentWithTheFilesWritten) {
  planner_.Answer({ProgressEvent(v1::STAGE_SEARCHING, 0.5), ResultEvent(ReachedResult())}, {},
                  grpc::Status::OK, false);
  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"--json", "--geojson", dir_ + "/r.geojson"});
  const CliRun run = Zermelo("plan", flags);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(run.err.empty());  // no progress with --json
  const nlohmann::json document = nlohmann::json::parse(run.out);
  EXPECT_EQ(document["result"]["outcome"], "OUTCOME_REACHED");
  EXPECT_EQ(document["result"]["plan"]["waypoints"].size(), 2U);
  ASSERT_EQ(document["files_written"].size(), 1U);
  EXPECT_EQ(document["files_written"][0], dir_ + "/r.geojson");
}

// The deadline fired during refinement: the route found until then is shown as APPROXIMATE, its
// files are written, and the exit code is 6 (documented in --help), in the table and in JSON.
TEST_F(CommandsTest, AnApproximatePlanIsShownWrittenAndExitsSix) {
  v1::PlanResult approximate = ReachedResult();
  approximate.set_outcome(v1::OUTCOME_APPROXIMATE);
  approximate.set_reason("deadline exceeded during refining: the route found until then");
  approximate.mutable_plan()->mutable_stats()->set_termination(v1::TERMINATION_DEADLINE);
  approximate.mutable_plan()->mutable_stats()->set_termination_stage(v1::STAGE_REFINING);
  planner_.Answer({ResultEvent(approximate)}, {}, grpc::Status::OK, false);
  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"--geojson", dir_ + "/a.geojson"});
  const CliRun run = Zermelo("plan", flags);
  EXPECT_EQ(run.exit_code, 6);
  EXPECT_EQ(run.out.rfind("APPROXIMATE: deadline during refining; the route found until then", 0),
            0U)
      << run.out;
  EXPECT_NE(run.out.find("ETA 2024-10-29T10:30:00Z"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/a.geojson"));

  planner_.Answer({ResultEvent(approximate)}, {}, grpc::Status::OK, false);
  flags.emplace_back("--json");
  const CliRun json = Zermelo("plan", flags);
  EXPECT_EQ(json.exit_code, 6);
  const nlohmann::json document = nlohmann::json::parse(json.out);
  EXPECT_EQ(document["result"]["outcome"], "OUTCOME_APPROXIMATE");
  EXPECT_EQ(document["result"]["plan"]["stats"]["termination"], "TERMINATION_DEADLINE");
  EXPECT_EQ(document["result"]["plan"]["stats"]["termination_stage"], "STAGE_REFINING");
  EXPECT_EQ(document["files_written"].size(), 1U);

  const CliRun help = Zermelo("plan", {"--help"});
  EXPECT_NE(help.out.find("  6  approximate: "), std::string::npos) << help.out;
}

TEST_F(CommandsTest, DepartureStreamsSamplesThenTheBestAndThePlan) {
  v1::OptimizeDepartureEvent first;
  *first.mutable_sample()->mutable_depart()->mutable_utc() = *ParseRfc3339("2024-10-29T00:00:00Z");
  *first.mutable_sample()->mutable_travel_time()->mutable_duration() = ToDuration(11 * 3600);
  v1::OptimizeDepartureEvent second;
  *second.mutable_sample()->mutable_depart()->mutable_utc() = *ParseRfc3339("2024-10-29T06:00:00Z");
  second.mutable_sample()->set_excluded_reason("past the forecast's end");
  v1::OptimizeDepartureEvent last;
  v1::DepartureResult& result = *last.mutable_result();
  *result.mutable_best_depart()->mutable_utc() = *ParseRfc3339("2024-10-29T00:00:00Z");
  *result.mutable_best_travel_time()->mutable_duration() = ToDuration(10.5 * 3600);
  *result.add_samples() = first.sample();
  *result.add_samples() = second.sample();
  result.set_searches(2);
  *result.mutable_plan() = ReachedResult();
  v1::OptimizeDepartureEvent progress;
  progress.mutable_progress()->set_stage(v1::STAGE_DEPARTURE);
  progress.mutable_progress()->set_fraction(0.5);
  planner_.Answer({}, {progress, first, second, last}, grpc::Status::OK, false);

  std::vector<std::string> flags = GeoPlanFlags();
  flags.insert(flags.end(), {"--window", "2024-10-29T00:00:00Z,2024-10-29T06:00:00Z", "--step",
                             "6h", "-o", dir_ + "/goto_l10.ma"});
  const CliRun run = Zermelo("departure", flags);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.err.find("depart 2024-10-29T00:00:00Z  travel 11 h 0 min"), std::string::npos);
  EXPECT_NE(run.err.find("depart 2024-10-29T06:00:00Z  excluded: past the forecast's end"),
            std::string::npos);
  EXPECT_NE(run.out.find("best departure 2024-10-29T00:00:00Z (travel 10 h 30 min"),
            std::string::npos);
  EXPECT_NE(run.out.find("ETA 2024-10-29T10:30:00Z"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/goto_l11.ma"));
  const v1::OptimizeDepartureRequest request = planner_.last_departure();
  EXPECT_EQ(request.window().step().duration().seconds(), 6 * 3600);
  EXPECT_TRUE(request.window().end().has_utc());
}

TEST_F(CommandsTest, ForecastsAndHealth) {
  const CliRun list = Zermelo("forecasts", {});
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("ANALYTIC"), std::string::npos);
  EXPECT_NE(list.out.find("2024-10-29T00:00:00Z .. 2024-11-01T00:00:00Z (73 steps)"),
            std::string::npos);
  EXPECT_NE(list.out.find("cache 64.0 of 1024.0 MB used"), std::string::npos);

  const CliRun serving = Zermelo("health", {});
  EXPECT_EQ(serving.exit_code, 0);
  EXPECT_EQ(serving.out, "SERVING\n");
  health_.Set(HealthCheckResponse::NOT_SERVING);
  const CliRun not_serving = Zermelo("health", {});
  EXPECT_EQ(not_serving.exit_code, 4);
  EXPECT_EQ(not_serving.out, "NOT_SERVING\n");
}

TEST_F(CommandsTest, LoadAndSamplePrintWhatTheServerSays) {
  const CliRun load = Zermelo("load", {"wcofs", "--reload"});
  EXPECT_EQ(load.exit_code, 0);
  EXPECT_EQ(load.out, "loaded wcofs: WCOFS subset in 2.5 s\nevicted: hycom\n");
  EXPECT_TRUE(planner_.last_load().reload());

  const CliRun sample = Zermelo(
      "sample", {"--forecast", "wcofs", "--points", "-124.5,48.25;-124,48", "--depth", "50"});
  EXPECT_EQ(sample.exit_code, 0);
  for (const char* cell : {"east m/s", "0.300", "0.400", "0.500", "37"}) {
    EXPECT_NE(sample.out.find(cell), std::string::npos) << cell;
  }
  EXPECT_NE(sample.out.find("no current"), std::string::npos);
  ASSERT_EQ(planner_.last_sample().points_size(), 2);
  EXPECT_TRUE(planner_.last_sample().points(0).has_geo());
  EXPECT_EQ(planner_.last_sample().depth_m(), 50.0);

  const CliRun missing = Zermelo("load", {"nope"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("zermelo: load failed: NOT_FOUND: no file nope.nc"),
            std::string::npos);
}

TEST_F(CommandsTest, TlsFlagsAreCheckedBeforeConnecting) {
  const CliRun no_key = Zermelo("health", {"--tls", "--cert", dir_ + "/client.pem"});
  EXPECT_EQ(no_key.exit_code, 2);
  EXPECT_NE(no_key.err.find("--key: needed with --cert"), std::string::npos);
  const CliRun no_ca = Zermelo("health", {"--tls", "--ca", dir_ + "/missing-ca.pem"});
  EXPECT_EQ(no_ca.exit_code, 2);
  EXPECT_NE(no_ca.err.find("--ca: cannot read"), std::string::npos);
  const CliRun no_tls = Zermelo("health", {"--ca", dir_ + "/ca.pem"});
  EXPECT_EQ(no_tls.exit_code, 2);
  EXPECT_NE(no_tls.err.find("--tls: needed with --ca"), std::string::npos);
}

TEST(CommandsNoServerTest, UnreachableServerExitsWithThree) {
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
  std::ostringstream out;
  std::ostringstream err;
  const int code =
      RunZermelo({"health", "--server", "127.0.0.1:" + std::to_string(port)}, out, err, false);
  std::cout << err.str();
  EXPECT_EQ(code, 3);
  EXPECT_NE(err.str().find("zermelo: health failed: UNAVAILABLE"), std::string::npos);
}

TEST(CommandsNoServerTest, HelpExplainsFlagsAndExitCodes) {
  std::ostringstream out;
  std::ostringstream err;
  EXPECT_EQ(RunZermelo({"plan", "--help"}, out, err, false), 0);
  EXPECT_NE(out.str().find("--speed"), std::string::npos);
  EXPECT_NE(out.str().find("m/s"), std::string::npos);
  EXPECT_NE(out.str().find("4  no feasible route"), std::string::npos);
  std::ostringstream none;
  // Numeric flags show their type and unit, not CLI11's TEXT.
  for (const std::string command : {"plan", "departure", "sample"}) {
    std::ostringstream help;
    EXPECT_EQ(RunZermelo({command, "--help"}, help, err, false), 0);
    for (const std::string flag :
         {"--speed", "--dive-to", "--climb-to", "--grid-m", "--corridor-m", "--sample-grid-m",
          "--depth", "--sectors", "--refine-waypoints", "--timeout", "--step", "--depart"}) {
      EXPECT_EQ(help.str().find(flag + " TEXT"), std::string::npos) << command << " " << flag;
    }
    if (command != "sample") {
      EXPECT_NE(help.str().find("--speed FLOAT (m/s)"), std::string::npos);
      EXPECT_NE(help.str().find("--grid-m FLOAT (m)"), std::string::npos);
      EXPECT_NE(help.str().find("--sectors INT"), std::string::npos);
    }
  }
  EXPECT_EQ(RunZermelo({}, none, err, false), 2);
}

// --- One vocabulary: `zermelo plan`/`departure` and zermelo-plan read the same flags alike ---

// Removes the program's (and the command's) name from an error line, and its newline.
std::string ErrorText(std::string line) {
  if (!line.empty() && line.back() == '\n') line.pop_back();
  for (const std::string prefix :
       {"zermelo-plan: ", "zermelo: plan: ", "zermelo: departure: ", "zermelo: "}) {
    if (line.starts_with(prefix)) return line.substr(prefix.size());
  }
  return line;
}

// "--goal[1]: 'nan' is ..." -> "--goal[1]".
std::string FlagOf(const std::string& error) {
  return error.substr(0, error.find(':'));
}

// Each row's arguments through both CLIs' parsers: the client's request as the (fake) server
// receives it is zermelo-plan's, field for field; or both refuse them with the same one line
// naming the flag (on the jet: naming the same flag, see below). A departure window makes the
// client's command `departure`.
TEST_F(CommandsTest, BothClisBuildTheSameMissionFromTheSameFlags) {
  struct Row {
    std::vector<std::string> args;
    bool refused;
  };
  const std::vector<std::string> jet = {"--forecast", "jet",    "--start",
                                        "1.2,-2",     "--goal", "8.8,2"};
  const std::vector<std::string> geo = {"--forecast",   "wcofs",  "--start",
                                        "-124.5,48.25", "--goal", "-124,48.25"};
  const auto with = [](std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const std::vector<Row> rows = {
      {jet, false},
      {with(jet, {"--goal",   "5,0",          "--depart", "2",           "--speed",
                  "0.6",      "--grid-m",     "0.2",      "--sectors",   "2",
                  "--method", "itve",         "--path",   "refine",      "--refine-waypoints",
                  "24",       "--corridor-m", "1",        "--tolerance", "1e-7"}),
       false},
      {with(geo, {"--depart", "2024-10-29T00:00:00Z", "--speed", "0.3", "--dive-to", "200",
                  "--climb-to", "10", "--grid-m", "3000", "--interp", "bicubic,akima,cubic",
                  "--beyond-forecast", "hold-last"}),
       false},
      {{"--forecast", "wcofs", "--start", "-12430.000,4815.000", "--goal", "4815.000N,12400.000W"},
       false},
      {with(geo, {"-o", "goto_l10.ma", "--geojson", "plan.geojson", "--svg", "plan.svg", "--title",
                  "unit 191"}),
       false},
      {with(jet, {"--window", "0,6", "--step", "1.5", "--sample-grid-m", "0.8"}), false},
      {with(geo, {"--window", "2024-10-29T00:00:00Z,2024-10-30T00:00:00Z", "--step", "1h"}), false},
      {with(geo, {"--min-depth", "40", "--coast-margin-m", "2000", "--dive-to", "150",
                  "--floor-margin-m", "8"}),
       false},
      {with(geo, {"--min-depth-m", "0"}), false},
      {with(geo, {"--min-depth", "40", "--bathymetry", "gebco_nordland"}), false},
      {with(geo, {"--min-depth", "-5"}), true},
      {with(geo, {"--coast-margin-m", "far"}), true},
      {with(geo, {"--floor-margin-m", "5"}), true},
      {with(jet, {"--goal", "1,nan"}), true},
      {with(jet, {"--depart", "noon"}), true},
      {with(jet, {"--sectors", "4"}), true},
      {with(jet, {"--speed", "-1"}), true},
      {with(jet, {"--tolerance", "0"}), true},
      {with(jet, {"--grid-m", "0"}), true},
      {with(jet, {"--method", "dijkstra"}), true},
      {with(jet, {"--path", "straight"}), true},
      {with(jet, {"--refine-waypoints", "300", "--path", "refine"}), true},
      {with(geo, {"--interp", "bilinear,sideways"}), true},
      {with(geo, {"--depart", "2024-13-01T00:00:00Z"}), true},
      {{"--forecast", "wcofs", "--start", "-124.5,95", "--goal", "-124,48.25"}, true},
      {{"--forecast", "jet", "--start", "1.2,-2"}, true},
      {{"--start", "1.2,-2", "--goal", "8.8,2"}, true},
      {with(jet, {"--forcast", "jet"}), true},
      {with(jet, {"--window", "5,1", "--step", "1"}), true},
      {with(jet, {"--window", "0,6", "--step", "soon"}), true},
      {with(jet, {"--svg", "-", "--geojson", "-"}), true},
      {with(geo, {"--eta-spread", "50", "--spread-seed", "9", "--spread-speed-error", "0.1",
                  "--spread-speed-dist", "uniform", "--spread-current-scale-sd", "0",
                  "--spread-rotation-sd", "5", "--spread-time-offset-sd", "90min",
                  "--spread-perturbation-mps", "0.02", "--spread-length-m", "5000"}),
       false},
      {with(jet, {"--eta-spread", "20", "--spread-time-offset-sd", "0.5"}), false},
      {with(jet, {"--spread-seed", "3"}), true},
      {with(jet, {"--eta-spread", "-1"}), true},
      {with(jet, {"--eta-spread", "10", "--spread-speed-dist", "cauchy"}), true},
      {with(jet, {"--eta-spread", "10", "--spread-speed-error", "-0.1"}), true},
  };
  for (const Row& row : rows) {
    std::string shown;
    for (const std::string& arg : row.args) shown += arg + " ";
    std::istringstream in;
    const plan::PlanArguments offline = plan::ParsePlanArguments(row.args, in);
    const bool departure =
        std::find(row.args.begin(), row.args.end(), "--window") != row.args.end();
    const int calls_before = planner_.plan_calls() + planner_.departure_calls();
    const CliRun client = Zermelo(departure ? "departure" : "plan", with(row.args, {"-q"}));
    const bool client_called = planner_.plan_calls() + planner_.departure_calls() > calls_before;
    EXPECT_EQ(offline.error.empty(), !row.refused) << shown << offline.error;
    if (!row.refused) {
      ASSERT_TRUE(client_called) << shown << client.err;
      if (departure) {
        EXPECT_EQ(planner_.last_departure().SerializeAsString(),
                  offline.request.SerializeAsString())
            << shown << "\nclient: " << planner_.last_departure().ShortDebugString()
            << "\nzermelo-plan: " << offline.request.ShortDebugString();
      } else {
        EXPECT_EQ(planner_.last_mission().SerializeAsString(),
                  offline.request.mission().SerializeAsString())
            << shown << "\nclient: " << planner_.last_mission().ShortDebugString()
            << "\nzermelo-plan: " << offline.request.mission().ShortDebugString();
        EXPECT_FALSE(offline.request.has_window()) << shown;
      }
      continue;
    }
    EXPECT_FALSE(client_called) << shown;
    EXPECT_EQ(client.exit_code, 2) << shown;
    // The client checks its flags before it asks the server what kind of forecast an id names,
    // so for the analytic jet its reason may read the text as a position or time on Earth
    // ("latitude, degrees") where zermelo-plan, knowing the kind, says "y": the same flag, then.
    const bool analytic = std::find(row.args.begin(), row.args.end(), "jet") != row.args.end();
    if (analytic) {
      EXPECT_EQ(FlagOf(ErrorText(client.err)), FlagOf(offline.error)) << shown << client.err;
    } else {
      EXPECT_EQ(ErrorText(client.err), offline.error) << shown;
    }
    EXPECT_EQ(client.err.find('\n'), client.err.size() - 1) << shown << client.err;
    EXPECT_NE(offline.error.find("--"), std::string::npos) << shown << ": names no flag";
  }
}

}  // namespace
}  // namespace zermelo::client
