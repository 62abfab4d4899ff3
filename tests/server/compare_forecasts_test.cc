// CompareForecasts end to end on the real files: the two MET Norway models that cover the
// Nordland coast (Arctic-20km and Nordic-4km, 2016-02-02T12Z to 2016-02-04T12Z), through the
// service and through `zermelo compare` on a loopback port.
#include "server/compare_forecasts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <google/protobuf/util/time_util.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/commands.h"
#include "server/message_limits.h"
#include "tests/server/service_fixture.h"
#include "tests/server/temp_dir.h"

namespace zermelo::server {
namespace {

using google::protobuf::util::TimeUtil;
using test::InProcessServer;

const char* const kArctic = "Arctic20_1to5Feb_2016";
const char* const kNordic = "Nordic_subset";

bool HaveNordland() {
  return std::filesystem::exists(test::kOceanDir + "/" + kArctic + ".nc") &&
         std::filesystem::exists(test::kOceanDir + "/" + kNordic + ".nc");
}

#define SKIP_WITHOUT_NORDLAND()                                              \
  if (!HaveNordland()) {                                                     \
    GTEST_SKIP() << "the Nordland forecasts are not in " << test::kOceanDir; \
  }

// West of the Lofoten, in water in both models: 22 km east-north-east, 20 h in Arctic-20km and
// 38 h in Nordic-4km at 0.3 m/s.
v1::MissionRequest Nordland(const char* depart = "2016-02-02T12:00:00Z") {
  v1::MissionRequest m;
  m.mutable_start()->mutable_geo()->set_lon_deg(12.6);
  m.mutable_start()->mutable_geo()->set_lat_deg(67.3);
  v1::GeoPoint* goal = m.add_goals()->mutable_geo();
  goal->set_lon_deg(13.0);
  goal->set_lat_deg(67.45);
  EXPECT_TRUE(TimeUtil::FromString(depart, m.mutable_depart()->mutable_utc()));
  m.set_speed_mps(0.3);
  return m;
}

struct CompareStream {
  std::vector<v1::CompareForecastsEvent> events;
  std::vector<v1::ModelResult> models;  // in arrival order
  grpc::Status status;
  const v1::CompareResult* result() const {
    return events.empty() || !events.back().has_result() ? nullptr : &events.back().result();
  }
};

CompareStream Compare(v1::Planner::Stub& stub, const v1::MissionRequest& mission,
                      const std::vector<std::string>& ids,
                      std::chrono::milliseconds timeout = std::chrono::seconds(300)) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + timeout);
  v1::CompareForecastsRequest request;
  *request.mutable_mission() = mission;
  for (const std::string& id : ids) request.add_forecast_ids(id);
  CompareStream stream;
  auto reader = stub.CompareForecasts(&context, request);
  v1::CompareForecastsEvent event;
  while (reader->Read(&event)) {
    if (event.has_model()) stream.models.push_back(event.model());
    stream.events.push_back(event);
  }
  stream.status = reader->Finish();
  return stream;
}

double Seconds(const v1::TimeSpan& span) {
  return static_cast<double>(TimeUtil::DurationToNanoseconds(span.duration())) * 1e-9;
}

const v1::ModelResult& ModelAt(const CompareStream& stream, int index) {
  for (const v1::ModelResult& m : stream.models) {
    if (m.index() == index) return m;
  }
  ADD_FAILURE() << "no model " << index;
  return stream.models.front();
}

