// server::ToCoreMission / ToCoreWindow (server/request_conversion.h): arbitrary bytes decoded as a
// zermelo.v1 OptimizeDepartureRequest (a MissionRequest, field 1, as in PlanMissionRequest, plus
// the departure window), converted at the edge and validated by core as PlanMission would
// (BuildMissionGeometry, BuildLegGraph), over the built-in jet when forecast_id is "jet", else a
// small gridded forecast. Properties: no crash, leak or UB; an error is INVALID_ARGUMENT or
// OUT_OF_RANGE (never INTERNAL) whose message starts with the proto field it names
// ("goals[1].geo.lat_deg: ..."); a converted mission holds finite points, 1..max_goals goals, a
// positive speed and grid; a converted window is ordered with a positive step and at most
// max_departure_samples samples.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

#include <google/protobuf/stubs/logging.h>

#include "core/field/analytic_fields.h"
#include "core/forecast/forecast_data.h"
#include "core/mission/mission_world.h"
#include "fuzz/fuzz_check.h"
#include "server/request_conversion.h"
#include "zermelo/v1/planner.pb.h"

namespace {

namespace core = zermelo::core;
namespace server = zermelo::server;

// 5 x 5 cells over (-125..-124, 44..45), two levels, three hourly steps, one land cell.
std::shared_ptr<const server::CachedForecast> SmallForecast() {
  core::ForecastData data;
  data.path = "small.nc";
  data.u_variable = "u";
  data.v_variable = "v";
  data.lon_deg = {-125.0, -124.75, -124.5, -124.25, -124.0};
  data.lat_deg = {44.0, 44.25, 44.5, 44.75, 45.0};
  data.depth_m = {0.0, 100.0};
  data.time_unix_s = {1730160000.0, 1730163600.0, 1730167200.0};
  const std::size_t cells = data.n_depth() * data.n_lat() * data.n_lon();
  data.u_mps.assign(data.n_time() * cells, 0.1F);
  data.v_mps.assign(data.n_time() * cells, -0.05F);
  data.water_mask.assign(cells, 1);
  data.water_mask[data.MaskIndex(0, 2, 2)] = 0;
  for (std::size_t t = 0; t < data.n_time(); ++t) {
    for (std::size_t k = 0; k < data.n_depth(); ++k) {
      data.u_mps[data.Index(t, k, 2, 2)] = std::numeric_limits<float>::quiet_NaN();
      data.v_mps[data.Index(t, k, 2, 2)] = std::numeric_limits<float>::quiet_NaN();
    }
  }
  auto cached = std::make_shared<server::CachedForecast>();
  cached->id = "small";
  cached->file_name = "small.nc";
  cached->grid = std::make_shared<const core::ForecastData>(std::move(data));
  cached->bytes = core::BytesHeld(cached->grid);
  return cached;
}

bool IsFieldChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '[' ||
         c == ']';
}

// "goals[1].geo.lat_deg: ...": a lower-case field path, then ": ".
bool NamesAField(std::string_view message) {
  const std::size_t colon = message.find(": ");
  if (colon == 0 || colon == std::string_view::npos) return false;
  for (const char c : message.substr(0, colon)) {
    if (!IsFieldChar(c)) return false;
  }
  return message[0] >= 'a' && message[0] <= 'z';
}

void CheckError(const core::Status& status, std::string_view stage) {
  FUZZ_CHECK(status.code() == core::StatusCode::kInvalidArgument ||
                 status.code() == core::StatusCode::kOutOfRange,
             std::string(stage) + ": " + status.ToString());
  FUZZ_CHECK(NamesAField(status.message()), std::string(stage) + ": " + status.message());
}

