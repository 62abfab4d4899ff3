// Requests a hostile review sent (issue 14): each is refused with a status naming the field and
// the reason, bounded in size, and the server keeps serving.
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/mission/mission.h"
#include "server/planner_service.h"
#include "server/request_conversion.h"
#include "tests/server/log_capture.h"
#include "tests/server/service_fixture.h"
#include "tests/server/temp_dir.h"
#include "tests/support/rtofs_mission.h"

namespace zermelo::server {
namespace {

using test::InProcessServer;
using test::JetP1;
using test::PlanStream;

struct Refused {
  const char* name;
  std::function<void(v1::MissionRequest&)> edit;
  const char* names;  // expected in the INVALID_ARGUMENT message
};

void ExpectRefused(InProcessServer& server, const v1::MissionRequest& base,
                   const std::vector<Refused>& cases) {
  for (const Refused& c : cases) {
    v1::MissionRequest mission = base;
    c.edit(mission);
    const PlanStream stream = test::Plan(server.stub(), mission);
    EXPECT_EQ(stream.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT)
        << c.name << ": " << stream.status.error_message();
    EXPECT_NE(stream.status.error_message().find(c.names), std::string::npos)
        << c.name << ": " << stream.status.error_message();
  }
  EXPECT_TRUE(test::Plan(server.stub(), base).status.ok()) << "the server keeps serving";
}

TEST(HostileRequestTest, RepeatedExportsAndLongTitlesAreRefused) {
  InProcessServer server;
  ExpectRefused(server, JetP1(),
                {{"the same export twice",
                  [](auto& m) {
                    m.add_exports(v1::EXPORT_FORMAT_SVG);
                    m.add_exports(v1::EXPORT_FORMAT_SVG);
                  },
                  "exports[1]: EXPORT_FORMAT_SVG is already asked for at exports[0]"},
                 {"a title past its limit",
                  [](auto& m) { m.set_title(std::string(kMaxTitleBytes + 1, 'x')); }, "title"},
                 {"a goto file name past its limit",
                  [](auto& m) { m.mutable_goals_goto()->set_file_name(std::string(1 << 20, 'g')); },
                  "goals_goto.file_name"}});
  v1::MissionRequest titled = JetP1();
  titled.set_title(std::string(kMaxTitleBytes, 'x'));
  titled.add_exports(v1::EXPORT_FORMAT_SVG);
  EXPECT_TRUE(test::Plan(server.stub(), titled).status.ok()) << "a title at the limit is fine";
}

TEST(HostileRequestTest, UnknownEnumValuesAndSectorsOutsideTheApiAreRefused) {
  InProcessServer server;
  ExpectRefused(
      server, JetP1(),
      {{"space scheme",
        [](auto& m) { m.mutable_interpolation()->set_space(static_cast<v1::SpaceScheme>(42)); },
        "interpolation.space: unknown value 42"},
       {"depth scheme",
        [](auto& m) { m.mutable_interpolation()->set_depth(static_cast<v1::AxisScheme>(-1)); },
        "interpolation.depth"},
       {"time scheme",
        [](auto& m) { m.mutable_interpolation()->set_time(static_cast<v1::AxisScheme>(9)); },
        "interpolation.time"},
       {"4 sectors", [](auto& m) { m.set_sectors(4); }, "sectors: must be 1, 2 or 3"},
       {"8 sectors", [](auto& m) { m.set_sectors(8); }, "sectors"},
       {"-1 sectors", [](auto& m) { m.set_sectors(-1); }, "sectors"}});
  grpc::ClientContext context;
  v1::SampleCurrentsRequest request;
  request.set_forecast_id("jet");
  request.mutable_interpolation()->set_space(static_cast<v1::SpaceScheme>(42));
  v1::SampleCurrentsResponse response;
  const grpc::Status status = server.stub().SampleCurrents(&context, request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("interpolation.space"), std::string::npos)
      << status.error_message();
}

TEST(HostileRequestTest, TimesAndTolerancesBeyondDoublePrecisionAreRefused) {
  InProcessServer server;
  ExpectRefused(server, JetP1(),
                {{"departure at 1e16", [](auto& m) { m.mutable_depart()->set_field_time(1e16); },
                  "depart.field_time: must be within +-"},
                 {"departure at -1e7", [](auto& m) { m.mutable_depart()->set_field_time(-1e7); },
                  "depart.field_time"},
                 {"tolerance 1e-300", [](auto& m) { m.set_tolerance(1e-300); },
                  "tolerance: must be within [1e-12"},
                 {"tolerance 0.5", [](auto& m) { m.set_tolerance(0.5); }, "tolerance"}});
  v1::MissionRequest late = JetP1();
  late.mutable_depart()->set_field_time(core::kMaxAnalyticTime);
  EXPECT_TRUE(test::Plan(server.stub(), late).status.ok()) << "the bound itself is planned";

  grpc::ClientContext context;
  v1::OptimizeDepartureRequest request;
  *request.mutable_mission() = JetP1();
  request.mutable_window()->mutable_begin()->set_field_time(1e16);
  request.mutable_window()->mutable_end()->set_field_time(1e16 + 10);
  request.mutable_window()->mutable_step()->set_field_time(1.0);
  auto reader = server.stub().OptimizeDeparture(&context, request);
  v1::OptimizeDepartureEvent event;
  while (reader->Read(&event)) {
  }
  const grpc::Status status = reader->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("window.begin.field_time"), std::string::npos)
      << status.error_message();
}

TEST(HostileRequestTest, AGoalAtTheStartIsRefusedNamingTheGoal) {
  InProcessServer server;
  ExpectRefused(server, JetP1(),
                {{"goal at the start", [](auto& m) { *m.mutable_goals(0) = m.start(); },
                  "goals[0]: the same point as the start"},
                 {"a goal twice in a row", [](auto& m) { *m.add_goals() = m.goals(0); },
                  "goals[1]: the same point as goals[0]"}});
}

// Bad goto options fail before any search runs, not after the whole plan.
TEST(HostileRequestTest, GotoOptionsAreCheckedBeforePlanning) {
  InProcessServer server;
  v1::MissionRequest mission = JetP1();
  mission.mutable_goto_options()->set_list_number(100);
  const PlanStream stream = test::Plan(server.stub(), mission);
  EXPECT_EQ(stream.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(stream.status.error_message().find("goto_options.list_number"), std::string::npos)
      << stream.status.error_message();
  for (const v1::PlanMissionEvent& event : stream.events) {
    EXPECT_NE(event.progress().stage(), v1::STAGE_SEARCHING) << "no search ran";
  }
}

v1::MissionRequest RtofsMission() {
  v1::MissionRequest m = test_support::RtofsStraitMission();
  m.set_grid_spacing_m(8000);
  return m;
}

TEST(HostileRequestTest, SpeedsNoGliderFliesAreRefused) {
  if (!test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  InProcessServer server;
  ExpectRefused(server, RtofsMission(),
                {{"6 m/s", [](auto& m) { m.set_speed_mps(6.0); }, "speed_mps: at most 5 m/s"},
                 {"1e300 m/s", [](auto& m) { m.set_speed_mps(1e300); }, "speed_mps"}});
}

// A fuzz finding (fuzz/corpus/request_conversion/dive_below_climb): a dive band upside down was
// refused as "dive.dive_to_m must be ...", a message that did not start with the field's path.
TEST(HostileRequestTest, ADiveBandUpsideDownIsRefusedNamingTheField) {
  if (!test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  InProcessServer server;
  ExpectRefused(server, RtofsMission(),
                {{"dive_to_m above climb_to_m",
                  [](auto& m) {
                    m.mutable_dive()->set_climb_to_m(1.4e15);
                    m.mutable_dive()->set_dive_to_m(80);
                  },
                  "dive.dive_to_m: must be finite and >= climb_to_m"},
                 {"climb_to_m negative", [](auto& m) { m.mutable_dive()->set_climb_to_m(-1); },
                  "dive.climb_to_m: must be a finite depth >= 0"},
                 {"vertical speed negative",
                  [](auto& m) {
                    m.mutable_dive()->set_dive_to_m(100);
                    m.mutable_dive()->set_vertical_speed_mps(-0.1);
                  },
                  "dive.vertical_speed_mps: must be a positive number"}});
}

// Water limits out of range, one the forecast cannot decide (RTOFS is surface-only, without
// bathymetry), and a floor margin past an altimeter's range: each named.
TEST(HostileRequestTest, WaterLimitsOutOfRangeAreRefusedNamingTheField) {
  if (!test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  InProcessServer server;
  ExpectRefused(server, RtofsMission(),
                {{"min depth negative", [](auto& m) { m.set_min_depth_m(-3); },
                  "min_depth_m: must be within"},
                 {"min depth NaN", [](auto& m) { m.set_min_depth_m(std::nan("")); }, "min_depth_m"},
                 {"coast margin past 500 km", [](auto& m) { m.set_coast_margin_m(6e5); },
                  "coast_margin_m: must be within 0..500000 m"},
                 {"a floor RTOFS cannot show", [](auto& m) { m.set_min_depth_m(20); },
                  "min_depth_m: 20 m is below the deepest level of"},
                 {"floor margin 300 m",
                  [](auto& m) {
                    m.mutable_dive()->set_dive_to_m(100);
                    m.mutable_dive()->mutable_floor_margin_m()->set_value(300);
                  },
                  "dive.floor_margin_m: must be within 0..100 m"}});
}

// Points off the grid are samples with valid=false, not a failed call.
TEST(HostileRequestTest, SampleCurrentsOffTheGridAnswersInvalidPerPoint) {
  if (!test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  InProcessServer server;
  grpc::ClientContext context;
  v1::SampleCurrentsRequest request;
  request.set_forecast_id("wa_RTOFS_global");
  for (const double lon : {0.0, 10.0}) {
    auto* p = request.add_points()->mutable_geo();
    p->set_lon_deg(lon);
    p->set_lat_deg(0.0);
  }
  v1::SampleCurrentsResponse response;
  const grpc::Status status = server.stub().SampleCurrents(&context, request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(response.samples_size(), 2);
  for (const v1::CurrentSample& sample : response.samples()) EXPECT_FALSE(sample.valid());
}

// Outside text in statuses and log lines: escaped, cut, and never a server path.
TEST(HostileRequestTest, EchoedInputIsEscapedAndBounded) {
  test::LogCapture log;
  InProcessServer server;
  v1::MissionRequest forged = JetP1();
  forged.set_forecast_id("x\nrpc method=Forged code=OK");
  const PlanStream stream = test::Plan(server.stub(), forged);
  EXPECT_EQ(stream.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(stream.status.error_message().find('\n'), std::string::npos)
      << stream.status.error_message();
  EXPECT_NE(stream.status.error_message().find("'x\\nrpc method=Forged"), std::string::npos)
      << stream.status.error_message();
  const std::string line = log.WaitForLine("rpc method=PlanMission");
  EXPECT_NE(line.find("x\\\\nrpc method=Forged"), std::string::npos) << line;
  for (const std::string& logged : log.LinesWith("Forged")) {
    EXPECT_EQ(logged.find('\n'), std::string::npos) << "a forged log line: " << logged;
  }

  v1::MissionRequest huge = JetP1();
  huge.set_forecast_id(std::string(1 << 20, 'f'));
  const PlanStream big = test::Plan(server.stub(), huge);
  EXPECT_EQ(big.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_LT(big.status.error_message().size(), 1024U);
}

TEST(HostileRequestTest, LoadErrorsNameTheFileNotItsServerPath) {
  test_util::TempDir dir;
  dir.Write("broken.nc", "this is not a netCDF file");
  ServerConfig config = InProcessServer::DefaultConfig();
  config.forecast_dir = dir.path().string();
  InProcessServer server(config);
  grpc::ClientContext context;
  v1::LoadForecastRequest request;
  request.set_id("broken");
  v1::LoadForecastResponse response;
  const grpc::Status status = server.stub().LoadForecast(&context, request, &response);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.error_message().find(dir.path().string()), std::string::npos)
      << status.error_message();
}

// A call the client saw fail is logged with the status it saw, not the one the worker returned.
TEST(HostileRequestTest, ACallPastItsDeadlineIsLoggedAsTheClientSawIt) {
  test::LogCapture log;
  InProcessServer server(InProcessServer::DefaultConfig(), 1, 4);
  grpc::ClientContext busy_context;
  v1::PlanMissionRequest busy;
  *busy.mutable_mission() = JetP1();
  busy.mutable_mission()->set_grid_spacing_m(0.02);
  busy.mutable_mission()->set_method(v1::SEARCH_METHOD_TVE);
  auto busy_reader = server.stub().PlanMission(&busy_context, busy);
  v1::PlanMissionEvent event;
  while (busy_reader->Read(&event)) {
    if (event.has_progress() && event.progress().stage() == v1::STAGE_SEARCHING) break;
  }
  // Queued behind the busy worker until its deadline passes.
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(200));
  v1::LoadForecastRequest request;
  request.set_id("jet");
  v1::LoadForecastResponse response;
  EXPECT_EQ(server.stub().LoadForecast(&context, request, &response).error_code(),
            grpc::StatusCode::DEADLINE_EXCEEDED);
  busy_context.TryCancel();
  while (busy_reader->Read(&event)) {
  }
  (void)busy_reader->Finish();
  const std::string line = log.WaitForLine("rpc method=LoadForecast");
  EXPECT_NE(line.find("code=DEADLINE_EXCEEDED"), std::string::npos) << line;
}

}  // namespace
}  // namespace zermelo::server

namespace zermelo::server {
namespace {

v1::KeepOutZone ZoneText(const std::string& name, const std::string& geojson) {
  v1::KeepOutZone zone;
  zone.set_name(name);
  zone.set_geojson(geojson);
  return zone;
}

// A square of side 2 x half round (cx, cy), in the jet's frame, with a hole of side 2 x hole.
std::string Square(double cx, double cy, double half, double hole = 0.0) {
  const auto ring = [&](double h, bool reverse) {
    std::string r = "[";
    const std::array<double, 5> xs = {-h, h, h, -h, -h};
    const std::array<double, 5> ys = {-h, -h, h, h, -h};
    for (std::size_t k = 0; k < 5; ++k) {
      const std::size_t i = reverse ? 4 - k : k;
      r += (k == 0 ? "[" : ", [") + std::to_string(cx + xs[i]) + ", " + std::to_string(cy + ys[i]) +
           "]";
    }
    return r + "]";
  };
  std::string rings = ring(half, false);
  if (hole > 0.0) rings += ", " + ring(hole, true);
  return R"({"type": "Feature", "properties": {"name": "fence"}, "geometry": {"type": "Polygon",
    "coordinates": [)" +
         rings + "]}}";
}

TEST(HostileRequestTest, BadKeepOutZonesAreRefusedNamingTheTextAndReason) {
  InProcessServer server;
  std::string many = R"({"type": "Polygon", "coordinates": [[[0, 0])";
  for (int k = 1; k < 20001; ++k) many += ", [" + std::to_string(k) + ", 1]";
  many += ", [0, 0]]]}";
  ExpectRefused(
      server, JetP1(),
      {{"an open ring",
        [](auto& m) {
          *m.add_keep_out() =
              ZoneText("lanes.geojson",
                       R"({"type": "Polygon", "coordinates": [[[3, 0], [4, 0], [4, 1], [3, 1]]]})");
        },
        "keep_out[0]: 'lanes.geojson': coordinates[0]: the ring is not closed"},
       {"a line, not an area",
        [](auto& m) {
          *m.add_keep_out() = ZoneText("lanes.geojson", Square(5, 0, 0.5));
          *m.add_keep_out() = ZoneText(
              "line.geojson", R"({"type": "LineString", "coordinates": [[3, 0], [4, 0]]})");
        },
        "keep_out[1]: 'line.geojson': type 'LineString' is not Polygon or MultiPolygon"},
       {"too many vertices", [&](auto& m) { *m.add_keep_out() = ZoneText("big.geojson", many); },
        "'big.geojson': coordinates[0]: the request's zones reach 20002 positions, above the "
        "limit of 20000"},
       {"not JSON", [](auto& m) { *m.add_keep_out() = ZoneText("x.geojson", "{\"type\": "); },
        "keep_out[0]: 'x.geojson': not JSON"},
       {"too many texts",
        [](auto& m) {
          for (int k = 0; k < 65; ++k) *m.add_keep_out() = ZoneText("", Square(5, 0, 0.1));
        },
        "keep_out: at most 64 texts"},
       {"a long name",
        [](auto& m) { *m.add_keep_out() = ZoneText(std::string(300, 'n'), Square(5, 0, 0.1)); },
        "keep_out[0].name: at most 255 bytes"},
       {"the start in a zone",
        [](auto& m) { *m.add_keep_out() = ZoneText("harbour.geojson", Square(1.2, -2.0, 0.2)); },
        "start: (1.2, -2) is inside the keep-out zone 'fence'"}});
}

TEST(HostileRequestTest, AKeepOutZoneIsPlannedRoundAndOneRoundTheGoalIsUnreachable) {
  InProcessServer server;
  v1::MissionRequest around = JetP1();
  *around.add_keep_out() = ZoneText("block.geojson", Square(5.0, 0.0, 0.8));
  around.add_exports(v1::EXPORT_FORMAT_SVG);
  const PlanStream planned = test::Plan(server.stub(), around);
  ASSERT_TRUE(planned.status.ok()) << planned.status.error_message();
  ASSERT_NE(planned.result(), nullptr);
  EXPECT_EQ(planned.result()->outcome(), v1::OUTCOME_REACHED) << planned.result()->reason();

  v1::MissionRequest fenced = JetP1();
  *fenced.add_keep_out() = ZoneText("fence.geojson", Square(8.8, 2.0, 1.0, 0.5));
  const PlanStream cut_off = test::Plan(server.stub(), fenced);
  ASSERT_TRUE(cut_off.status.ok()) << cut_off.status.error_message();
  ASSERT_NE(cut_off.result(), nullptr);
  EXPECT_EQ(cut_off.result()->outcome(), v1::OUTCOME_UNREACHABLE);
  EXPECT_NE(cut_off.result()->reason().find("without them the route would cross 'fence'"),
            std::string::npos)
      << cut_off.result()->reason();
}

}  // namespace
}  // namespace zermelo::server