TEST(CompareForecastsTest, EachModelStreamsAsItFinishesThenTheMatrix) {
  SKIP_WITHOUT_NORDLAND();
  InProcessServer server;
  const CompareStream stream = Compare(server.stub(), Nordland(), {kArctic, kNordic});
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  ASSERT_NE(stream.result(), nullptr);
  ASSERT_EQ(stream.models.size(), 2U) << "one event per model";
  // Every model's event comes before the result, which is the last event.
  for (std::size_t k = 0; k + 1 < stream.events.size(); ++k) {
    EXPECT_FALSE(stream.events[k].has_result()) << k;
  }
  const v1::CompareResult& result = *stream.result();
  ASSERT_EQ(result.forecast_ids_size(), 2);
  EXPECT_EQ(result.forecast_ids(0), kArctic);
  EXPECT_EQ(result.forecast_ids(1), kNordic);
  ASSERT_EQ(result.matrix_size(), 4);
  for (int i = 0; i < 2; ++i) {
    const v1::ModelResult& model = ModelAt(stream, i);
    EXPECT_EQ(model.forecast_id(), result.forecast_ids(i));
    ASSERT_EQ(model.code(), 0) << model.error();
    ASSERT_EQ(model.result().outcome(), v1::OUTCOME_REACHED) << model.result().reason();
    EXPECT_TRUE(model.result().exports().empty());
    const double own = Seconds(model.result().plan().travel_time());
    const v1::ReFlight& diagonal = result.matrix(i * 2 + i);
    EXPECT_EQ(diagonal.route(), i);
    EXPECT_EQ(diagonal.field(), i);
    ASSERT_TRUE(diagonal.cannot_fly().empty()) << diagonal.cannot_fly();
    // Its own route through its own field is its plan, to the integration's tolerance (1e-5
    // relative per leg: the smoother timed its legs in steps of its own).
    EXPECT_NEAR(Seconds(diagonal.travel_time()), own, 1e-5 * own) << model.forecast_id();
  }
  for (int i = 0; i < 2; ++i) {
    const int j = 1 - i;
    const v1::ReFlight& cell = result.matrix(i * 2 + j);
    EXPECT_EQ(cell.route(), i);
    EXPECT_EQ(cell.field(), j);
    if (cell.cannot_fly().empty()) {
      const double through = Seconds(cell.travel_time());
      const double best = Seconds(ModelAt(stream, j).result().plan().travel_time());
      EXPECT_TRUE(std::isfinite(through));
      // The other model's own plan is near its optimum: a foreign route is not much faster.
      EXPECT_GT(through, 0.97 * best)
          << result.forecast_ids(i) << " through " << result.forecast_ids(j);
      std::cout << result.forecast_ids(i) << "'s route through " << result.forecast_ids(j) << ": "
                << through / 3600 << " h (its own " << best / 3600 << " h)\n";
    } else {
      std::cout << result.forecast_ids(i) << "'s route through " << result.forecast_ids(j)
                << ": cannot fly: " << cell.cannot_fly() << "\n";
    }
  }
  EXPECT_TRUE(result.not_covering().empty()) << "named forecasts are not filtered";
}