bool Finite(const core::Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

void CheckMission(const core::MissionRequest& m, bool analytic,
                  const server::ServerConfig& config) {
  FUZZ_CHECK(Finite(m.start), "start not finite");
  FUZZ_CHECK(!m.goals.empty() && static_cast<int>(m.goals.size()) <= config.max_goals, "goals");
  for (const core::Vec2& g : m.goals) {
    FUZZ_CHECK(Finite(g), "goal not finite");
    if (!analytic) {
      FUZZ_CHECK(std::fabs(g.x()) <= 180.0 && std::fabs(g.y()) < 90.0, "goal lon/lat range");
    }
  }
  if (!analytic) {
    FUZZ_CHECK(std::fabs(m.start.x()) <= 180.0 && std::fabs(m.start.y()) < 90.0, "start range");
  }
  FUZZ_CHECK(std::isfinite(m.speed) && m.speed > 0.0, "speed");
  FUZZ_CHECK(std::isfinite(m.grid_spacing) && m.grid_spacing > 0.0, "grid_spacing");
  FUZZ_CHECK(!m.depart_time || std::isfinite(*m.depart_time), "depart_time");
  FUZZ_CHECK(m.max_vertices == config.max_grid_vertices, "max_vertices");
}

}  // namespace

// protobuf logs an ERROR line for every string field that is not UTF-8: most mutated inputs. A
// line per execution made writing to stderr most of the target's time.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const server::BuiltinField kJet{"jet", "the meandering jet",
                                         std::make_shared<core::MeanderingJet>()};
  static const std::shared_ptr<const server::CachedForecast> kSmall = SmallForecast();
  // The server's limits, but for a vertex budget of 20 000 (the default 4e6 made an input with a
  // fine grid build a graph of millions of vertices: a few executions a second). Graphs past it
  // are refused by the same check in BuildLegGraph, so every code path stays reachable.
  static const server::ServerConfig kConfig = [] {
    server::ServerConfig config;
    config.max_grid_vertices = 20000;
    return config;
  }();

  zermelo::v1::OptimizeDepartureRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return -1;  // not kept in the corpus
  const zermelo::v1::MissionRequest& r = request.mission();
  server::ResolvedForecast forecast;
  forecast.id = r.forecast_id() == "jet" ? "jet" : "small";
  if (r.forecast_id() == "jet") {
    forecast.builtin = &kJet;
  } else {
    forecast.gridded = kSmall;
  }
  const bool analytic = forecast.analytic();

  core::Result<core::MissionRequest> mission = server::ToCoreMission(r, forecast, kConfig);
  if (!mission.ok()) {
    CheckError(mission.status(), "ToCoreMission");
    return 0;
  }
  CheckMission(*mission, analytic, kConfig);
  if (request.has_window()) {
    const core::Result<core::DepartureWindow> window =
        server::ToCoreWindow(request.window(), forecast, kConfig);
    if (!window.ok()) {
      CheckError(window.status(), "ToCoreWindow");
    } else {
      FUZZ_CHECK(std::isfinite(window->begin) && std::isfinite(window->end), "window ends");
      FUZZ_CHECK(window->begin <= window->end, "window order");
      FUZZ_CHECK(std::isfinite(window->step) && window->step > 0.0, "window step");
      FUZZ_CHECK(std::floor((window->end - window->begin) / window->step) + 1.0 <=
                     kConfig.max_departure_samples,
                 "window samples");
    }
  }
  // What PlanMission does next, short of searching: core's checks of the converted mission.
  const core::Result<core::MissionGeometry> geometry = core::BuildMissionGeometry(*mission);
  if (!geometry.ok()) {
    CheckError(geometry.status(), "BuildMissionGeometry");
    return 0;
  }
  FUZZ_CHECK(geometry->goals.size() == mission->goals.size(), "geometry goals");
  const core::Result<core::GridGraph> graph =
      core::BuildLegGraph(*geometry, geometry->start, geometry->goals.front(),
                          mission->grid_spacing, mission->sectors, mission->max_vertices);
  if (!graph.ok()) CheckError(graph.status(), "BuildLegGraph");
  return 0;
}
