#include "server/planner_service.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/formats/slocum_goto.h"
#include "core/mission/mission.h"
#include "server/request_conversion.h"
#include "tests/server/service_fixture.h"
#include "tests/support/jet_cases.h"
#include "tests/support/rtofs_mission.h"
#include "tests/support/sanitizers.h"

namespace zermelo::server {
namespace {

using test::InProcessServer;
using test::JetP1;
using test::PlanStream;

const double kP1OptimalTime = test_support::kJetP1.t_star;  // T* from optimal control

TEST(PlannerServiceTest, ListsTheBuiltInJetAndTheForecastDirectory) {
  InProcessServer server;
  grpc::ClientContext context;
  v1::ListForecastsResponse response;
  ASSERT_TRUE(server.stub().ListForecasts(&context, {}, &response).ok());
  ASSERT_GE(response.forecasts_size(), 1);
  EXPECT_TRUE(response.next_page_token().empty()) << "a few forecasts fit in the default page";
  for (int k = 1; k < response.forecasts_size(); ++k) {
    EXPECT_LT(response.forecasts(k - 1).id(), response.forecasts(k).id()) << "in id order";
  }
  const auto jet_entry = std::find_if(response.forecasts().begin(), response.forecasts().end(),
                                      [](const v1::Forecast& f) { return f.id() == "jet"; });
  ASSERT_NE(jet_entry, response.forecasts().end());
  const v1::Forecast& jet = *jet_entry;
  EXPECT_EQ(jet.kind(), v1::FORECAST_KIND_ANALYTIC);
  EXPECT_TRUE(jet.loaded());
  EXPECT_DOUBLE_EQ(jet.area().east_deg(), 10.0);
  if (test::HaveOceanData()) {
    bool rtofs = false;
    for (const v1::Forecast& f : response.forecasts()) {
      if (f.id() == "wa_RTOFS_global") {
        rtofs = !f.loaded() && f.source_file() == "wa_RTOFS_global.nc";
      }
    }
    EXPECT_TRUE(rtofs) << "the forecast directory's RTOFS file is listed, not loaded";
  }
  EXPECT_EQ(response.cache_bytes_used(), 0U);
}

// Pages of one forecast each walk the whole list; a bad token is refused naming it.
TEST(PlannerServiceTest, ListForecastsPagesWalkTheWholeList) {
  InProcessServer server;
  v1::ListForecastsResponse whole;
  {
    grpc::ClientContext context;
    ASSERT_TRUE(server.stub().ListForecasts(&context, {}, &whole).ok());
  }
  v1::ListForecastsRequest request;
  request.set_page_size(1);
  std::vector<std::string> paged;
  do {
    grpc::ClientContext context;
    v1::ListForecastsResponse page;
    ASSERT_TRUE(server.stub().ListForecasts(&context, request, &page).ok());
    ASSERT_EQ(page.forecasts_size(), 1);
    paged.push_back(page.forecasts(0).id());
    request.set_page_token(page.next_page_token());
    ASSERT_LE(paged.size(), static_cast<std::size_t>(whole.forecasts_size()));
  } while (!request.page_token().empty());
  std::vector<std::string> ids;
  for (const v1::Forecast& f : whole.forecasts()) ids.push_back(f.id());
  EXPECT_EQ(paged, ids);

  request.set_page_token("not-a-token");
  grpc::ClientContext context;
  v1::ListForecastsResponse refused;
  const grpc::Status status = server.stub().ListForecasts(&context, request, &refused);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status.error_message().rfind("page_token: ", 0), 0U) << status.error_message();
}

// GetForecast describes one forecast as the list does, by id or file name, without loading it.
TEST(PlannerServiceTest, GetForecastDescribesOneWithoutLoadingIt) {
  InProcessServer server;
  const auto get = [&](const std::string& id, v1::Forecast* out) {
    grpc::ClientContext context;
    v1::GetForecastRequest request;
    request.set_id(id);
    return server.stub().GetForecast(&context, request, out);
  };
  v1::Forecast jet;
  ASSERT_TRUE(get("jet", &jet).ok());
  EXPECT_EQ(jet.kind(), v1::FORECAST_KIND_ANALYTIC);
  EXPECT_TRUE(jet.loaded());

  v1::Forecast none;
  const grpc::Status missing = get("no-such-forecast", &none);
  EXPECT_EQ(missing.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(missing.error_message().find("no-such-forecast"), std::string::npos);
  EXPECT_EQ(get("", &none).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(get("../etc/passwd", &none).error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  if (!test::HaveOceanData()) GTEST_SKIP() << "no ../shared/data/ocean";
  for (const std::string id : {"wa_RTOFS_global", "wa_RTOFS_global.nc"}) {
    v1::Forecast rtofs;
    ASSERT_TRUE(get(id, &rtofs).ok()) << id;
    EXPECT_EQ(rtofs.id(), "wa_RTOFS_global");
    EXPECT_EQ(rtofs.source_file(), "wa_RTOFS_global.nc");
    EXPECT_FALSE(rtofs.loaded()) << "GetForecast does not load";
  }
  grpc::ClientContext context;
  v1::ListForecastsResponse list;
  ASSERT_TRUE(server.stub().ListForecasts(&context, {}, &list).ok());
  EXPECT_EQ(list.cache_bytes_used(), 0U) << "nothing was loaded";
}

// The plan through the service is the plan core makes for the same request, and it is close to
// the optimal-control time from above.
TEST(PlannerServiceTest, JetPlanMatchesCoreAndOptimalControl) {
  InProcessServer server;
  const PlanStream stream = test::Plan(server.stub(), JetP1());
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  ASSERT_NE(stream.result(), nullptr);
  ASSERT_EQ(stream.result()->outcome(), v1::OUTCOME_REACHED);
  const v1::Plan& plan = stream.result()->plan();
  ASSERT_GE(plan.waypoints_size(), 2);
  EXPECT_EQ(plan.legs_size(), plan.waypoints_size() - 1);
  const double travel = plan.travel_time().field_time();
  EXPECT_GE(travel, kP1OptimalTime * (1 - 1e-9)) << "no plan beats optimal control";
  EXPECT_LE(travel, kP1OptimalTime * 1.02);
  EXPECT_DOUBLE_EQ(plan.waypoints(plan.waypoints_size() - 1).arrival().field_time(), travel);
  for (std::size_t k = 0; k + 1 < stream.events.size(); ++k) {
    EXPECT_TRUE(stream.events[k].has_progress());
  }

  core::Result<ResolvedForecast> jet = server.service().Resolve("jet", "forecast_id");
  ASSERT_TRUE(jet.ok());
  core::Result<core::MissionRequest> request = ToCoreMission(JetP1(), *jet, ServerConfig());
  ASSERT_TRUE(request.ok()) << request.status().ToString();
  core::Result<core::MissionResult> direct = core::PlanMission(*request);
  ASSERT_TRUE(direct.ok());
  EXPECT_DOUBLE_EQ(direct->plan.travel_time, travel);
  EXPECT_EQ(static_cast<int>(direct->plan.waypoints.size()), plan.waypoints_size());
}

struct BadMission {
  const char* name;
  std::function<void(v1::MissionRequest&)> edit;
  grpc::StatusCode code;
  const char* names;  // expected in the message
};

TEST(PlannerServiceTest, BadInputGetsAClearStatusNamingTheField) {
  InProcessServer server;
  const std::vector<BadMission> cases = {
      {"NaN start", [](auto& m) { m.mutable_start()->mutable_frame()->set_x(std::nan("")); },
       grpc::StatusCode::INVALID_ARGUMENT, "start.frame.x"},
      {"geo point for the jet", [](auto& m) { m.mutable_start()->mutable_geo()->set_lon_deg(1.0); },
       grpc::StatusCode::INVALID_ARGUMENT, "start"},
      {"no goal", [](auto& m) { m.clear_goals(); }, grpc::StatusCode::INVALID_ARGUMENT, "goals"},
      {"zero speed", [](auto& m) { m.set_speed_mps(0.0); }, grpc::StatusCode::INVALID_ARGUMENT,
       "speed_mps"},
      {"unknown forecast", [](auto& m) { m.set_forecast_id("nowhere"); },
       grpc::StatusCode::NOT_FOUND, "nowhere"},
      {"oversize grid", [](auto& m) { m.set_grid_spacing_m(0.001); },
       grpc::StatusCode::INVALID_ARGUMENT, "vertices"},
      {"GeoJSON of an analytic plan", [](auto& m) { m.add_exports(v1::EXPORT_FORMAT_GEOJSON); },
       grpc::StatusCode::INVALID_ARGUMENT, "exports[0]"},
      {"bad enum", [](auto& m) { m.set_method(static_cast<v1::SearchMethod>(42)); },
       grpc::StatusCode::INVALID_ARGUMENT, "method"},
  };
  for (const BadMission& c : cases) {
    v1::MissionRequest mission = JetP1();
    c.edit(mission);
    const PlanStream stream = test::Plan(server.stub(), mission);
    EXPECT_EQ(stream.status.error_code(), c.code)
        << c.name << ": " << stream.status.error_message();
    EXPECT_NE(stream.status.error_message().find(c.names), std::string::npos)
        << c.name << ": " << stream.status.error_message();
  }
  // The server keeps serving after all of them.
  EXPECT_TRUE(test::Plan(server.stub(), JetP1()).status.ok());
}

TEST(PlannerServiceTest, ForecastIdsCannotNamePathsOutsideTheDirectory) {
  if (!test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  InProcessServer server;
  for (const char* id : {"../ocean/wa_RTOFS_global", "/etc/passwd", "..", ".hidden"}) {
    grpc::ClientContext context;
    v1::LoadForecastRequest request;
    request.set_id(id);
    v1::LoadForecastResponse response;
    const grpc::Status status = server.stub().LoadForecast(&context, request, &response);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << id;
    EXPECT_NE(status.error_message().find("id"), std::string::npos) << status.error_message();
  }
}

// Loads RTOFS on first use, plans into the Strait of Juan de Fuca and returns the files asked for.
TEST(PlannerServiceTest, ForecastPlanLoadsOnceAndReturnsExports) {
  if (!test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  InProcessServer server;
  v1::MissionRequest m = test_support::RtofsStraitMission();
  m.set_grid_spacing_m(test_support::SanitizerSpacing(4000));
  m.add_exports(v1::EXPORT_FORMAT_SLOCUM_GOTO);
  m.add_exports(v1::EXPORT_FORMAT_GEOJSON);
  m.add_exports(v1::EXPORT_FORMAT_SVG);
  const PlanStream first = test::Plan(server.stub(), m);
  ASSERT_TRUE(first.status.ok()) << first.status.error_message();
  ASSERT_NE(first.result(), nullptr);
  ASSERT_EQ(first.result()->outcome(), v1::OUTCOME_REACHED) << first.result()->reason();
  const v1::PlanResult& result = *first.result();
  ASSERT_GE(result.exports_size(), 3);
  EXPECT_EQ(result.exports(0).file_name(), "goto_l10.ma");
  core::Result<core::GotoList> list =
      core::ParseGotoList(result.exports(0).content(), "goto_l10.ma");
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  const v1::GeoPoint& last =
      result.plan().waypoints(result.plan().waypoints_size() - 1).position().geo();
  EXPECT_NEAR(list->waypoints.back().lon_deg, last.lon_deg(), 1e-4);
  EXPECT_NEAR(list->waypoints.back().lat_deg, last.lat_deg(), 1e-4);
  EXPECT_NE(result.exports(result.exports_size() - 1).content().find("<svg"), std::string::npos);
  EXPECT_EQ(server.cache().loads(), 1U);

  const PlanStream second = test::Plan(server.stub(), m);
  ASSERT_TRUE(second.status.ok());
  EXPECT_EQ(server.cache().loads(), 1U) << "the second plan uses the cached forecast";
  EXPECT_EQ(second.result()->plan().travel_time().duration().seconds(),
            result.plan().travel_time().duration().seconds());

  // Errors of forecast missions name the field and the reason.
  v1::MissionRequest on_land = m;
  on_land.mutable_start()->mutable_geo()->set_lon_deg(-124.1);  // the Olympic Peninsula
  on_land.mutable_start()->mutable_geo()->set_lat_deg(47.8);
  const PlanStream land = test::Plan(server.stub(), on_land);
  EXPECT_EQ(land.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(land.status.error_message().find("start"), std::string::npos)
      << land.status.error_message();
  EXPECT_NE(land.status.error_message().find("land"), std::string::npos)
      << land.status.error_message();
  v1::MissionRequest outside = m;
  outside.mutable_goals(0)->mutable_geo()->set_lon_deg(-140.0);
  const PlanStream far = test::Plan(server.stub(), outside);
  EXPECT_EQ(far.status.error_code(), grpc::StatusCode::OUT_OF_RANGE) << far.status.error_message();
  EXPECT_NE(far.status.error_message().find("goals[0]"), std::string::npos)
      << far.status.error_message();
}

// A plan heavy enough to run for seconds: TVE on a fine jet graph.
v1::MissionRequest HeavyJet() {
  v1::MissionRequest m = JetP1();
  m.set_grid_spacing_m(0.02);
  m.set_method(v1::SEARCH_METHOD_TVE);
  m.set_path(v1::PATH_QUALITY_GRAPH);
  return m;
}

// Waits until the queue has no job left; returns how long it took.
std::chrono::duration<double, std::milli> TimeUntilIdle(WorkQueue& queue) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(queue.WaitIdle(start + std::chrono::seconds(30))) << "the worker was not freed";
  return std::chrono::steady_clock::now() - start;
}

TEST(PlannerServiceTest, DeadlineStopsTheSearchAndFreesTheWorker) {
  InProcessServer server;
  const PlanStream stream = test::Plan(server.stub(), HeavyJet(), std::chrono::milliseconds(300));
  EXPECT_EQ(stream.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  // The client sees DEADLINE_EXCEEDED even if the server ignored it: the worker must be free.
  const auto idle = TimeUntilIdle(server.queue());
  std::cout << "worker freed " << idle.count() << " ms after the client saw the deadline\n";
  EXPECT_EQ(server.queue().running(), 0);
}

TEST(PlannerServiceTest, CancelStopsTheSearchAndFreesTheWorker) {
  InProcessServer server;
  grpc::ClientContext context;
  v1::PlanMissionRequest request;
  *request.mutable_mission() = HeavyJet();
  auto reader = server.stub().PlanMission(&context, request);
  v1::PlanMissionEvent event;
  while (reader->Read(&event)) {
    if (event.has_progress() && event.progress().stage() == v1::STAGE_SEARCHING) break;
  }
  ASSERT_EQ(event.progress().fraction(), 0.25) << "live progress from inside the search";
  ASSERT_GT(event.progress().settled_vertices(), 0);
  ASSERT_EQ(server.queue().running(), 1) << "the search is running when cancelled";
  const auto cancelled = std::chrono::steady_clock::now();
  context.TryCancel();
  while (reader->Read(&event)) {
  }
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
  ASSERT_TRUE(server.queue().WaitIdle(cancelled + std::chrono::seconds(30)));
  const std::chrono::duration<double, std::milli> freed =
      std::chrono::steady_clock::now() - cancelled;
  std::cout << "worker freed " << freed.count() << " ms after the cancel\n";
}

TEST(PlannerServiceTest, FullQueueAnswersResourceExhaustedAtOnce) {
  InProcessServer server(InProcessServer::DefaultConfig(), 1, 0);
  grpc::ClientContext busy_context;
  v1::PlanMissionRequest busy;
  *busy.mutable_mission() = HeavyJet();
  auto busy_reader = server.stub().PlanMission(&busy_context, busy);
  v1::PlanMissionEvent event;
  while (busy_reader->Read(&event)) {
    if (event.has_progress() && event.progress().stage() == v1::STAGE_SEARCHING) break;
  }
  const PlanStream refused = test::Plan(server.stub(), JetP1());
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED)
      << refused.status.error_message();
  EXPECT_NE(refused.status.error_message().find("busy"), std::string::npos);
  busy_context.TryCancel();
  while (busy_reader->Read(&event)) {
  }
  (void)busy_reader->Finish();
  ASSERT_TRUE(server.queue().WaitIdle(std::chrono::steady_clock::now() + std::chrono::seconds(30)));
  EXPECT_TRUE(test::Plan(server.stub(), JetP1()).status.ok()) << "admitted again once free";
}

TEST(PlannerServiceTest, ShuttingDownAnswersUnavailable) {
  InProcessServer server;
  server.service().BeginShutdown();
  EXPECT_EQ(test::Plan(server.stub(), JetP1()).status.error_code(), grpc::StatusCode::UNAVAILABLE);
}

TEST(PlannerServiceTest, DepartureStreamsEverySampleThenTheBest) {
  InProcessServer server;
  grpc::ClientContext context;
  v1::OptimizeDepartureRequest request;
  *request.mutable_mission() = JetP1();
  request.mutable_window()->mutable_begin()->set_field_time(0.0);
  request.mutable_window()->mutable_end()->set_field_time(15.7);
  request.mutable_window()->mutable_step()->set_field_time(1.0);
  auto reader = server.stub().OptimizeDeparture(&context, request);
  v1::OptimizeDepartureEvent event;
  int samples = 0;
  double best_sample = 1e9;
  std::optional<v1::DepartureResult> result;
  while (reader->Read(&event)) {
    if (event.has_sample()) {
      ++samples;
      if (event.sample().has_travel_time()) {
        best_sample = std::min(best_sample, event.sample().travel_time().field_time());
      }
    }
    if (event.has_result()) result = event.result();
  }
  ASSERT_TRUE(reader->Finish().ok());
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(samples, result->searches()) << "every evaluation was streamed";
  EXPECT_GE(samples, 16);
  EXPECT_LE(result->best_travel_time().field_time(), best_sample + 1e-12);
  ASSERT_EQ(result->plan().outcome(), v1::OUTCOME_REACHED);
  EXPECT_DOUBLE_EQ(result->plan().plan().depart().field_time(), result->best_depart().field_time());
  EXPECT_FALSE(result->curve().empty());
}

TEST(PlannerServiceTest, DepartureWindowLimitIsEnforced) {
  ServerConfig config = InProcessServer::DefaultConfig();
  config.max_departure_samples = 10;
  InProcessServer server(config);
  grpc::ClientContext context;
  v1::OptimizeDepartureRequest request;
  *request.mutable_mission() = JetP1();
  request.mutable_window()->mutable_begin()->set_field_time(0.0);
  request.mutable_window()->mutable_end()->set_field_time(100.0);
  request.mutable_window()->mutable_step()->set_field_time(1.0);
  auto reader = server.stub().OptimizeDeparture(&context, request);
  v1::OptimizeDepartureEvent event;
  while (reader->Read(&event)) {
  }
  const grpc::Status status = reader->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("window"), std::string::npos) << status.error_message();
}

TEST(PlannerServiceTest, SamplesTheJetAtPoints) {
  InProcessServer server;
  grpc::ClientContext context;
  v1::SampleCurrentsRequest request;
  request.set_forecast_id("jet");
  auto* p = request.add_points()->mutable_frame();
  p->set_x(5.0);
  p->set_y(0.0);
  request.mutable_time()->set_field_time(0.0);
  v1::SampleCurrentsResponse response;
  ASSERT_TRUE(server.stub().SampleCurrents(&context, request, &response).ok());
  ASSERT_EQ(response.samples_size(), 1);
  EXPECT_TRUE(response.samples(0).valid());
  const double speed = std::hypot(response.samples(0).east_mps(), response.samples(0).north_mps());
  EXPECT_GT(speed, 0.5) << "the jet's core runs faster than the glider";
}

}  // namespace
}  // namespace zermelo::server