TEST(CompareForecastsTest, EveryCoveringForecastIsTheTwoNordlandModelsOnly) {
  SKIP_WITHOUT_NORDLAND();
  InProcessServer server;
  const CompareStream stream = Compare(server.stub(), Nordland(), {});
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  ASSERT_NE(stream.result(), nullptr);
  const v1::CompareResult& result = *stream.result();
  ASSERT_EQ(result.forecast_ids_size(), 2);
  EXPECT_EQ(result.forecast_ids(0), kArctic);
  EXPECT_EQ(result.forecast_ids(1), kNordic);
  EXPECT_EQ(stream.models.size(), 2U);
  // The directory's other files are left out, each with its reason; the jet (analytic) is not a
  // candidate for a lon/lat mission at all.
  std::vector<std::string> left;
  for (const std::string& line : result.not_covering()) {
    left.push_back(line.substr(0, line.find(':')));
    EXPECT_NE(line.find("start (12.6, 67.3) is outside its area"), std::string::npos) << line;
  }
  std::vector<std::string> others;
  for (const auto& entry : std::filesystem::directory_iterator(test::kOceanDir)) {
    const std::string id = entry.path().stem().string();
    if (entry.path().extension() == ".nc" && id != kArctic && id != kNordic) others.push_back(id);
  }
  std::sort(others.begin(), others.end());
  EXPECT_EQ(left, others);

  // A day earlier only Arctic-20km has started (Nordic-4km's first time is 2016-02-02T12Z).
  const CompareStream early = Compare(server.stub(), Nordland("2016-02-01T18:00:00Z"), {});
  ASSERT_TRUE(early.status.ok()) << early.status.error_message();
  ASSERT_NE(early.result(), nullptr);
  ASSERT_EQ(early.result()->forecast_ids_size(), 1);
  EXPECT_EQ(early.result()->forecast_ids(0), kArctic);
  bool nordic_left = false;
  for (const std::string& line : early.result()->not_covering()) {
    if (line.rfind(std::string(kNordic) + ": the departure 2016-02-01T18:00:00Z is outside its "
                                          "time span",
                   0) == 0) {
      nordic_left = true;
    }
  }
  EXPECT_TRUE(nordic_left);

  // Nowhere covered: NOT_FOUND, naming the field and why each was left out.
  v1::MissionRequest nowhere = Nordland();
  nowhere.mutable_start()->mutable_geo()->set_lon_deg(150.0);
  const CompareStream none = Compare(server.stub(), nowhere, {});
  EXPECT_EQ(none.status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(none.status.error_message().rfind("forecast_ids: empty, and no forecast covers", 0), 0U)
      << none.status.error_message();
}

TEST(CompareForecastsTest, AFailingModelIsReportedAndTheOthersStillCome) {
  SKIP_WITHOUT_NORDLAND();
  InProcessServer server;
  const CompareStream stream =
      Compare(server.stub(), Nordland(), {kArctic, "nosuch", "WCOFS_subset", kNordic});
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  ASSERT_NE(stream.result(), nullptr);
  ASSERT_EQ(stream.models.size(), 4U);
  EXPECT_EQ(ModelAt(stream, 0).code(), 0) << ModelAt(stream, 0).error();
  EXPECT_EQ(ModelAt(stream, 3).code(), 0) << ModelAt(stream, 3).error();
  EXPECT_EQ(ModelAt(stream, 0).result().outcome(), v1::OUTCOME_REACHED);
  EXPECT_EQ(ModelAt(stream, 3).result().outcome(), v1::OUTCOME_REACHED);
  const v1::ModelResult& unknown = ModelAt(stream, 1);
  EXPECT_EQ(unknown.code(), static_cast<int>(grpc::StatusCode::NOT_FOUND));
  EXPECT_EQ(unknown.error().rfind("forecast_ids[1]: no forecast 'nosuch'", 0), 0U)
      << unknown.error();
  EXPECT_FALSE(unknown.has_result());
  const v1::ModelResult& oregon = ModelAt(stream, 2);
  EXPECT_EQ(oregon.code(), static_cast<int>(grpc::StatusCode::OUT_OF_RANGE)) << oregon.error();
  EXPECT_NE(oregon.error().find("outside the forecast area of WCOFS_subset"), std::string::npos)
      << oregon.error();
  const v1::CompareResult& result = *stream.result();
  ASSERT_EQ(result.matrix_size(), 16);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(result.matrix(1 * 4 + k).cannot_fly().rfind("no route: forecast_ids[1]", 0), 0U);
    EXPECT_EQ(
        result.matrix(k * 4 + 2).cannot_fly().rfind(k == 1 || k == 2 ? "no route" : "no field", 0),
        0U)
        << result.matrix(k * 4 + 2).cannot_fly();
  }
  EXPECT_TRUE(result.matrix(0 * 4 + 0).cannot_fly().empty());
  EXPECT_TRUE(result.matrix(3 * 4 + 3).cannot_fly().empty());
}

TEST(CompareForecastsTest, RefusesBadRequestsNamingTheField) {
  InProcessServer server;
  const auto refused = [&](const v1::MissionRequest& mission, const std::vector<std::string>& ids,
                           const std::string& message) {
    const CompareStream stream = Compare(server.stub(), mission, ids);
    EXPECT_EQ(stream.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << message;
    EXPECT_EQ(stream.status.error_message().rfind(message, 0), 0U) << stream.status.error_message();
    EXPECT_TRUE(stream.events.empty());
  };
  const std::vector<std::string> nine(kMaxComparedForecasts + 1, "jet");
  std::vector<std::string> many;
  for (std::size_t k = 0; k <= kMaxComparedForecasts; ++k) many.push_back("f" + std::to_string(k));
  refused(Nordland(), many, "forecast_ids: at most 8 forecasts per comparison (got 9)");
  refused(Nordland(), {"jet", "jet"}, "forecast_ids[1]: 'jet' repeats forecast_ids[0]");
  refused(Nordland(), {"jet", ""}, "forecast_ids[1]: empty");
  v1::MissionRequest named = Nordland();
  named.set_forecast_id("jet");
  refused(named, {}, "mission.forecast_id: must be empty");
  v1::MissionRequest undated = Nordland();
  undated.clear_depart();
  refused(undated, {}, "mission.depart: missing");
  v1::MissionRequest geojson = Nordland();
  geojson.add_exports(v1::EXPORT_FORMAT_SVG);
  geojson.add_exports(v1::EXPORT_FORMAT_GEOJSON);
  refused(geojson, {}, "mission.exports[1]: a comparison returns only EXPORT_FORMAT_SVG");
}

TEST(CompareForecastsTest, TheMapOverlaysEveryRoute) {
  SKIP_WITHOUT_NORDLAND();
  InProcessServer server;
  v1::MissionRequest mission = Nordland();
  mission.add_exports(v1::EXPORT_FORMAT_SVG);
  const CompareStream stream = Compare(server.stub(), mission, {kArctic, kNordic});
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  ASSERT_NE(stream.result(), nullptr);
  const v1::ExportedFile& map = stream.result()->map();
  EXPECT_EQ(map.format(), v1::EXPORT_FORMAT_SVG);
  EXPECT_NE(map.content().find("id=\"route\""), std::string::npos);
  EXPECT_NE(map.content().find("id=\"route-1\""), std::string::npos);
  EXPECT_EQ(map.content().find("id=\"route-2\""), std::string::npos) << "two routes, one overlaid";
  EXPECT_NE(map.content().find(std::string(kArctic) + ": ETA "), std::string::npos);
  EXPECT_NE(map.content().find(std::string(kNordic) + ": ETA "), std::string::npos);
}

// A deadline stops the plan under way: the call ends within it, and the worker is free again.
TEST(CompareForecastsTest, DeadlineStopsThePlansAndFreesTheWorker) {
  InProcessServer server;
  v1::MissionRequest jet = test::JetP1();
  jet.clear_forecast_id();
  jet.set_grid_spacing_m(0.01);  // a 1000 x 800 graph: minutes of search
  jet.set_path(v1::PATH_QUALITY_REFINED);
  const auto started = std::chrono::steady_clock::now();
  const CompareStream stream = Compare(server.stub(), jet, {"jet"}, std::chrono::milliseconds(800));
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "stopped after " << took << " s\n";
  if (stream.status.ok()) {
    ASSERT_EQ(stream.models.size(), 1U);
    const v1::ModelResult& model = stream.models.front();
    EXPECT_TRUE(model.code() == static_cast<int>(grpc::StatusCode::DEADLINE_EXCEEDED) ||
                model.result().outcome() == v1::OUTCOME_APPROXIMATE)
        << model.code() << " " << model.error();
  } else {
    EXPECT_EQ(stream.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  }
  for (int k = 0; k < 600 && server.queue().running() > 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(server.queue().running(), 0) << "the worker is free";
}

// `zermelo compare` against the real service on a loopback port.
class CompareCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HaveNordland()) GTEST_SKIP() << "the Nordland forecasts are not in " << test::kOceanDir;
    config_ = InProcessServer::DefaultConfig();
    queue_ = std::make_unique<WorkQueue>(2, 4);
    cache_ = std::make_unique<ForecastCache>(config_.cache_bytes);
    core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(config_.forecast_dir);
    ASSERT_TRUE(catalog.ok());
    service_ =
        std::make_unique<PlannerService>(config_, std::move(*catalog), cache_.get(), queue_.get());
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.SetMaxSendMessageSize(static_cast<int>(kMaxSendMessageBytes));
    builder.RegisterService(service_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
    address_ = "127.0.0.1:" + std::to_string(port);
  }
  void TearDown() override {
    if (server_) server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
  }

  int Run(std::vector<std::string> args, std::string* out, std::string* err) {
    args.insert(args.begin(), {"compare", "--server", address_});
    std::ostringstream o;
    std::ostringstream e;
    std::istringstream in;
    const int code = client::RunZermelo(args, in, o, e, false);
    *out = o.str();
    *err = e.str();
    return code;
  }

  static std::vector<std::string> Mission() {
    return {"--start", "12.6,67.3", "--goal", "13.0,67.45", "--depart", "2016-02-02T12:00:00Z"};
  }

  ServerConfig config_;
  std::unique_ptr<WorkQueue> queue_;
  std::unique_ptr<ForecastCache> cache_;
  std::unique_ptr<PlannerService> service_;
  std::unique_ptr<grpc::Server> server_;
  std::string address_;
};

TEST_F(CompareCliTest, TableJsonAndMap) {
  const test_util::TempDir dir;
  const std::string svg = (dir.path() / "compare.svg").string();
  std::vector<std::string> args = Mission();
  args.insert(args.end(), {"--forecasts", std::string(kArctic) + "," + kNordic, "--svg", svg});
  std::string out;
  std::string err;
  ASSERT_EQ(Run(args, &out, &err), 0) << err;
  std::cout << out;
  EXPECT_NE(out.find("model "), std::string::npos);
  EXPECT_NE(out.find("re-flown through each model's currents"), std::string::npos);
  for (const char* id : {kArctic, kNordic}) {
    EXPECT_NE(err.find(std::string(id) + ": reached, ETA 2016-02-0"), std::string::npos)
        << "a line per model as it finishes: " << err;
  }
  EXPECT_NE(err.find("wrote " + svg), std::string::npos);
  std::ifstream map(svg);
  const std::string text((std::istreambuf_iterator<char>(map)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("id=\"route-1\""), std::string::npos);

  args = Mission();
  args.insert(args.end(), {"--output", "json"});
  ASSERT_EQ(Run(args, &out, &err), 0) << err;
  const nlohmann::json document = nlohmann::json::parse(out);
  ASSERT_EQ(document["models"].size(), 2U);
  ASSERT_EQ(document["result"]["forecast_ids"], nlohmann::json({kArctic, kNordic}))
      << "every covering forecast";
  const nlohmann::json& matrix = document["matrix_travel_time_s"];
  ASSERT_EQ(matrix.size(), 2U);
  for (const nlohmann::json& model : document["models"]) {
    const auto k = model.value("index", std::size_t{0});
    const std::string id = model["forecast_id"];
    EXPECT_FALSE(document["eta_utc"][id].is_null()) << id;
    const std::string travel = model["result"]["plan"]["travel_time"]["duration"];
    const double own = std::stod(travel.substr(0, travel.size() - 1));  // "137855.2s"
    ASSERT_TRUE(matrix[k][k].is_number()) << id;
    EXPECT_NEAR(matrix[k][k].get<double>(), own, 1e-5 * own) << id;  // the integration's tolerance
  }
  EXPECT_EQ(document["result"]["not_covering"].size(), 3U);
}

TEST_F(CompareCliTest, FlagsAreRefusedBeforeAnyCall) {
  std::string out;
  std::string err;
  std::vector<std::string> args = {"--start", "12.6,67.3", "--goal", "13.0,67.45"};
  EXPECT_EQ(Run(args, &out, &err), 2);
  EXPECT_NE(err.find("--depart: required by compare"), std::string::npos) << err;
  args = Mission();
  args.insert(args.end(), {"--forecast", kArctic});
  EXPECT_EQ(Run(args, &out, &err), 2);
  EXPECT_NE(err.find("--forecast"), std::string::npos) << err;
  args = Mission();
  args.insert(args.end(), {"--geojson", "x.geojson"});
  EXPECT_EQ(Run(args, &out, &err), 2);
  EXPECT_NE(err.find("--geojson"), std::string::npos) << err;
}

}  // namespace
}  // namespace zermelo::server
